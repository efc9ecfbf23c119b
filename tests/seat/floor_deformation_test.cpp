// Prescribed support displacements (the test-2 floor-deformation preload, seat/floor_deformation.hpp)
// against the slope-deflection results of matrix structural analysis (Przemieniecki, Theory of
// Matrix Structural Analysis, 1968, §5.2; McGuire, Gallagher & Ziemian, Matrix Structural
// Analysis, 2nd ed., §4.3: a fixed-fixed beam whose end settles by d carries end shears 12EId/L³
// and moments 6EId/L²; an end turned by θ carries 4EIθ/L there and 2EIθ/L at the far end), simple
// plastic theory beyond yield (Neal, The Plastic Methods of Structural Analysis, 3rd ed., ch. 1:
// once both ends hinge the beam turns rigidly between them at constant moment Mp) and statics.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "seat/floor_deformation.hpp"
#include "seat/seat_analysis.hpp"
#include "seat/seat_loads.hpp"
#include "seat_test_models.hpp"

namespace seatsim {
namespace floor_deformation_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace floor_deformation_test;
namespace floor_deformation_test {

using test::add_member;
using test::add_node;

constexpr double kL = 0.5;  // m

// Fixed-fixed beam along x in `segments` elements (local y = Y, local z = Z), both ends fully
// fixed; node 0 at x = 0, node 1 at x = L.
SeatModel fixed_fixed(int segments) {
  SeatDescription d;
  d.materials.push_back(test::aluminium());
  d.sections.push_back(make_round_tube(0.0254, 0.00165));  // 1 in x 0.065 in
  const int a = add_node(d, Vec3::Zero(), "a"), b = add_node(d, Vec3(kL, 0, 0), "b");
  add_member(d, a, b, segments, 0, 0, Vec3::UnitY());
  d.supports.push_back(test::fixed_support(a));
  d.supports.push_back(test::fixed_support(b));
  return compile_seat_model(d);
}

double bending_stiffness(const SeatModel& m) { return m.description.materials[0].youngs_modulus * m.description.sections[0].second_moment_y; }

// Sum of reaction forces and of their moments about the origin (no applied load: both ~0).
void expect_reactions_balance(const SeatModel& m, const SeatState& s, double scale_force, double scale_moment) {
  Vec3 f = Vec3::Zero(), mo = Vec3::Zero();
  for (const FloorReaction& r : compute_floor_reactions(m, s)) {
    f += r.force;
    mo += r.moment + m.description.nodes[static_cast<std::size_t>(r.node)].position.cross(r.force);
  }
  EXPECT_LT(f.norm(), 1e-9 * scale_force);
  EXPECT_LT(mo.norm(), 1e-9 * scale_moment);
}

SeatState prescribe(const SeatModel& m, const Eigen::VectorXd& u, SeatUpdateStatus expected = SeatUpdateStatus::Reached) {
  SeatState s = make_seat_state(m);
  EXPECT_EQ(apply_floor_deformation(m, s, u), expected);
  return s;
}

TEST(FloorDeformation, SettledEndOfFixedFixedBeamCarries12EIdOverL3And6EIdOverL2) {
  for (int segments : {1, 4}) {
    const SeatModel m = fixed_fixed(segments);
    const double ei = bending_stiffness(m), d = 1e-4;  // elastic (d_y is about 2 mm)
    Eigen::VectorXd u = Eigen::VectorXd::Zero(m.dof_count);
    u(6 * 1 + 2) = d;  // node b up by d
    const SeatState s = prescribe(m, u);
    EXPECT_EQ(s.plastic_hinge_count, 0);
    const auto r = compute_floor_reactions(m, s);
    const double shear = 12 * ei * d / (kL * kL * kL), moment = 6 * ei * d / (kL * kL);
    // The floor holds b up against the beam and a down; the end moments (about y, both of one
    // sign) balance the couple of the two shears: M_a + M_b = F L.
    EXPECT_NEAR(r[1].force.z(), shear, 1e-9 * shear) << segments;
    EXPECT_NEAR(r[0].force.z(), -shear, 1e-9 * shear);
    EXPECT_NEAR(r[0].moment.y(), moment, 1e-9 * moment);
    EXPECT_NEAR(r[1].moment.y(), moment, 1e-9 * moment);
    EXPECT_NEAR(node_translation(s, 1).z(), d, 1e-15);  // the prescribed value is the node's motion
    expect_reactions_balance(m, s, shear, moment);
  }
}

TEST(FloorDeformation, TurnedEndOfFixedFixedBeamCarries4EIThetaOverLAnd2EIThetaOverL) {
  for (int segments : {1, 3}) {
    const SeatModel m = fixed_fixed(segments);
    const double ei = bending_stiffness(m), theta = 1e-3;
    Eigen::VectorXd u = Eigen::VectorXd::Zero(m.dof_count);
    u(6 * 0 + 4) = theta;  // node a turned about y
    const SeatState s = prescribe(m, u);
    const auto r = compute_floor_reactions(m, s);
    EXPECT_NEAR(r[0].moment.y(), 4 * ei * theta / kL, 1e-9 * ei * theta / kL) << segments;
    EXPECT_NEAR(r[1].moment.y(), 2 * ei * theta / kL, 1e-9 * ei * theta / kL);
    // Shear 6EIθ/L² balances the two moments.
    EXPECT_NEAR(std::abs(r[0].force.z()), 6 * ei * theta / (kL * kL), 1e-9 * ei * theta / (kL * kL));
    expect_reactions_balance(m, s, ei * theta / (kL * kL), ei * theta / kL);
  }
}

TEST(FloorDeformation, BeyondYieldBothEndsHingeAtMpAndTurnRigidlyBetweenThem) {
  const SeatModel m = fixed_fixed(2);  // one free node between the hinges
  const double ei = bending_stiffness(m);
  const double mp = m.beams[0].plastic_moment_y;
  const double d_y = mp * kL * kL / (6 * ei);
  const double d = 3 * d_y;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(m.dof_count);
  u(6 * 1 + 2) = d;
  const SeatState s = prescribe(m, u);
  // Both ends reach Mp together at d_y (6EId/L² at both), then hinge.
  ASSERT_GE(s.events.size(), 2u);
  EXPECT_EQ(s.plastic_hinge_count, 2);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(s.events[static_cast<std::size_t>(k)].kind, HingeEventKind::Formed);
    EXPECT_NEAR(s.events[static_cast<std::size_t>(k)].parameter, d_y / d, 1e-9);
  }
  const auto r = compute_floor_reactions(m, s);
  EXPECT_NEAR(std::abs(r[0].moment.y()), mp, 1e-9 * mp);
  EXPECT_NEAR(std::abs(r[1].moment.y()), mp, 1e-9 * mp);
  EXPECT_NEAR(std::abs(r[0].force.z()), 2 * mp / kL, 1e-9 * mp / kL);  // the shear stays 2Mp/L
  // Each hinge turns (d − d_y)/L at Mp.
  EXPECT_NEAR(s.plastic_work, 2 * mp * (d - d_y) / kL, 1e-9 * mp * d / kL);
  expect_reactions_balance(m, s, mp / kL, mp);
}

TEST(FloorDeformation, LoadsAfterThePreloadHoldItAndSuperposeWhileElastic) {
  // The dynamic coupling's calls (load only) keep the prescribed values; in the elastic range the
  // state is the sum of the preload's and the load's alone (linearity).
  const SeatModel m = fixed_fixed(4);
  const double d = 1e-4;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(m.dof_count);
  u(6 * 1 + 2) = d;
  SeatState s = prescribe(m, u);
  Eigen::VectorXd p = make_seat_load_vector(m);
  const int mid = 3;  // the middle one of the three interior nodes (add_member numbers them 2, 3, 4)
  add_nodal_load(m, p, mid, Vec3(0, 0, -50.0));
  ASSERT_EQ(advance_seat_state(m, s, p, {0.0, 1.0}), SeatUpdateStatus::Reached);
  EXPECT_EQ(s.plastic_hinge_count, 0);
  EXPECT_EQ(node_translation(s, 1).z(), d);
  EXPECT_EQ(s.support_displacement(6 * 1 + 2), d);
  SeatState load_only = make_seat_state(m);
  ASSERT_EQ(advance_seat_state(m, load_only, p), SeatUpdateStatus::Reached);
  const SeatState pre = prescribe(m, u);
  const auto r = compute_floor_reactions(m, s), r_load = compute_floor_reactions(m, load_only), r_pre = compute_floor_reactions(m, pre);
  for (std::size_t k = 0; k < r.size(); ++k) {
    EXPECT_LT((r[k].force - r_load[k].force - r_pre[k].force).norm(), 1e-9 * 50.0) << k;
    EXPECT_LT((r[k].moment - r_load[k].moment - r_pre[k].moment).norm(), 1e-9 * 50.0 * kL) << k;
  }
  EXPECT_LT((s.displacement - load_only.displacement - pre.displacement).norm(), 1e-12);
}

// An L-shaped frame held at one fully fixed fitting, rotated: it turns rigidly.
SeatModel cantilever_frame(bool second_fixed_support) {
  SeatDescription d;
  d.materials.push_back(test::aluminium());
  d.sections.push_back(make_round_tube(0.0254, 0.00165));
  const int a = add_node(d, Vec3::Zero()), b = add_node(d, Vec3(0, 0, 0.4)), c = add_node(d, Vec3(0.3, 0.1, 0.4));
  add_member(d, a, b, 2, 0, 0, Vec3::UnitX());
  add_member(d, b, c, 3, 0, 0, Vec3::UnitZ());
  const int e = add_node(d, Vec3(0.3, 0.1, 0.0));
  add_member(d, c, e, 2, 0, 0, Vec3::UnitX());
  d.supports.push_back(test::fixed_support(a));
  if (second_fixed_support) d.supports.push_back(test::fixed_support(e));
  return compile_seat_model(d);
}

TEST(FloorDeformation, FittingTurnedAloneMovesItsStructureRigidlyWithoutForces) {
  const double angle = 10.0 * std::acos(-1.0) / 180.0;
  const Vec3 axis = Vec3(0.3, 1.0, 0.2).normalized();
  for (FloorTranslation tr : {FloorTranslation::linearized, FloorTranslation::exact}) {
    const SeatModel m = cantilever_frame(false);
    const FloorRotation rot{{0}, axis, angle};
    const Eigen::VectorXd u = compute_floor_deformation(m, std::span(&rot, 1), tr);
    const SeatState s = prescribe(m, u);
    const Vec3 theta = angle * axis;
    for (int n = 0; n < static_cast<int>(m.description.nodes.size()); ++n) {
      // The small-displacement rigid motion about the fitting (the pivot: no translation).
      const Vec3 x = m.description.nodes[static_cast<std::size_t>(n)].position;
      EXPECT_LT((node_translation(s, n) - theta.cross(x)).norm(), 1e-12) << n;
      EXPECT_LT((node_rotation(s, n) - theta).norm(), 1e-12) << n;
    }
    for (const Vector12& f : s.beam_end_forces) EXPECT_LT(f.norm(), 1e-6);  // N, N m (stiffness x 1e-12 m)
    for (const FloorReaction& r : compute_floor_reactions(m, s)) {
      EXPECT_LT(r.force.norm(), 1e-6);
      EXPECT_LT(r.moment.norm(), 1e-6);
    }
  }
}

TEST(FloorDeformation, TwoFittingsTurnedTogetherStrainNothingWhenLinearized) {
  // Both fixed fittings of the frame turned about y through the first: with θ × r the pair
  // moves as one rigid body of the linear analysis (no forces); with the exact (R − I) r the
  // second fitting also closes in by (1 − cos θ) r, which the linear analysis reads as strain.
  const double angle = 10.0 * std::acos(-1.0) / 180.0;
  const SeatModel m = cantilever_frame(true);
  const int e = m.description.supports[1].node;
  const FloorRotation rot{{0, e}, Vec3::UnitY(), angle};
  const SeatState lin = prescribe(m, compute_floor_deformation(m, std::span(&rot, 1), FloorTranslation::linearized));
  for (const FloorReaction& r : compute_floor_reactions(m, lin)) EXPECT_LT(r.force.norm(), 1e-6);
  const Eigen::VectorXd exact = compute_floor_deformation(m, std::span(&rot, 1), FloorTranslation::exact);
  const Vec3 re = m.description.nodes[static_cast<std::size_t>(e)].position;  // pivot at the origin
  const Mat3 r_minus_i = Eigen::AngleAxisd(angle, Vec3::UnitY()).toRotationMatrix() - Mat3::Identity();
  EXPECT_LT((Vec3(exact.segment<3>(6 * e)) - r_minus_i * re).norm(), 1e-15);
  EXPECT_NEAR(exact(6 * e + 4), angle, 1e-15);
  SeatState s = make_seat_state(m);
  apply_floor_deformation(m, s, exact);  // (hinges form: the spurious strain is ~1 %)
  double largest = 0.0;
  for (const FloorReaction& r : compute_floor_reactions(m, s)) largest = std::max(largest, r.force.norm());
  EXPECT_GT(largest, 100.0);
}

TEST(FloorDeformation, SupportRigidFitRecoversARigidRotationOfTheSupports) {
  // Four supports turned together (linearized) about y through the first: the least-squares
  // rigid motion is that rotation, and the structure's deflection from it is zero.
  SeatDescription d;
  d.materials.push_back(test::aluminium());
  d.sections.push_back(make_round_tube(0.0254, 0.00165));
  const int a = add_node(d, Vec3(0, 0, 0)), b = add_node(d, Vec3(0.4, 0, 0)), c = add_node(d, Vec3(0.4, 0.5, 0)),
            e = add_node(d, Vec3(0, 0.5, 0));
  const int top = add_node(d, Vec3(0.2, 0.25, 0.4));
  for (int n : {a, b, c, e}) add_member(d, n, top, 2, 0, 0, Vec3::UnitX() + Vec3::UnitY());
  for (int n : {a, b, c, e}) d.supports.push_back({n, {true, true, true, false, false, false}});
  const SeatModel m = compile_seat_model(d);
  const double angle = 0.1;
  const FloorRotation rot{{a, b, c, e}, Vec3::UnitY(), angle};
  const Eigen::VectorXd u = compute_floor_deformation(m, std::span(&rot, 1), FloorTranslation::linearized);
  const SupportRigidMotion fit = fit_support_motion(m, u);
  EXPECT_LT((fit.rotation - angle * Vec3::UnitY()).norm(), 1e-8 * angle);  // the fit's regularisation is 1e-9 of A's trace
  EXPECT_LT((fit.translation - (angle * Vec3::UnitY()).cross(fit.center)).norm(), 1e-12);
  const SeatState s = prescribe(m, u);
  EXPECT_LT(largest_deflection_from(m, s, fit), 1e-8);
  // Without a preload the fit is zero and the measure is the plain largest translation.
  const SupportRigidMotion none = fit_support_motion(m, Eigen::VectorXd::Zero(m.dof_count));
  EXPECT_EQ(none.translation.norm(), 0.0);
  EXPECT_EQ(none.rotation.norm(), 0.0);
}

TEST(FloorDeformation, NonSupportOrTwiceListedNodeIsRejected) {
  const SeatModel m = cantilever_frame(true);
  const int e = m.description.supports[1].node;
  const FloorRotation not_support{{1}, Vec3::UnitY(), 0.1};
  EXPECT_THROW(compute_floor_deformation(m, std::span(&not_support, 1), FloorTranslation::linearized), std::invalid_argument);
  const FloorRotation both[2] = {{{0, e}, Vec3::UnitY(), 0.1}, {{e}, Vec3::UnitX(), 0.1}};
  EXPECT_THROW(compute_floor_deformation(m, both, FloorTranslation::linearized), std::invalid_argument);
}

TEST(FloorDeformation, PinnedStudRolledAboutItsOwnLinePrescribesNothing) {
  // A roll about the rail's line moves studs on it by nothing; a pinned stud holds no rotation.
  const SeatModel m = compile_seat_model([] {
    SeatDescription d;
    d.materials.push_back(test::aluminium());
    d.sections.push_back(make_round_tube(0.0254, 0.00165));
    const int a = add_node(d, Vec3(0, 0, 0)), b = add_node(d, Vec3(0.4, 0, 0)), top = add_node(d, Vec3(0.2, 0.1, 0.3));
    add_member(d, a, top, 1, 0, 0, Vec3::UnitY());
    add_member(d, b, top, 1, 0, 0, Vec3::UnitY());
    add_member(d, a, b, 1, 0, 0, Vec3::UnitZ());
    d.supports.push_back({a, {true, true, true, false, false, false}});
    d.supports.push_back({b, {true, true, true, false, false, false}});
    return d;
  }());
  const FloorRotation roll{{0, 1}, Vec3::UnitX(), 0.17};
  EXPECT_EQ(compute_floor_deformation(m, std::span(&roll, 1), FloorTranslation::exact).norm(), 0.0);
}

}  // namespace
}  // namespace seatsim
