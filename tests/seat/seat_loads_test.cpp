// Load distribution on the seat: statics of the spread loads.
#include <gtest/gtest.h>

#include "seat/seat_loads.hpp"
#include "seat_test_models.hpp"

namespace seatsim {
namespace seat_loads_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace seat_loads_test;
namespace seat_loads_test {

// A 5 x 5 grid of pan nodes at spacing h, and two back members of three nodes each.
SeatModel pan_grid(double h) {
  SeatDescription d;
  d.materials.push_back(test::aluminium());
  d.sections.push_back(make_round_tube(0.02, 0.0015));
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) d.pan_nodes.push_back(test::add_node(d, Vec3(h * i, h * j, 0)));
  for (int k = 0; k < 3; ++k) d.back_left_nodes.push_back(test::add_node(d, Vec3(0, 4 * h, 0.2 * k)));
  for (int k = 0; k < 3; ++k) d.back_right_nodes.push_back(test::add_node(d, Vec3(0, 0, 0.2 * k)));
  d.supports.push_back(test::fixed_support(0));
  d.beams.push_back({0, 1, 0, 0, Vec3::UnitZ()});
  return compile_seat_model(d);
}

TEST(SeatLoads, PanLoadOnCentreNodeHasParaboloidWeights) {
  // At the centre node of the grid the nine nearest are the centre (r = 0), four edge
  // neighbours (r = h) and four diagonals (r = √2 h); the tenth-nearest is at 2h, so
  // w ∝ 1, 3/4, 1/2 -> normalised 1/6, 1/8, 1/12.
  const double h = 0.1;
  const SeatModel m = pan_grid(h);
  Eigen::VectorXd loads = make_seat_load_vector(m);
  std::array<PanLoadShare, kPanLoadNodes> shares;
  const Vec3 f(100, -50, -3000);
  ASSERT_EQ(distribute_pan_load(m, Vec3(2 * h, 2 * h, 0), f, loads, &shares), 9);
  EXPECT_EQ(shares[0].node, 12);
  EXPECT_NEAR(shares[0].weight, 1.0 / 6.0, 1e-15);
  double sum = 0.0;
  for (const auto& s : shares) {
    sum += s.weight;
    const double r = (m.description.nodes[s.node].position - Vec3(2 * h, 2 * h, 0)).norm();
    const double expected = r < 0.5 * h ? 1.0 / 6.0 : (r < 1.2 * h ? 1.0 / 8.0 : 1.0 / 12.0);
    EXPECT_NEAR(s.weight, expected, 1e-15);
  }
  EXPECT_NEAR(sum, 1.0, 1e-15);
  // Resultant force exact; symmetric weights put the resultant's line through the point.
  Vec3 total = Vec3::Zero(), moment = Vec3::Zero();
  for (int n = 0; n < static_cast<int>(m.description.nodes.size()); ++n) {
    total += loads.segment<3>(6 * n);
    moment += (m.description.nodes[n].position - Vec3(2 * h, 2 * h, 0)).cross(Vec3(loads.segment<3>(6 * n)));
  }
  EXPECT_NEAR((total - f).norm(), 0.0, 1e-12);
  EXPECT_NEAR(moment.norm(), 0.0, 1e-10);
}

TEST(SeatLoads, PanLoadIsContinuousWhenTheNineNodesChange) {
  // Moving the point across the place where the set of nine nearest nodes changes, the nodal
  // loads change by O(movement): the node that enters or leaves carries ~zero load there.
  const double h = 0.1;
  const SeatModel m = pan_grid(h);
  const Vec3 f(0, 0, -1000);
  double max_jump = 0.0;
  Eigen::VectorXd prev = make_seat_load_vector(m);
  distribute_pan_load(m, Vec3(1.0 * h, 1.3 * h, 0), f, prev);
  const int steps = 2000;
  for (int k = 1; k <= steps; ++k) {
    Eigen::VectorXd cur = make_seat_load_vector(m);
    distribute_pan_load(m, Vec3((1.0 + 2.0 * k / steps) * h, 1.3 * h, 0), f, cur);
    max_jump = std::max(max_jump, (cur - prev).cwiseAbs().maxCoeff());
    prev = cur;
  }
  // Step of h/1000: a discontinuity would show as a jump of order 1000 N / 9 ~ 100 N.
  EXPECT_LT(max_jump, 5.0);
}

TEST(SeatLoads, BackLoadSplitsByLeverRuleAlongSideMembers) {
  const double h = 0.1;
  const SeatModel m = pan_grid(h);
  Eigen::VectorXd loads = make_seat_load_vector(m);
  const Vec3 point(0.05, 2 * h, 0.27), f(-800, 0, 40);
  distribute_back_load(m, point, f, loads);
  Vec3 total = Vec3::Zero(), moment_y = Vec3::Zero();
  for (int n = 0; n < static_cast<int>(m.description.nodes.size()); ++n) {
    total += loads.segment<3>(6 * n);
    // Moment about the line through the point parallel to Y (the back's lateral axis): zero
    // when each member's share is applied at the load's height.
    const Vec3 r = m.description.nodes[n].position - point;
    moment_y += Vec3(r.x(), 0, r.z()).cross(Vec3(loads.segment<3>(6 * n)));
  }
  EXPECT_NEAR((total - f).norm(), 0.0, 1e-12);
  // Force −800 X with the point 0.05 m in front of the members (offset along X only): the
  // moment about Y of the X force from the Z offset vanishes, the Z force's lever is the X offset.
  EXPECT_NEAR(moment_y.y(), 40.0 * 0.05, 1e-12);
  // Each member takes half, split 0.65/0.35 between its nodes at 0.2 and 0.4 m (z = 0.27).
  const int l1 = m.description.back_left_nodes[1], l2 = m.description.back_left_nodes[2];
  EXPECT_NEAR(loads(6 * l1), 0.5 * -800 * 0.65, 1e-12);
  EXPECT_NEAR(loads(6 * l2), 0.5 * -800 * 0.35, 1e-12);
}

}  // namespace
}  // namespace seatsim
