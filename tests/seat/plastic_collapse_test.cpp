// Plastic hinges and event-to-event collapse against the textbook collapse loads of simple
// plastic theory (Neal, The Plastic Methods of Structural Analysis, 3rd ed. 1977, ch. 1–3;
// Horne, Plastic Theory of Structures, 2nd ed. 1979, ch. 2).
#include <gtest/gtest.h>

#include <cmath>

#include "seat/plastic_hinge.hpp"
#include "seat/seat_analysis.hpp"
#include "seat/seat_loads.hpp"
#include "seat_test_models.hpp"

namespace seatsim {
namespace plastic_collapse_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace plastic_collapse_test;
namespace plastic_collapse_test {

using test::add_member;
using test::add_node;

// A tube section with a very large area: axial force does not reduce Mp ((N/Np)² ~ 0) and axial
// strain is negligible, as simple plastic theory assumes.
Section rigid_axial_tube() {
  Section s = make_round_tube(0.03, 0.002);
  s.area *= 1e4;
  return s;
}

double plastic_moment(const SeatDescription& d) { return d.materials[0].yield_strength * d.sections[0].plastic_modulus_y; }

// Loads the structure proportionally (parameter = load factor on `unit`) until collapse.
SeatState load_to_collapse(const SeatModel& m, const Eigen::VectorXd& unit, double max_factor) {
  SeatState s = make_seat_state(m);
  EXPECT_EQ(advance_seat_state(m, s, max_factor * unit, {0.0, max_factor}), SeatUpdateStatus::Collapsed);
  return s;
}

SeatDescription fixed_fixed_beam(double L, double a, int& load_node) {
  SeatDescription d;
  d.materials.push_back(test::aluminium());
  d.sections.push_back(rigid_axial_tube());
  const int n0 = add_node(d, Vec3::Zero()), nl = add_node(d, Vec3(a, 0, 0)), n1 = add_node(d, Vec3(L, 0, 0));
  add_member(d, n0, nl, 2, 0, 0, Vec3::UnitY());
  add_member(d, nl, n1, 2, 0, 0, Vec3::UnitY());
  d.supports.push_back(test::fixed_support(n0));
  d.supports.push_back(test::fixed_support(n1));
  load_node = nl;
  return d;
}

TEST(PlasticCollapse, FixedFixedBeamCentralLoadCollapsesAt8MpOverL) {
  const double L = 0.8;
  int c = 0;
  const SeatDescription d = fixed_fixed_beam(L, L / 2, c);
  const SeatModel m = compile_seat_model(d);
  Eigen::VectorXd unit = make_seat_load_vector(m);
  add_nodal_load(m, unit, c, Vec3(0, 0, -1.0));  // 1 N: the load factor is the load in N
  const SeatState s = load_to_collapse(m, unit, 1e6);
  EXPECT_NEAR(s.collapse_parameter / (8.0 * plastic_moment(d) / L), 1.0, 1e-9);
  // Ends and centre reach Mp together (elastic moments PL/8 at all three): hinges at both
  // supports and under the load (one or two element ends at the load node).
  EXPECT_GE(s.plastic_hinge_count, 3);
}

TEST(PlasticCollapse, FixedFixedBeamOffCentreLoadFollowsHingeSequence) {
  // Load at a = L/3: elastic end moments P a b²/L² (near end), P a² b/L² (far end), under the
  // load 2 P a² b²/L³ (Roark Table 8.1 case 1d). First hinge at the near end at
  // P1 = Mp L²/(a b²); collapse at Pc = 2 Mp L/(a b) (Neal §2.4).
  const double L = 0.9, a = L / 3, b = L - a;
  int c = 0;
  const SeatDescription d = fixed_fixed_beam(L, a, c);
  const SeatModel m = compile_seat_model(d);
  Eigen::VectorXd unit = make_seat_load_vector(m);
  add_nodal_load(m, unit, c, Vec3(0, 0, -1.0));
  const SeatState s = load_to_collapse(m, unit, 1e6);
  const double mp = plastic_moment(d);
  EXPECT_NEAR(s.collapse_parameter / (2.0 * mp * L / (a * b)), 1.0, 1e-9);
  ASSERT_GE(s.events.size(), 3u);
  EXPECT_EQ(s.events[0].kind, HingeEventKind::Formed);
  EXPECT_EQ(s.events[0].element, 0);  // at the near support
  EXPECT_EQ(s.events[0].end, 0);
  EXPECT_NEAR(s.events[0].parameter / (mp * L * L / (a * b * b)), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(s.events[0].moment_y) / mp, 1.0, 1e-9);
}

TEST(PlasticCollapse, PortalFrameSwayMechanismAt4MpOverH) {
  // Fixed-base portal, equal Mp: sway mechanism H = 4 Mp / h (Neal §3.2; Horne §2.5).
  const double h = 0.5, L = 0.6;
  SeatDescription d;
  d.materials.push_back(test::aluminium());
  d.sections.push_back(rigid_axial_tube());
  const int a = add_node(d, Vec3::Zero()), b = add_node(d, Vec3(0, 0, h)), c = add_node(d, Vec3(L, 0, h)),
            e = add_node(d, Vec3(L, 0, 0));
  add_member(d, a, b, 2, 0, 0, Vec3::UnitX());
  add_member(d, b, c, 2, 0, 0, Vec3::UnitZ());
  add_member(d, e, c, 2, 0, 0, Vec3::UnitX());
  d.supports.push_back(test::fixed_support(a));
  d.supports.push_back(test::fixed_support(e));
  const SeatModel m = compile_seat_model(d);
  Eigen::VectorXd unit = make_seat_load_vector(m);
  add_nodal_load(m, unit, b, Vec3(1.0, 0, 0));
  const SeatState s = load_to_collapse(m, unit, 1e6);
  EXPECT_NEAR(s.collapse_parameter / (4.0 * plastic_moment(d) / h), 1.0, 1e-9);
}

TEST(PlasticCollapse, PortalFrameBeamMechanismAt8MpOverL) {
  // Central vertical load on the beam of the same portal: beam mechanism V = 8 Mp / L.
  const double h = 0.5, L = 0.6;
  SeatDescription d;
  d.materials.push_back(test::aluminium());
  d.sections.push_back(rigid_axial_tube());
  const int a = add_node(d, Vec3::Zero()), b = add_node(d, Vec3(0, 0, h)), mid = add_node(d, Vec3(L / 2, 0, h)),
            c = add_node(d, Vec3(L, 0, h)), e = add_node(d, Vec3(L, 0, 0));
  add_member(d, a, b, 2, 0, 0, Vec3::UnitX());
  add_member(d, b, mid, 2, 0, 0, Vec3::UnitZ());
  add_member(d, mid, c, 2, 0, 0, Vec3::UnitZ());
  add_member(d, e, c, 2, 0, 0, Vec3::UnitX());
  d.supports.push_back(test::fixed_support(a));
  d.supports.push_back(test::fixed_support(e));
  const SeatModel m = compile_seat_model(d);
  Eigen::VectorXd unit = make_seat_load_vector(m);
  add_nodal_load(m, unit, mid, Vec3(0, 0, -1.0));
  const SeatState s = load_to_collapse(m, unit, 1e6);
  EXPECT_NEAR(s.collapse_parameter / (8.0 * plastic_moment(d) / L), 1.0, 1e-9);
}

TEST(PlasticCollapse, AxialForceReducesCantileverCollapseLoad) {
  // Cantilever, tip load P (bending) with axial tension N = k P applied with it: the root hinge
  // forms (and the cantilever collapses) at P L / Mp + (k P / Np)² = 1 (yield condition).
  const double L = 0.4, k = 50.0;
  SeatDescription d;
  d.materials.push_back(test::aluminium());
  d.sections.push_back(make_solid_rectangle(0.01, 0.02));
  const int a = add_node(d, Vec3::Zero()), b = add_node(d, Vec3(L, 0, 0));
  add_member(d, a, b, 2, 0, 0, Vec3::UnitY());
  d.supports.push_back(test::fixed_support(a));
  const SeatModel m = compile_seat_model(d);
  Eigen::VectorXd unit = make_seat_load_vector(m);
  add_nodal_load(m, unit, b, Vec3(k, 0, -1.0));
  const SeatState s = load_to_collapse(m, unit, 1e9);
  const double mp = plastic_moment(d), np = d.materials[0].yield_strength * d.sections[0].area;
  // Positive root of (k/Np)² P² + (L/Mp) P − 1 = 0.
  const double qa = (k / np) * (k / np), qb = L / mp;
  const double pc = (-qb + std::sqrt(qb * qb + 4.0 * qa)) / (2.0 * qa);
  EXPECT_NEAR(s.collapse_parameter / pc, 1.0, 1e-9);
  EXPECT_LT(pc, mp / L);  // the reduction is real (about 20 % here)
}

TEST(PlasticCollapse, BiaxialBendingFollowsCircularInteraction) {
  // Tip loads Py = P, Pz = 2P on a rectangular cantilever: root moments Mz = P L, My = 2 P L;
  // collapse when sqrt((2PL/Mpy)² + (PL/Mpz)²) = 1.
  const double L = 0.3;
  SeatDescription d;
  d.materials.push_back(test::aluminium());
  d.sections.push_back(make_solid_rectangle(0.012, 0.025));
  d.sections[0].area *= 1e4;  // no axial interaction
  const int a = add_node(d, Vec3::Zero()), b = add_node(d, Vec3(L, 0, 0));
  add_member(d, a, b, 2, 0, 0, Vec3::UnitY());
  d.supports.push_back(test::fixed_support(a));
  const SeatModel m = compile_seat_model(d);
  Eigen::VectorXd unit = make_seat_load_vector(m);
  add_nodal_load(m, unit, b, Vec3(0, 1.0, 2.0));
  const SeatState s = load_to_collapse(m, unit, 1e9);
  const double sy = d.materials[0].yield_strength;
  const double mpy = sy * d.sections[0].plastic_modulus_y, mpz = sy * d.sections[0].plastic_modulus_z;
  const double pc = 1.0 / std::hypot(2.0 * L / mpy, L / mpz);
  EXPECT_NEAR(s.collapse_parameter / pc, 1.0, 1e-9);
}

TEST(PlasticCollapse, HingeUnloadsElasticallyOnLoadReversal) {
  // Fixed-fixed beam, load at L/3, taken past the first hinge and back to zero. Unloading is
  // elastic with the original stiffness, so the residual displacement equals the loaded
  // displacement minus the elastic response of the virgin beam to the peak load; reloading to
  // the peak retraces the unloading line without new hinges (shakedown).
  const double L = 0.9, a = L / 3, b = L - a;
  int c = 0;
  SeatDescription d = fixed_fixed_beam(L, a, c);
  const SeatModel m = compile_seat_model(d);
  const double mp = plastic_moment(d);
  const double p1 = mp * L * L / (a * b * b), pc = 2.0 * mp * L / (a * b);
  const double peak = 0.5 * (p1 + pc);  // one hinge (near support) formed, not yet a mechanism
  Eigen::VectorXd unit = make_seat_load_vector(m);
  add_nodal_load(m, unit, c, Vec3(0, 0, -1.0));
  SeatState s = make_seat_state(m);
  ASSERT_EQ(advance_seat_state(m, s, peak * unit, {0, peak}), SeatUpdateStatus::Reached);
  EXPECT_EQ(s.plastic_hinge_count, 1);
  const Eigen::VectorXd u_peak = s.displacement;
  ASSERT_EQ(advance_seat_state(m, s, 0.0 * unit, {peak, 0}), SeatUpdateStatus::Reached);
  EXPECT_EQ(s.plastic_hinge_count, 0);
  ASSERT_EQ(s.events.back().kind, HingeEventKind::Unloaded);
  EXPECT_NEAR(s.events.back().parameter, peak, 1e-9 * peak);  // closes at once on reversal
  // Elastic response of the virgin beam (yield strength raised so nothing yields).
  SeatDescription de = d;
  de.materials[0].yield_strength *= 1e6;
  const SeatModel me = compile_seat_model(de);
  SeatState se = make_seat_state(me);
  ASSERT_EQ(advance_seat_state(me, se, peak * unit), SeatUpdateStatus::Reached);
  const Eigen::VectorXd residual_expected = u_peak - se.displacement;
  EXPECT_GT(residual_expected.norm(), 1e-3 * u_peak.norm());
  EXPECT_NEAR((s.displacement - residual_expected).norm() / residual_expected.norm(), 0.0, 1e-9);
  // Reload to the peak: elastic, back to the same displacement.
  const std::size_t events_before = s.events.size();
  ASSERT_EQ(advance_seat_state(m, s, peak * unit, {0, peak}), SeatUpdateStatus::Reached);
  EXPECT_LE(s.events.size(), events_before + 1);  // at most the same hinge re-forming at the peak
  EXPECT_NEAR((s.displacement - u_peak).norm() / u_peak.norm(), 0.0, 1e-9);
}

TEST(PlasticCollapse, PlasticWorkMatchesHingeRotationsTimesMp) {
  // Once collapsed, the dissipated work equals Σ Mp |θp| over the hinges (perfect plasticity).
  const double L = 0.9, a = L / 3;
  int c = 0;
  const SeatDescription d = fixed_fixed_beam(L, a, c);
  const SeatModel m = compile_seat_model(d);
  Eigen::VectorXd unit = make_seat_load_vector(m);
  add_nodal_load(m, unit, c, Vec3(0, 0, -1.0));
  const SeatState s = load_to_collapse(m, unit, 1e6);
  double sum = 0.0;
  for (const auto& hs : s.hinges)
    for (const auto& h : hs) sum += plastic_moment(d) * h.plastic_deformation.tail<2>().norm();
  EXPECT_GT(s.plastic_work, 0.0);
  EXPECT_NEAR(s.plastic_work / sum, 1.0, 1e-9);
}

// Bending strain energy of the elastic members from their end moments: the moment varies
// linearly along an unloaded span, M(x) = −Ma (1 − x/L) + Mb x/L, so ∫ M²/2EI dx =
// L (Ma² − Ma Mb + Mb²) / 6EI per bending plane (Euler–Bernoulli; the axial and torsional terms
// vanish here). The plastic hinges are at the ends and store nothing.
double bending_energy(const SeatModel& m, const SeatState& s) {
  const auto& d = m.description;
  double u = 0.0;
  for (std::size_t e = 0; e < d.beams.size(); ++e) {
    const Section& sec = d.sections[static_cast<std::size_t>(d.beams[e].section)];
    const double young = d.materials[static_cast<std::size_t>(d.beams[e].material)].youngs_modulus;
    const double len = m.beams[e].length;
    const Vector12& f = s.beam_end_forces[e];
    for (const auto& [k, inertia] : {std::pair{4, sec.second_moment_y}, std::pair{5, sec.second_moment_z}}) {
      const double ma = f(k), mb = f(6 + k);
      u += len * (ma * ma - ma * mb + mb * mb) / (6.0 * young * inertia);
    }
  }
  return u;
}

TEST(PlasticCollapse, LoadWorkIsStrainEnergyPlusPlasticWork) {
  // Energy balance of the event-to-event path (the conservation law the coupled run's check
  // "plastic work <= load work" rests on): W_load = U + W_plastic, with U from the end moments.
  // Elastic part first: Clapeyron, W = P δ / 2 = U.
  const double L = 0.9, a = L / 3;
  int c = 0;
  const SeatDescription d = fixed_fixed_beam(L, a, c);
  const SeatModel m = compile_seat_model(d);
  Eigen::VectorXd unit = make_seat_load_vector(m);
  add_nodal_load(m, unit, c, Vec3(0, 0, -1.0));
  SeatState e = make_seat_state(m);
  const double p_first = 0.5 * plastic_moment(d) * L * L / (a * (L - a) * (L - a));  // half the first-yield load: Mp at the near support, P a b² / L² (b = L − a)
  ASSERT_EQ(advance_seat_state(m, e, p_first * unit, {0, p_first}), SeatUpdateStatus::Reached);
  ASSERT_EQ(e.plastic_hinge_count, 0);
  const double delta = -node_translation(e, c).z();
  EXPECT_NEAR(e.external_work / (0.5 * p_first * delta), 1.0, 1e-9);
  EXPECT_NEAR(bending_energy(m, e) / e.external_work, 1.0, 1e-6);
  // To collapse: hinges at the near support, then under the load, then the far support.
  const SeatState s = load_to_collapse(m, unit, 1e6);
  ASSERT_GE(s.plastic_hinge_count, 3);
  EXPECT_GT(s.plastic_work, 0.0);
  EXPECT_LT(s.plastic_work, s.external_work);
  EXPECT_NEAR((bending_energy(m, s) + s.plastic_work) / s.external_work, 1.0, 1e-6);
}

TEST(PlasticHinge, YieldCrossingIsExactForQuadraticPath) {
  // φ along the path: |Mz0 + λ dMz|/Mpz = 1 with My = N = 0 -> λ = (Mpz − Mz0)/dMz.
  const HingeCapacity cap{1e5, 200.0, 100.0};
  const double l = find_yield_crossing(cap, {0.0, 0.0, 30.0}, {0.0, 0.0, 100.0});
  EXPECT_NEAR(l, 0.7, 1e-14);
  // Combined: dN = Np, dMz = Mpz: λ + λ² = 1 -> λ = (√5 − 1)/2.
  EXPECT_NEAR(find_yield_crossing(cap, {0, 0, 0}, {1e5, 0, 100}), 0.5 * (std::sqrt(5.0) - 1.0), 1e-13);
  EXPECT_TRUE(std::isinf(find_yield_crossing(cap, {0, 0, 10}, {0, 0, 20})));
}

}  // namespace
}  // namespace seatsim
