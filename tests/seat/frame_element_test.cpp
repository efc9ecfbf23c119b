// Elastic frame analysis against closed-form beam theory (Timoshenko & Gere, Mechanics of
// Materials; Roark 7th ed. Table 8.1) and statics.
#include <gtest/gtest.h>

#include <cmath>

#include "seat/seat_analysis.hpp"
#include "seat/seat_loads.hpp"
#include "seat_test_models.hpp"

namespace seatsim {
namespace frame_element_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace frame_element_test;
namespace frame_element_test {

using test::add_member;
using test::add_node;

struct Solved {
  SeatModel model;
  SeatState state;
};

Solved solve(const SeatDescription& d, const std::function<void(const SeatModel&, Eigen::VectorXd&)>& load) {
  Solved s{compile_seat_model(d), {}};
  s.state = make_seat_state(s.model);
  Eigen::VectorXd p = make_seat_load_vector(s.model);
  load(s.model, p);
  EXPECT_EQ(advance_seat_state(s.model, s.state, p), SeatUpdateStatus::Reached);
  EXPECT_EQ(s.state.plastic_hinge_count, 0);
  return s;
}

TEST(FrameElement, CantileverTipDeflectionIsPL3Over3EI) {
  const double L = 0.6, P = 200.0;
  SeatDescription d;
  d.materials.push_back(test::aluminium());
  d.sections.push_back(make_rectangular_tube(0.02, 0.04, 0.002));
  const int a = add_node(d, Vec3::Zero()), b = add_node(d, Vec3(L, 0, 0), "tip");
  add_member(d, a, b, 3, 0, 0, Vec3::UnitY());  // local y = Y, local z = Z
  d.supports.push_back(test::fixed_support(a));
  const double E = d.materials[0].youngs_modulus, iy = d.sections[0].second_moment_y, iz = d.sections[0].second_moment_z;
  auto s = solve(d, [&](const SeatModel& m, Eigen::VectorXd& p) { add_nodal_load(m, p, find_seat_node(m, "tip"), Vec3(0, P, -P)); });
  const Vec3 u = node_translation(s.state, b);
  EXPECT_NEAR(u.z() / (-P * L * L * L / (3 * E * iy)), 1.0, 1e-10);  // load along local z bends about y
  EXPECT_NEAR(u.y() / (P * L * L * L / (3 * E * iz)), 1.0, 1e-10);
  EXPECT_NEAR(node_rotation(s.state, b).y() / (P * L * L / (2 * E * iy)), 1.0, 1e-10);  // θ = PL²/2EI
}

TEST(FrameElement, OrientationVectorSelectsBendingAxis) {
  // Same rectangle, orientation Z: local y = Z, so a Z load now bends about the local z axis (Iz).
  const double L = 0.5, P = 100.0;
  SeatDescription d;
  d.materials.push_back(test::aluminium());
  d.sections.push_back(make_solid_rectangle(0.01, 0.03));
  const int a = add_node(d, Vec3::Zero()), b = add_node(d, Vec3(L, 0, 0));
  add_member(d, a, b, 2, 0, 0, Vec3::UnitZ());
  d.supports.push_back(test::fixed_support(a));
  auto s = solve(d, [&](const SeatModel& m, Eigen::VectorXd& p) { add_nodal_load(m, p, b, Vec3(0, 0, P)); });
  const double E = d.materials[0].youngs_modulus, iz = d.sections[0].second_moment_z;
  EXPECT_NEAR(node_translation(s.state, b).z() / (P * L * L * L / (3 * E * iz)), 1.0, 1e-10);
}

TEST(FrameElement, SimplySupportedCentralLoadIsPL3Over48EI) {
  const double L = 0.8, P = 500.0;
  SeatDescription d;
  d.materials.push_back(test::aluminium());
  d.sections.push_back(make_round_tube(0.025, 0.0016));
  const int a = add_node(d, Vec3::Zero()), c = add_node(d, Vec3(L / 2, 0, 0), "mid"), b = add_node(d, Vec3(L, 0, 0));
  add_member(d, a, c, 2, 0, 0, Vec3::UnitY());
  add_member(d, c, b, 2, 0, 0, Vec3::UnitY());
  d.supports.push_back({a, {true, true, true, true, false, false}});   // pin (torsion held)
  d.supports.push_back({b, {false, true, true, false, false, false}});  // roller
  auto s = solve(d, [&](const SeatModel& m, Eigen::VectorXd& p) { add_nodal_load(m, p, c, Vec3(0, 0, -P)); });
  const double E = d.materials[0].youngs_modulus, I = d.sections[0].second_moment_y;
  EXPECT_NEAR(node_translation(s.state, c).z() / (-P * L * L * L / (48 * E * I)), 1.0, 1e-10);
  // End slope PL²/16EI.
  EXPECT_NEAR(std::abs(node_rotation(s.state, a).y()) / (P * L * L / (16 * E * I)), 1.0, 1e-10);
}

TEST(FrameElement, AxialBarExtensionIsPLOverEA) {
  const double L = 0.4, P = 3000.0;
  SeatDescription d;
  d.materials.push_back(test::aluminium());
  d.sections.push_back(make_solid_round(0.01));
  const Vec3 dir = Vec3(1, 2, 2) / 3.0;  // skew in space
  const int a = add_node(d, Vec3::Zero()), b = add_node(d, L * dir);
  add_member(d, a, b, 1, 0, 0, Vec3::UnitZ());
  d.supports.push_back(test::fixed_support(a));
  auto s = solve(d, [&](const SeatModel& m, Eigen::VectorXd& p) { add_nodal_load(m, p, b, P * dir); });
  const double E = d.materials[0].youngs_modulus, A = d.sections[0].area;
  EXPECT_NEAR(node_translation(s.state, b).dot(dir) / (P * L / (E * A)), 1.0, 1e-10);
  EXPECT_NEAR(node_translation(s.state, b).cross(dir).norm(), 0.0, 1e-15);
}

TEST(FrameElement, LFrameOutOfPlaneLoadCombinesBendingAndTorsion) {
  // Member 1 along X (length a, fixed at the origin), member 2 along Y (length b), tip load P
  // along −Z: δ = P b³/3EI + P a³/3EI + P b² a/GJ (bending of both members and twist of member 1).
  const double a = 0.5, b = 0.3, P = 150.0;
  SeatDescription d;
  d.materials.push_back(test::aluminium());
  d.sections.push_back(make_round_tube(0.025, 0.0016));
  const int n0 = add_node(d, Vec3::Zero()), n1 = add_node(d, Vec3(a, 0, 0)), n2 = add_node(d, Vec3(a, b, 0));
  add_member(d, n0, n1, 2, 0, 0, Vec3::UnitZ());
  add_member(d, n1, n2, 2, 0, 0, Vec3::UnitZ());
  d.supports.push_back(test::fixed_support(n0));
  auto s = solve(d, [&](const SeatModel& m, Eigen::VectorXd& p) { add_nodal_load(m, p, n2, Vec3(0, 0, -P)); });
  const double E = d.materials[0].youngs_modulus, G = shear_modulus(d.materials[0]);
  const double I = d.sections[0].second_moment_y, J = d.sections[0].torsion_constant;
  const double expected = P * b * b * b / (3 * E * I) + P * a * a * a / (3 * E * I) + P * b * b * a / (G * J);
  EXPECT_NEAR(-node_translation(s.state, n2).z() / expected, 1.0, 1e-10);
}

TEST(FrameElement, RigidLinkTransmitsMomentOfOffsetLoad) {
  // As the L-frame, but the arm is a rigid link: δ = P a³/3EI + P b² a/GJ (member 1 only).
  const double a = 0.5, b = 0.3, P = 150.0;
  SeatDescription d;
  d.materials.push_back(test::aluminium());
  d.sections.push_back(make_round_tube(0.025, 0.0016));
  const int n0 = add_node(d, Vec3::Zero()), n1 = add_node(d, Vec3(a, 0, 0)), n2 = add_node(d, Vec3(a, b, 0));
  add_member(d, n0, n1, 2, 0, 0, Vec3::UnitZ());
  d.rigid_links.push_back({n1, n2});
  d.supports.push_back(test::fixed_support(n0));
  auto s = solve(d, [&](const SeatModel& m, Eigen::VectorXd& p) { add_nodal_load(m, p, n2, Vec3(0, 0, -P)); });
  const double E = d.materials[0].youngs_modulus, G = shear_modulus(d.materials[0]);
  const double I = d.sections[0].second_moment_y, J = d.sections[0].torsion_constant;
  EXPECT_NEAR(-node_translation(s.state, n2).z() / (P * a * a * a / (3 * E * I) + P * b * b * a / (G * J)), 1.0, 1e-10);
  // The slave turns with the master.
  EXPECT_NEAR((node_rotation(s.state, n2) - node_rotation(s.state, n1)).norm(), 0.0, 1e-15);
}

TEST(FrameElement, CompileRejectsOrientationAlongAxis) {
  SeatDescription d;
  d.materials.push_back(test::aluminium());
  d.sections.push_back(make_solid_round(0.01));
  const int a = add_node(d, Vec3::Zero()), b = add_node(d, Vec3(1, 0, 0));
  d.beams.push_back({a, b, 0, 0, Vec3::UnitX()});
  d.supports.push_back(test::fixed_support(a));
  EXPECT_THROW(compile_seat_model(d), std::invalid_argument);
}

TEST(FrameElement, CompileRejectsCurvedPanMembrane) {
  // An interior pan node off the plane of its frame: the harmonic load transfer would not
  // preserve moments, so the model is refused.
  SeatDescription d;
  d.materials.push_back(test::aluminium());
  d.sections.push_back(make_round_tube(0.02, 0.0015));
  d.membrane_properties.push_back({68.9e9, 0.33, 0.001});
  const int a = add_node(d, Vec3(0, 0, 0)), b = add_node(d, Vec3(1, 0, 0)), c = add_node(d, Vec3(1, 1, 0)),
            e = add_node(d, Vec3(0, 1, 0)), mid = add_node(d, Vec3(0.5, 0.5, 0.05));
  for (auto [p, q] : {std::pair{a, b}, {b, c}, {c, e}, {e, a}}) d.beams.push_back({p, q, 0, 0, Vec3::UnitZ()});
  for (auto [p, q] : {std::pair{a, b}, {b, c}, {c, e}, {e, a}}) d.membranes.push_back({p, q, mid, 0});
  d.supports.push_back(test::fixed_support(a));
  EXPECT_THROW(compile_seat_model(d), std::invalid_argument);
  d.nodes[mid].position.z() = 0.0;  // flat: accepted
  EXPECT_NO_THROW(compile_seat_model(d));
}

}  // namespace
}  // namespace seatsim
