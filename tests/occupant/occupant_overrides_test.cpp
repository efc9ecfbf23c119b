// Occupant overrides (issue 3): occupant.segments / joints_override / surfaces in a case reach the
// model the dynamics uses, in the documented order, each checked against an independent answer
// (Newton's second law for the whole body, the closed-form moment of inertia of a hinged leaf
// segment, the closed-form motion of a physical pendulum and energy conservation into its stop).
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <cmath>
#include <string>

#include "../dynamics/test_model.hpp"  // rk4_step, set_random_state
#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/mass_matrix.hpp"
#include "io/case.hpp"
#include "occupant/builtin_occupants.hpp"
#include "occupant/occupant_overrides.hpp"
#include "sim/compile_case.hpp"

namespace seatsim {
namespace occupant_overrides_test {

constexpr double kG = 9.80665;
constexpr double kDeg = kPi / 180.0;

Model compile(const std::string& occupant_yaml) {
  const std::string text = "name: ov\nsimulation: {duration: 0.01 s, output_interval: 1 ms}\n" + occupant_yaml;
  return compile_model(parse_case(text, "ov.yaml"));
}

bool has_assumption(const Model& m, const std::string& key) {
  for (const Assumption& a : m.assumptions)
    if (a.key == key) return true;
  return false;
}

constexpr int kHead = index(Segment::kHead);
constexpr int kForearmL = index(Segment::kForearmL);
constexpr int kElbowL = index(Joint::kElbowL);
constexpr int kElbowV = kSegmentLayout[kForearmL].v_index;  // 19
constexpr int kElbowQ = kSegmentLayout[kForearmL].q_index;  // 24

TEST(OccupantOverrides, SurfaceNamesOfTheSchemaAreThoseOfTheBuiltInOccupants) {
  for (OccupantKind k : {OccupantKind::kHybrid2Dummy50, OccupantKind::kHuman50Male}) {
    const OccupantModel m = make_occupant(k, JointKind::kHuman);
    ASSERT_EQ(m.surfaces.size(), kBuiltinSurfaceNames.size());
    for (std::size_t i = 0; i < m.surfaces.size(); ++i) EXPECT_EQ(m.surfaces[i].name, kBuiltinSurfaceNames[i]) << i;
  }
}

// +1 kg on the head: the total grows by exactly 1 kg, nothing else changes, and the whole body
// obeys Newton's second law with the new mass: with no external load, sum m_i a_i = M g in any
// state (joint moments, damping and dummy friction are internal).
TEST(OccupantOverrides, HeadMassOverrideAddsExactlyOneKilogramAndNewtonsSecondLawHolds) {
  const Model base = compile("");
  const double head = base.occupant.segments[kHead].mass;
  const Model over = compile(fmt::format("occupant:\n  segments:\n    head: {{mass: {:.17g} kg}}\n", head + 1.0));
  EXPECT_NEAR(total_mass(over.occupant) - total_mass(base.occupant), 1.0, 1e-12);
  for (int s = 0; s < kNumSegments; ++s)
    if (s != kHead) {
      EXPECT_EQ(over.occupant.segments[s].mass, base.occupant.segments[s].mass) << s;
    }
  EXPECT_TRUE(has_assumption(over, "occupant.segments.head.mass"));
  EXPECT_TRUE(has_assumption(over, "occupant.overrides.joint_resistance"));
  EXPECT_FALSE(has_assumption(base, "occupant.overrides.joint_resistance"));

  const OccupantModel& m = over.occupant;
  OccupantData d;
  testing::set_random_state(d, 7, 2.0);
  const Vec3 g(0, 0, -kG);
  compute_kinematics(m, d);
  clear_external_wrenches(d);
  compute_forward_dynamics(m, d, g);
  compute_accelerations_and_reactions(m, d, g);
  Vec3 momentum_rate = Vec3::Zero();
  for (int s = 0; s < kNumSegments; ++s) momentum_rate += m.segments[s].mass * d.acceleration[s];
  const double mg = total_mass(m) * kG;
  EXPECT_NEAR((momentum_rate - total_mass(m) * g).norm() / mg, 0.0, 1e-10) << momentum_rate.transpose();
}

// A leaf segment on a hinge about y: its diagonal term of A(q) is its moment of inertia about the
// joint axis, I_yy + m (r_x^2 + r_z^2) with r the CoM from the joint (parallel-axis theorem), in any
// posture. The override must be the I_yy the mass matrix uses.
TEST(OccupantOverrides, InertiaOverrideIsTheHingeDiagonalOfTheMassMatrix) {
  const Model base = compile("");
  const Model over = compile("occupant:\n  segments:\n    forearm_l: {inertia: [0.003 kg*m^2, 0.040 kg*m^2, 0.041 kg*m^2]}\n");
  EXPECT_EQ(over.occupant.segments[kForearmL].inertia, Vec3(0.003, 0.040, 0.041));
  for (const double forearm_pitch : {0.0, 0.7}) {
    SeatedPosture p;
    p.forearm_pitch = forearm_pitch;
    p.chest_pitch = 0.2;
    OccupantData d, d0;
    place_seated(over.occupant, p, d);
    place_seated(base.occupant, p, d0);
    compute_mass_matrix(over.occupant, d);
    compute_mass_matrix(base.occupant, d0);
    const Vec3 r = -over.occupant.joints[kElbowL].in_child;
    const double m = over.occupant.segments[kForearmL].mass;
    const double closed = 0.040 + m * (r.x() * r.x() + r.z() * r.z());
    EXPECT_NEAR(d.mass_matrix(kElbowV, kElbowV), closed, 1e-12);
    EXPECT_GT(std::abs(d.mass_matrix(kElbowV, kElbowV) - d0.mass_matrix(kElbowV, kElbowV)), 0.01);
  }
}

// mass_center_shift moves the CoM within the segment: the mass-matrix term follows the new lever
// arm r + shift, while the elbow centre and the hand surface stay where they were on the body.
TEST(OccupantOverrides, MassCentreShiftMovesTheCentreButNotTheJointOrTheSurfaces) {
  const Model base = compile("");
  const Model over = compile("occupant:\n  segments:\n    forearm_l: {mass_center_shift: [20 mm, 0, 10 mm]}\n");
  const Vec3 shift(0.020, 0.0, 0.010);
  OccupantData d, d0;
  place_seated(over.occupant, SeatedPosture{}, d);
  place_seated(base.occupant, SeatedPosture{}, d0);
  compute_mass_matrix(over.occupant, d);
  const Vec3 r = -base.occupant.joints[kElbowL].in_child + shift;
  const SegmentProperties& s = base.occupant.segments[kForearmL];
  EXPECT_NEAR(d.mass_matrix(kElbowV, kElbowV), s.inertia.y() + s.mass * (r.x() * r.x() + r.z() * r.z()), 1e-12);
  EXPECT_NEAR((d.position[kForearmL] - d0.position[kForearmL] - d0.rotation[kForearmL] * shift).norm(), 0.0, 1e-12);
  auto elbow = [&](const Model& mm, const OccupantData& dd) {
    return Vec3(dd.position[kForearmL] + dd.rotation[kForearmL] * mm.occupant.joints[kElbowL].in_child);
  };
  EXPECT_NEAR((elbow(over, d) - elbow(base, d0)).norm(), 0.0, 1e-12);
  for (std::size_t k = 0; k < base.occupant.surfaces.size(); ++k) {
    const BodySurface& a = base.occupant.surfaces[k];
    const BodySurface& b = over.occupant.surfaces[k];
    const auto i = static_cast<std::size_t>(a.segment);
    const Vec3 ca = d0.position[i] + d0.rotation[i] * a.offset, cb = d.position[i] + d.rotation[i] * b.offset;
    EXPECT_NEAR((ca - cb).norm(), 0.0, 1e-12) << a.name;
  }
}

// Overrides come after scaling and are not scaled: a 90 kg occupant with a 5 kg head has exactly
// 90 - (scaled head) + 5 kg; the explicit joint value wins over the re-derived one.
TEST(OccupantOverrides, OverridesApplyAfterScalingAndExplicitJointValuesWin) {
  const Model scaled = compile("occupant:\n  mass: 90 kg\n");
  const Model over = compile(
      "occupant:\n  mass: 90 kg\n  segments:\n    head: {mass: 5 kg}\n"
      "  joints_override:\n    elbow_l: {damping: 0.7 N*m*s/rad}\n    knee_r: {lower_limit: -60 deg}\n");
  EXPECT_NEAR(total_mass(scaled.occupant), 90.0, 1e-9);
  EXPECT_EQ(over.occupant.segments[kHead].mass, 5.0);
  EXPECT_NEAR(total_mass(over.occupant), 90.0 - scaled.occupant.segments[kHead].mass + 5.0, 1e-9);
  EXPECT_EQ(over.occupant.resistance[kElbowL].damping, 0.7);
  EXPECT_NEAR(over.occupant.resistance[index(Joint::kKneeR)].lower_limit, -60 * kDeg, 1e-15);
  // The other joints' constants are the documented rule applied to the overridden body.
  OccupantModel manual = scaled.occupant;
  manual.segments[kHead].mass = 5.0;
  derive_joint_resistance(manual, manual.joint_kind);
  EXPECT_EQ(over.occupant.resistance[index(Joint::kUpperNeck)].damping, manual.resistance[index(Joint::kUpperNeck)].damping);
  EXPECT_NE(manual.resistance[index(Joint::kUpperNeck)].damping, scaled.occupant.resistance[index(Joint::kUpperNeck)].damping);
  EXPECT_EQ(over.occupant.resistance[index(Joint::kKneeL)].lower_limit, manual.resistance[index(Joint::kKneeL)].lower_limit);
}

TEST(OccupantOverrides, SurfaceOverridesSetTheShapesSize) {
  const Model over = compile(
      "occupant:\n  surfaces:\n    hand_l: {radius: 50 mm, offset: [0.15 m, 0, 0]}\n"
      "    neck: {radius: 60 mm, half_length: 45 mm}\n    head: {semi_axes: [0.1 m, 0.08 m, 0.12 m]}\n");
  const auto& s = over.occupant.surfaces;
  EXPECT_EQ(s[10].name, "hand_l");
  EXPECT_NEAR((s[10].semi_axes - Vec3::Constant(0.05)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((s[10].offset - Vec3(0.15, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((s[1].semi_axes - Vec3(0.06, 0.06, 0.045)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((s[0].semi_axes - Vec3(0.1, 0.08, 0.12)).norm(), 0.0, 1e-15);
  EXPECT_TRUE(has_assumption(over, "occupant.surfaces.neck.half_length"));
}

// `seatsim show` prints expanded_yaml: the overrides must survive the round trip, in SI.
TEST(OccupantOverrides, ExpandedCaseKeepsTheOverrides) {
  const std::string text =
      "occupant:\n  segments:\n    head: {mass: 10 lb, mass_center_shift: [0, 0, 5 mm]}\n"
      "  joints_override:\n    knee_l: {upper_limit: 20 deg}\n  surfaces:\n    foot_r: {semi_axes: [5 in, 2 in, 1.5 in]}\n";
  const Case a = parse_case(text, "a.yaml");
  const Case b = parse_case(expanded_yaml(a), "b.yaml");
  for (const char* key : {"occupant.segments.head.mass", "occupant.joints_override.knee_l.upper_limit"}) {
    EXPECT_TRUE(b.node(key).given) << key;
    EXPECT_DOUBLE_EQ(b.number(key), a.number(key)) << key;
  }
  EXPECT_DOUBLE_EQ(b.number("occupant.segments.head.mass"), 10 * 0.45359237);
  EXPECT_EQ(b.vector("occupant.surfaces.foot_r.semi_axes"), a.vector("occupant.surfaces.foot_r.semi_axes"));
  EXPECT_EQ(b.vector("occupant.segments.head.mass_center_shift")[2], 0.005);
  EXPECT_FALSE(b.node("occupant.segments.chest.mass").given);  // absent stays absent
}

TEST(OccupantOverrides, UnknownNamesAreErrorsListingTheValidOnes) {
  auto message = [](const std::string& text) {
    try {
      parse_case(text, "u.yaml");
    } catch (const CaseError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string seg = message("occupant:\n  segments:\n    torso: {mass: 20 kg}\n");
  EXPECT_NE(seg.find("u.yaml:3:5: occupant.segments.torso: unknown key"), std::string::npos) << seg;
  EXPECT_NE(seg.find("pelvis, chest, neck, head, upper_arm_l, upper_arm_r, forearm_l, forearm_r, thigh_l, thigh_r, "
                     "leg_l, leg_r"),
            std::string::npos)
      << seg;
  const std::string joint = message("occupant:\n  joints_override:\n    neck: {damping: 1}\n");
  EXPECT_NE(joint.find("lumbar, lower_neck, upper_neck, shoulder_l, shoulder_r, elbow_l, elbow_r, hip_l, hip_r, "
                       "knee_l, knee_r"),
            std::string::npos)
      << joint;
  const std::string key = message("occupant:\n  segments:\n    head: {weight: 5 kg}\n");
  EXPECT_NE(key.find("occupant.segments.head.weight: unknown key"), std::string::npos) << key;
  EXPECT_NE(key.find("mass, inertia, mass_center_shift"), std::string::npos) << key;
}

// The left forearm alone (every other DOF locked: a physical pendulum about the elbow, horizontal
// at angle 0 in the reference position) falls from rest under gravity into its upper stop,
// overridden to 30 deg, with all damping off. Independent answers:
//  - the time it reaches 30 deg is the closed form of a pendulum released from the horizontal,
//    t = integral_0^theta dphi / sqrt(2 m g d sin(phi) / I_A), I_A = I_yy + m d^2;
//  - its deepest angle in the stop follows from energy conservation, m g d sin(theta_max) = work of
//    the stop spring, k w^2 / 6 + k e (e - w) / 2 for an excess e beyond the onset w (the C1
//    spring of joint_resistance.hpp integrated by hand).
// With the built-in limit (90 deg) the same pendulum passes 30 deg freely.
TEST(OccupantOverrides, JointLimitOverrideMovesWhereThePendulumHitsItsStop) {
  const std::string joints = "occupant:\n  type: human_50th\n  joints_override:\n    elbow_l: {";
  const Model over = compile(joints + "upper_limit: 30 deg, damping: 0, stop_damping: 0}\n");
  const Model free = compile(joints + "damping: 0, stop_damping: 0}\n");
  OccupantModel m = over.occupant, m0 = free.occupant;
  m.locked.fill(true);
  m.locked[kElbowV] = false;
  m0.locked = m.locked;
  const JointResistance& r = m.resistance[kElbowL];
  ASSERT_EQ(r.friction_torque, 0.0);
  ASSERT_NEAR(r.upper_limit, 30 * kDeg, 1e-15);
  const double mass = m.segments[kForearmL].mass;
  const double dist = m.joints[kElbowL].in_child.norm();  // CoM on the forearm's x axis
  const double ia = m.segments[kForearmL].inertia.y() + mass * dist * dist;
  const double limit = r.upper_limit;

  // Closed-form time to the limit (substitution phi = u^2 removes the 1/sqrt singularity; Simpson).
  const double k = 2.0 * mass * kG * dist / ia;
  auto f = [&](double u) { return u == 0.0 ? 2.0 / std::sqrt(k) : 2.0 * u / std::sqrt(k * std::sin(u * u)); };
  const int n = 2000;
  const double b = std::sqrt(limit), hu = b / n;
  double t_closed = f(0.0) + f(b);
  for (int i = 1; i < n; ++i) t_closed += (i % 2 ? 4.0 : 2.0) * f(i * hu);
  t_closed *= hu / 3.0;

  // Deepest angle from energy: bisection on m g d sin(limit + e) = W(e).
  const double ks = r.stop_stiffness, w = r.stop_onset;
  auto work = [&](double e) { return e < w ? ks * e * e * e / (6.0 * w) : ks * w * w / 6.0 + ks * e * (e - w) / 2.0; };
  double lo = 0.0, hi = 0.5;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (work(mid) < mass * kG * dist * std::sin(limit + mid) ? lo : hi) = mid;
  }
  const double theta_max_closed = limit + lo;

  const Vec3 g(0, 0, -kG);
  OccupantData d, d0;
  place_seated(m, SeatedPosture{}, d);
  place_seated(m0, SeatedPosture{}, d0);
  VecQ q = d.q, q0 = d0.q;
  VecV v = d.v, v0 = d0.v;
  const double h = 1e-5;
  double t = 0.0, t_hit = -1.0, theta_max = 0.0;
  for (int step = 0; step < 100000; ++step) {
    const double before = q[kElbowQ];
    testing::rk4_step(m, d, q, v, h, g);
    testing::rk4_step(m0, d0, q0, v0, h, g);
    t += h;
    if (t_hit < 0.0 && q[kElbowQ] >= limit)  // linear interpolation inside the step
      t_hit = t - h + h * (limit - before) / (q[kElbowQ] - before);
    theta_max = std::max(theta_max, q[kElbowQ]);
    if (t_hit > 0.0 && v[kElbowV] < 0.0) break;  // turned back out of the stop
  }
  ASSERT_GT(t_hit, 0.0) << "the forearm never reached its new limit";
  EXPECT_NEAR(t_hit, t_closed, 1e-6 * t_closed) << "closed form " << t_closed << " s";
  EXPECT_NEAR(theta_max, theta_max_closed, 1e-4 * kDeg) << theta_max / kDeg << " deg";
  EXPECT_LT(theta_max, limit + 5 * kDeg);
  EXPECT_GT(q0[kElbowQ], theta_max) << "with the built-in limit (90 deg) it passes where the new stop turned it back";
}

}  // namespace occupant_overrides_test
}  // namespace seatsim
