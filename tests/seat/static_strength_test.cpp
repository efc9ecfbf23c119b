// Static strength under the emergency-landing load factors: a hand-calculable post, and the
// paper-like seat's equilibrium at design and collapse loads.
#include <gtest/gtest.h>

#include <cmath>

#include "paper_like_seat.hpp"
#include "seat/seat_loads.hpp"
#include "seat/static_strength.hpp"

namespace seatsim {
namespace static_strength_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace static_strength_test;
namespace static_strength_test {

// Σ reactions + Σ applied loads (forces, and moments about the origin) relative to the load size.
void expect_equilibrium(const SeatModel& m, const Eigen::VectorXd& applied, const std::vector<FloorReaction>& reactions,
                        double tol) {
  Vec3 f = Vec3::Zero(), mo = Vec3::Zero();
  double scale_f = 0.0, scale_m = 0.0;
  for (int n = 0; n < static_cast<int>(m.description.nodes.size()); ++n) {
    const Vec3 fn = applied.segment<3>(6 * n), mn = applied.segment<3>(6 * n + 3);
    const Vec3 x = m.description.nodes[n].position;
    f += fn;
    mo += x.cross(fn) + mn;
    scale_f += fn.norm();
    scale_m += x.cross(fn).norm() + mn.norm();
  }
  for (const FloorReaction& r : reactions) {
    const Vec3 x = m.description.nodes[r.node].position;
    f += r.force;
    mo += x.cross(r.force) + r.moment;
  }
  EXPECT_LT(f.norm(), tol * scale_f);
  EXPECT_LT(mo.norm(), tol * scale_m);
}

TEST(StaticStrength, CantileverPostCollapsesAtMpOverMgL) {
  // A post of height L fixed to the floor carrying the occupant at its top: forward load n m g
  // collapses it when n m g L = Mp (single hinge at the root).
  const double L = 0.2, mass = 77.0;
  SeatDescription d;
  d.materials.push_back(test::aluminium());
  d.sections.push_back(make_round_tube(0.05, 0.003));
  d.sections[0].area *= 1e4;  // no axial interaction in the hand calculation
  const int a = test::add_node(d, Vec3::Zero()), b = test::add_node(d, Vec3(0, 0, L));
  test::add_member(d, a, b, 2, 0, 0, Vec3::UnitX());
  d.supports.push_back(test::fixed_support(a));
  const SeatModel m = compile_seat_model(d);
  StaticStrengthCase c = make_emergency_landing_case(CertificationPart::Part25, LoadDirection::Forward, mass, {{b, 1.0}});
  c.include_seat_mass = false;
  const StaticStrengthResult r = run_static_strength(m, c);
  const double mp = d.materials[0].yield_strength * d.sections[0].plastic_modulus_y;
  const double n_c = mp / (mass * kStandardGravity * L);
  ASSERT_TRUE(r.collapsed);
  EXPECT_NEAR(r.collapse_load_factor / n_c, 1.0, 1e-9);
  EXPECT_NEAR(r.margin_of_safety, n_c / c.design_load_factor - 1.0, 1e-9);
  ASSERT_TRUE(r.has_first_hinge);
  EXPECT_EQ(r.first_hinge.element, 0);
  EXPECT_EQ(r.first_hinge.end, 0);
  // At the design load the floor holds −n m g X and the overturning moment n m g L about +Y.
  ASSERT_TRUE(r.design_load_reached);
  ASSERT_EQ(r.reactions_at_design.size(), 1u);
  const double load = c.design_load_factor * mass * kStandardGravity;
  EXPECT_NEAR(r.reactions_at_design[0].force.x() / -load, 1.0, 1e-12);
  EXPECT_NEAR(r.reactions_at_design[0].moment.y() / -(load * L), 1.0, 1e-12);
}

TEST(StaticStrength, PaperLikeSeatReactionsBalanceLoadsAtDesignAndCollapse) {
  const auto seat = test::make_paper_like_seat();
  const SeatModel m = compile_seat_model(seat.description);
  // Forward 9 g (25.561): 40 % at the lap-belt fittings on the rear pan corners, 30 % at the
  // crossmember (shoulder harness), 30 % on the pan's front nodes (thighs).
  std::vector<OccupantLoadPoint> pts{{seat.pan_node[0][0], 0.2}, {seat.pan_node[0][4], 0.2},
                                     {seat.back_top_left, 0.15}, {seat.back_top_right, 0.15},
                                     {seat.pan_node[4][1], 0.1},  {seat.pan_node[4][2], 0.1},
                                     {seat.pan_node[4][3], 0.1}};
  StaticStrengthCase c = make_emergency_landing_case(CertificationPart::Part25, LoadDirection::Forward, 77.0, pts);
  const StaticStrengthResult r = run_static_strength(m, c);
  const Eigen::VectorXd unit = build_unit_load_factor_loads(m, c);
  ASSERT_TRUE(r.collapsed);
  ASSERT_TRUE(r.has_first_hinge);
  EXPECT_LE(r.first_hinge.parameter, r.collapse_load_factor);
  if (r.design_load_reached) expect_equilibrium(m, c.design_load_factor * unit, r.reactions_at_design, 1e-9);
  expect_equilibrium(m, r.collapse_load_factor * unit, r.reactions_at_collapse, 1e-9);
  // The seat's own mass is part of the load: Σ F = (m_occ + m_seat) n g.
  double seat_mass = 0.0;
  for (double mn : m.node_mass) seat_mass += mn;
  Vec3 total = Vec3::Zero();
  for (const auto& fr : r.reactions_at_collapse) total += fr.force;
  EXPECT_NEAR(-total.x() / ((77.0 + seat_mass) * kStandardGravity * r.collapse_load_factor), 1.0, 1e-9);
}

TEST(StaticStrength, SeatBackCollapsesWhenBothSideMemberRootsHinge) {
  // Forward load only at the crossmember: each side member is a cantilever from the pan corner,
  // root moment 0.55 m x (half the load) and axial force along the reclined member; collapse
  // when both roots reach φ = M/Mp + (N/Np)² = 1 (the back swings forward about the roots).
  // The seat's bracing is not symmetric, so a small lateral moment also reaches the roots
  // (~1e-3 of Mp): tolerance 1e-5.
  const auto seat = test::make_paper_like_seat();
  const SeatModel m = compile_seat_model(seat.description);
  StaticStrengthCase c = make_emergency_landing_case(CertificationPart::Part25, LoadDirection::Forward, 20.0,
                                                     {{seat.back_top_left, 0.5}, {seat.back_top_right, 0.5}});
  c.include_seat_mass = false;
  const StaticStrengthResult r = run_static_strength(m, c);
  const double mp = m.beams[0].plastic_moment_y, np = m.beams[0].squash_load;
  const double f1 = 10.0 * kStandardGravity;  // N per side per g
  const double qa = std::pow(f1 * 0.12 / std::hypot(0.12, 0.55) / np, 2), qb = 0.55 * f1 / mp;
  const double n_c = (-qb + std::sqrt(qb * qb + 4.0 * qa)) / (2.0 * qa);
  ASSERT_TRUE(r.collapsed);
  EXPECT_NEAR(r.collapse_load_factor / n_c, 1.0, 1e-5);
  int formed = 0;
  for (const auto& e : r.events) formed += e.kind == HingeEventKind::Formed;
  EXPECT_EQ(formed, 2);  // the two roots, then the mechanism
}

TEST(StaticStrength, PaperLikeSeatElasticLoadsAreInEquilibrium) {
  // Cushion, back, belt and moment loads together, elastic: floor reactions balance them.
  const auto seat = test::make_paper_like_seat();
  const SeatModel m = compile_seat_model(seat.description);
  SeatState s = make_seat_state(m);
  Eigen::VectorXd p = make_seat_load_vector(m);
  distribute_pan_load(m, Vec3(0.17, 0.03, 0.4), Vec3(300, 40, -2500), p);
  distribute_back_load(m, Vec3(-0.05, 0.0, 0.70), Vec3(-600, 0, -100), p);
  add_nodal_load(m, p, seat.pan_node[0][0], Vec3(900, -200, 300), Vec3(5, -3, 2));
  ASSERT_EQ(advance_seat_state(m, s, p), SeatUpdateStatus::Reached);
  EXPECT_EQ(s.plastic_hinge_count, 0);
  expect_equilibrium(m, p, compute_floor_reactions(m, s), 1e-9);
  // Pinned fittings carry no moment.
  for (const auto& fr : compute_floor_reactions(m, s)) EXPECT_EQ(fr.moment.norm(), 0.0);
}

}  // namespace
}  // namespace seatsim
