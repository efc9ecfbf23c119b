#pragma once
// A seat laid out as the paper's Fig. 7 describes: a pan of membrane elements inside a frame of
// 16 beam elements (5 x 5 pan nodes), a back of two side members joined at their tops by a rigid
// crossmember, and a supporting structure of legs and braces pinned to the floor at four track
// fittings. Dimensions are those of a typical light-aircraft seat (pan 0.45 x 0.45 m at 0.40 m,
// back 0.55 m); members are 1 in x 0.065 in 6061-T6 tubes. Not a real seat: a test and bench fixture.
#include "seat/seat_model.hpp"
#include "seat_test_models.hpp"

namespace seatsim::test {

struct PaperLikeSeat {
  SeatDescription description;
  int pan_node[5][5];        // [i along X rear->front][j along Y right->left]
  int back_top_left = -1, back_top_right = -1;
  int feet[4];               // rear right, rear left, front right, front left
};

inline PaperLikeSeat make_paper_like_seat() {
  PaperLikeSeat s;
  SeatDescription& d = s.description;
  d.materials.push_back(aluminium());
  d.sections.push_back(make_round_tube(0.0254, 0.00165));
  d.membrane_properties.push_back({68.9e9, 0.33, 0.001});  // 1 mm 6061 sheet
  const double px = 0.45, py = 0.45, pz = 0.40;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      s.pan_node[i][j] = add_node(d, Vec3(px * i / 4, -0.5 * py + py * j / 4, pz), "pan_" + std::to_string(i) + std::to_string(j));
      d.pan_nodes.push_back(s.pan_node[i][j]);
    }
  // Pan frame: the 16 perimeter segments.
  for (int k = 0; k < 4; ++k) {
    d.beams.push_back({s.pan_node[k][0], s.pan_node[k + 1][0], 0, 0, Vec3::UnitZ()});
    d.beams.push_back({s.pan_node[k][4], s.pan_node[k + 1][4], 0, 0, Vec3::UnitZ()});
    d.beams.push_back({s.pan_node[0][k], s.pan_node[0][k + 1], 0, 0, Vec3::UnitZ()});
    d.beams.push_back({s.pan_node[4][k], s.pan_node[4][k + 1], 0, 0, Vec3::UnitZ()});
  }
  // Pan membrane: two triangles per cell.
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      d.membranes.push_back({s.pan_node[i][j], s.pan_node[i + 1][j], s.pan_node[i + 1][j + 1], 0});
      d.membranes.push_back({s.pan_node[i][j], s.pan_node[i + 1][j + 1], s.pan_node[i][j + 1], 0});
    }
  // Back: side members from the rear pan corners, reclined, three elements each; rigid crossmember.
  const Vec3 recline(-0.12, 0.0, 0.55);
  for (int side = 0; side < 2; ++side) {
    const int base = s.pan_node[0][side == 0 ? 4 : 0];
    const int top = add_node(d, d.nodes[base].position + recline, side == 0 ? "back_top_left" : "back_top_right");
    const auto chain = add_member(d, base, top, 3, 0, 0, Vec3::UnitY());
    (side == 0 ? d.back_left_nodes : d.back_right_nodes) = chain;
    (side == 0 ? s.back_top_left : s.back_top_right) = top;
  }
  d.rigid_links.push_back({s.back_top_left, s.back_top_right});
  // Supporting structure: four legs (two elements each) to floor fittings, side diagonals from
  // the front feet to the rear pan corners, lateral diagonals front and rear, a cross tube
  // between the rear legs' mid nodes and one between the front legs' mid nodes.
  const int corners[4] = {s.pan_node[0][0], s.pan_node[0][4], s.pan_node[4][0], s.pan_node[4][4]};
  int mids[4];
  for (int k = 0; k < 4; ++k) {
    const Vec3 top = d.nodes[corners[k]].position;
    s.feet[k] = add_node(d, Vec3(top.x(), top.y(), 0.0), "foot_" + std::to_string(k));
    const auto chain = add_member(d, s.feet[k], corners[k], 2, 0, 0, Vec3::UnitX());
    mids[k] = chain[1];
    d.supports.push_back({s.feet[k], {true, true, true, false, false, false}});  // pinned stud
  }
  d.beams.push_back({s.feet[2], s.pan_node[0][0], 0, 0, Vec3::UnitY()});  // right side diagonal
  d.beams.push_back({s.feet[3], s.pan_node[0][4], 0, 0, Vec3::UnitY()});  // left side diagonal
  d.beams.push_back({s.feet[0], s.pan_node[0][4], 0, 0, Vec3::UnitX()});  // rear lateral diagonal
  d.beams.push_back({s.feet[2], s.pan_node[4][4], 0, 0, Vec3::UnitX()});  // front lateral diagonal
  d.beams.push_back({mids[0], mids[1], 0, 0, Vec3::UnitZ()});
  d.beams.push_back({mids[2], mids[3], 0, 0, Vec3::UnitZ()});
  return s;
}

}  // namespace seatsim::test
