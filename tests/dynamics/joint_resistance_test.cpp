// Joint resistance (paper "Joint Resistance"): the stop law, the dummy constant moment and the
// damper sign, against the closed forms of the parameter table.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dynamics/joint_resistance.hpp"
#include "dynamics/kinematics.hpp"
#include "math/rotation.hpp"
#include "test_model.hpp"

namespace seatsim {
namespace joint_resistance_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace joint_resistance_test;
namespace joint_resistance_test {

JointResistance spring_only() {
  JointResistance j;
  j.lower_limit = -0.6;
  j.upper_limit = 0.5;
  j.stop_stiffness = 400.0;
  j.stop_onset = 0.02;
  return j;
}

TEST(JointResistance, HumanMomentIsZeroInsideRangeAndFollowsStopLawBeyond) {
  const JointResistance j = spring_only();
  for (double a : {-0.59, -0.3, 0.0, 0.2, 0.49}) EXPECT_EQ(compute_hinge_resistance(j, a, 0.0), 0.0) << a;
  // Onset: k x^2 / (2 w); beyond: k (x - w / 2); opposite sign at the lower limit.
  EXPECT_NEAR(compute_hinge_resistance(j, 0.51, 0.0), -400.0 * 0.01 * 0.01 / 0.04, 1e-12);
  EXPECT_NEAR(compute_hinge_resistance(j, 0.7, 0.0), -400.0 * (0.2 - 0.01), 1e-12);
  EXPECT_NEAR(compute_hinge_resistance(j, -0.9, 0.0), 400.0 * (0.3 - 0.01), 1e-12);
  // C1 at the end of the onset: value and slope continuous.
  const double e = 1e-7;
  const double below = compute_hinge_resistance(j, 0.52 - e, 0.0), above = compute_hinge_resistance(j, 0.52 + e, 0.0);
  EXPECT_NEAR(below, above, 1e-4);
  EXPECT_NEAR((above - below) / (2 * e), -400.0, 1e-2);
}

TEST(JointResistance, BallStopActsAlongRotationAxisOnItsAngle) {
  const JointResistance j = spring_only();
  const Vec3 axis = Vec3(1, -2, 0.5).normalized();
  EXPECT_LT(compute_ball_resistance(j, 0.4 * axis, Vec3::Zero()).norm(), 1e-15);
  const Vec3 m = compute_ball_resistance(j, 0.8 * axis, Vec3::Zero());
  EXPECT_LT((m + 400.0 * (0.3 - 0.01) * axis).norm(), 1e-12);
}

TEST(JointResistance, DummyConstantMomentOpposesMotionWithTheSetTorque) {
  JointResistance j;
  j.friction_torque = 12.6;  // e.g. the shoulder "1 g" torque of data.md §3.2
  j.friction_rate = 0.2;
  for (double rate : {2.0, 10.0, -5.0}) {
    const double m = compute_hinge_resistance(j, 0.1, rate);
    EXPECT_NEAR(m, -12.6 * std::tanh(rate / 0.2), 1e-12);
    EXPECT_NEAR(std::abs(m), 12.6, 12.6 * 1e-3) << rate;  // constant once |rate| >> 0.2 rad/s
    EXPECT_LT(m * rate, 0.0);
  }
  EXPECT_EQ(compute_hinge_resistance(j, 0.1, 0.0), 0.0);  // smooth through zero rate
  const Vec3 w(3.0, -4.0, 0.0);
  const Vec3 mb = compute_ball_resistance(j, Vec3::Zero(), w);
  EXPECT_NEAR(mb.norm(), 12.6 * std::tanh(5.0 / 0.2), 1e-12);
  EXPECT_LT((mb.normalized() + w.normalized()).norm(), 1e-14);
}

TEST(JointResistance, DampingAndFrictionNeverAddEnergy) {
  // Power of the resistance at random states inside the limits: R . v <= 0.
  OccupantModel m = testing::make_random_model(21);
  for (JointResistance& r : m.resistance) {
    r.upper_limit = 3.5;  // no stop engaged
    r.lower_limit = -3.5;
    r.damping = 2.0;
    r.friction_torque = 5.0;
  }
  OccupantData d;
  for (unsigned s = 0; s < 20; ++s) {
    testing::set_random_state(d, 100 + s, 3.0);
    compute_joint_resistance(m, d);
    EXPECT_LT(d.joint_resistance.dot(d.v), 0.0);
    EXPECT_LT(d.joint_resistance.head<6>().norm(), 1e-300);  // the free pelvis has no joint
  }
}

TEST(JointResistance, StopSpringIsConservativeAlongAPath) {
  // Work of the ball stop moment along a closed path in rotation space is zero, and along an open
  // path equals minus the change of V(|phi|) = integral of the stop moment.
  const JointResistance j = spring_only();
  auto potential = [&](double angle) {
    // V = int_0^x M(s) ds for the C1 law.
    const double x = angle - j.upper_limit, w = j.stop_onset, k = j.stop_stiffness;
    if (x <= 0) return 0.0;
    if (x < w) return k * x * x * x / (6 * w);
    return k * w * w / 6 + k * ((x - w / 2) * (x - w / 2) - (w / 2) * (w / 2)) / 2;
  };
  // Path phi(t) = (0.9 + 0.3 sin t) along a rotating axis; relative angular velocity w from the
  // quaternion path by finite differences (child axes).
  const int n = 20000;
  double work = 0.0;
  auto phi_at = [](double t) -> Vec3 {
    return (0.9 + 0.3 * std::sin(t)) * Vec3(std::cos(0.5 * t), std::sin(0.5 * t), 0.3).normalized();
  };
  const double t1 = 2.0;
  for (int i = 0; i < n; ++i) {
    const double ta = t1 * i / n, tb = t1 * (i + 1) / n, tm = 0.5 * (ta + tb);
    const Quat qa = quat_from_rotation_vector(phi_at(ta)), qb = quat_from_rotation_vector(phi_at(tb));
    const Vec3 dtheta = rotation_vector_from_quat(qa.conjugate() * qb);  // child-axes increment
    work += compute_ball_resistance(j, phi_at(tm), Vec3::Zero()).dot(dtheta);
  }
  const double dv = potential(phi_at(t1).norm()) - potential(phi_at(0.0).norm());
  EXPECT_NEAR(work, -dv, 1e-5 * std::abs(dv));
  EXPECT_GT(std::abs(dv), 1.0);
}

}  // namespace
}  // namespace seatsim

namespace seatsim {
namespace joint_resistance_test {

// Potential of the per-axis (lumbar) stop, from its definition: the excess along the ray
// e = |phi| (1 - 1/s), s = |D^-1 phi|, V = integral of the stop moment over the excess (Simpson).
double anisotropic_potential(const JointResistance& j, const Vec3& phi) {
  Vec3 lim;
  for (int i = 0; i < 3; ++i) lim[i] = phi[i] >= 0.0 ? j.ball_limit_positive[i] : j.ball_limit_negative[i];
  const double s = phi.cwiseQuotient(lim).norm();
  if (s <= 1.0) return 0.0;
  const double e = phi.norm() * (1.0 - 1.0 / s);
  constexpr int n = 2000;
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    sum += w * compute_stop_moment(j, e * k / n);
  }
  return sum * e / (3.0 * n);
}

// Second method: the moment's power equals -dV/dt along the joint's real motion, the quaternion
// advanced by q (x) exp(w dt / 2) with w in child axes (central differences). This checks the
// rotation-vector Jacobian J_r^-T of the stop, so that it neither makes nor loses energy.
TEST(JointResistance, PerAxisBallStopIsConservative) {
  JointResistance j;
  j.stop_stiffness = 800.0;
  j.stop_onset = 0.02;
  j.ball_limit_positive = Vec3(0.6, 1.4, 0.8);
  j.ball_limit_negative = Vec3(0.6, 0.5, 0.8);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 200 && checked < 40; ++trial) {
    const Vec3 phi(1.2 * u(rng), 1.8 * u(rng), 1.2 * u(rng));
    if (phi.norm() > 2.8 || anisotropic_potential(j, phi) == 0.0) continue;
    const Vec3 w(u(rng), u(rng), u(rng));
    const Quat q = quat_from_rotation_vector(phi);
    constexpr double dt = 1e-6;
    const Vec3 phi_p = rotation_vector_from_quat(q * quat_from_rotation_vector(w * dt));
    const Vec3 phi_m = rotation_vector_from_quat(q * quat_from_rotation_vector(-w * dt));
    const double dvdt = (anisotropic_potential(j, phi_p) - anisotropic_potential(j, phi_m)) / (2.0 * dt);
    const double power = compute_ball_resistance(j, phi, w).dot(w);
    EXPECT_NEAR(power, -dvdt, 1e-5 * std::max(1.0, std::abs(dvdt))) << "phi " << phi.transpose();
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

// The stop's dashpot takes energy out while the joint presses into the stop and never pulls it
// back in as it leaves (the moment keeps the sign of the spring's).
TEST(JointResistance, StopDashpotDissipatesAndNeverPullsInward) {
  JointResistance j;
  j.lower_limit = -0.6;
  j.upper_limit = 0.5;
  j.stop_stiffness = 400.0;
  j.stop_onset = 0.01;
  j.stop_damping = 50.0;
  const double spring = compute_stop_moment(j, 0.1);
  EXPECT_NEAR(compute_hinge_resistance(j, 0.6, 2.0), -(spring + 50.0 * 2.0), 1e-12);   // pressing in
  EXPECT_NEAR(compute_hinge_resistance(j, 0.6, -0.2), -(spring - 50.0 * 0.2), 1e-12);  // leaving
  EXPECT_EQ(compute_hinge_resistance(j, 0.6, -100.0), 0.0);                             // no adhesion
}

}  // namespace
}  // namespace seatsim
