// compute_joint_resistance skips a ball joint's rotation vector when its stop certainly adds
// nothing (joint_resistance.cpp, ball_stop_certainly_inactive). Second method: the full path it
// replaced, rotation_vector_from_quat of the normalised quaternion then compute_ball_resistance
// for every ball joint, must give the same moments bit for bit (signs of zeros included), inside
// the limits, just inside and beyond them, for isotropic and per-axis stops, human and dummy, at
// rest (the signed zeros of -c * 0), with unnormalised quaternions and in the hemisphere qw < 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "../same_bits.hpp"
#include "dynamics/joint_resistance.hpp"
#include "math/rotation.hpp"
#include "occupant/builtin_occupants.hpp"
#include "test_model.hpp"

namespace seatsim {
namespace joint_resistance_shortcut_test {

// The full path for every joint (the code before the shortcut).
VecV full_path_resistance(const OccupantModel& model, const OccupantData& d) {
  VecV out = VecV::Zero();
  for (int jt = 0; jt < kNumJoints; ++jt) {
    const SegmentLayout& L = kSegmentLayout[static_cast<std::size_t>(child_segment(static_cast<Joint>(jt)))];
    const JointResistance& r = model.resistance[static_cast<std::size_t>(jt)];
    if (L.type == JointType::kHinge) {
      out[L.v_index] = compute_hinge_resistance(r, d.q[L.q_index], d.v[L.v_index]);
    } else {
      const int qi = L.q_index;
      const Quat qr = Quat(d.q[qi], d.q[qi + 1], d.q[qi + 2], d.q[qi + 3]).normalized();
      out.segment<3>(L.v_index) = compute_ball_resistance(r, rotation_vector_from_quat(qr), d.v.segment<3>(L.v_index));
    }
  }
  return out;
}

using seatsim::test::same_bits;

// Sets ball joint jt to the rotation angle * axis, quaternion scaled by `scale` (negative: the
// other hemisphere).
void set_ball(OccupantData& d, int jt, const Vec3& axis, double angle, double scale) {
  const int qi = kSegmentLayout[static_cast<std::size_t>(child_segment(static_cast<Joint>(jt)))].q_index;
  const Quat q = quat_from_rotation_vector(angle * axis.normalized());
  d.q[qi] = scale * q.w();
  d.q[qi + 1] = scale * q.x();
  d.q[qi + 2] = scale * q.y();
  d.q[qi + 3] = scale * q.z();
}

struct Counts {
  int compared = 0, nonzero_stop = 0, signed_zero = 0, inside = 0;
};

void expect_same(const OccupantModel& m, const OccupantData& d, Counts& n, const char* what) {
  OccupantData e = d;
  compute_joint_resistance(m, e);
  const VecV ref = full_path_resistance(m, d);
  for (int k = 0; k < kNv; ++k) {
    ASSERT_TRUE(same_bits(e.joint_resistance[k], ref[k]))
        << what << " dof " << k << ": " << e.joint_resistance[k] << " vs " << ref[k] << " v " << d.v[k];
    ++n.compared;
    if (ref[k] == 0.0 && std::signbit(ref[k])) ++n.signed_zero;
  }
  // Ball joints well inside their smallest limit (2 |qv| < 0.9 L |qw|: the shortcut's domain).
  for (int jt = 0; jt < kNumJoints; ++jt) {
    const SegmentLayout& L = kSegmentLayout[static_cast<std::size_t>(child_segment(static_cast<Joint>(jt)))];
    if (L.type != JointType::kBall) continue;
    const JointResistance& r = m.resistance[static_cast<std::size_t>(jt)];
    const double lim = std::min({r.upper_limit, r.ball_limit_positive.maxCoeff() > 0.0 ? r.ball_limit_positive.minCoeff() : 9.0,
                                 r.ball_limit_negative.maxCoeff() > 0.0 ? r.ball_limit_negative.minCoeff() : 9.0});
    const Vec3 qv(d.q[L.q_index + 1], d.q[L.q_index + 2], d.q[L.q_index + 3]);
    if (2.0 * qv.norm() < 0.9 * lim * std::abs(d.q[L.q_index])) ++n.inside;
  }
  // Not vacuous: beyond a limit the stop (not only damping) acts.
  for (int k = 6; k < kNv; ++k)
    if (std::abs(ref[k] + 0.0) > 1.0) ++n.nonzero_stop;
}

TEST(JointResistanceShortcut, EqualsTheFullRotationVectorPathBitForBit) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Counts n;
  for (JointKind kind : {JointKind::kHuman, JointKind::kDummy}) {
    const OccupantModel m = make_occupant(OccupantKind::kHybrid2Dummy50, kind);
    for (int trial = 0; trial < 400; ++trial) {
      OccupantData d;
      testing::set_random_state(d, 900 + static_cast<unsigned>(trial), trial % 4 == 0 ? 0.0 : 2.0);
      if (trial % 8 == 1) d.v.setZero();
      d.v[7] = trial % 3 == 0 ? -0.0 : d.v[7];
      for (int jt = 0; jt < kNumJoints; ++jt) {
        const SegmentLayout& L = kSegmentLayout[static_cast<std::size_t>(child_segment(static_cast<Joint>(jt)))];
        if (L.type != JointType::kBall) continue;
        const JointResistance& r = m.resistance[static_cast<std::size_t>(jt)];
        const bool aniso = r.ball_limit_positive.minCoeff() > 0.0 && r.ball_limit_negative.minCoeff() > 0.0;
        const double lim = aniso ? std::min(r.ball_limit_positive.minCoeff(), r.ball_limit_negative.minCoeff())
                                 : std::min(r.upper_limit, 3.0);
        // Angles well inside, at the shortcut's edge (atan t <= t: up to 2 atan(lim / 2)), at and
        // beyond the limit, tiny; axes random or along a coordinate axis (exact zeros).
        const double fractions[] = {0.3, 0.9, 0.999999999, 1.0, 1.0000001, 1.3, 1e-9};
        const double angle = std::min(lim * fractions[trial % 7], 3.1);
        Vec3 axis(u(rng), u(rng), u(rng));
        if (trial % 5 == 0) axis = Vec3::Unit(trial % 3);
        if (trial % 5 == 1) axis = -Vec3::Unit((trial + 1) % 3);
        const double scale = (trial % 6 == 2 ? -1.0 : 1.0) * (trial % 4 == 3 ? 1.7 : 1.0);
        set_ball(d, jt, axis, angle, scale);
      }
      expect_same(m, d, n, kind == JointKind::kHuman ? "human" : "dummy");
    }
  }
  // Random models (isotropic stops only, default limits pi): the shortcut everywhere.
  for (unsigned seed = 1; seed <= 20; ++seed) {
    OccupantModel m = testing::make_random_model(seed);
    for (JointResistance& r : m.resistance) {
      r.damping = 3.0;
      r.upper_limit = 0.4;
      r.stop_stiffness = 200.0;
      r.stop_onset = 0.05;
    }
    OccupantData d;
    testing::set_random_state(d, seed + 40, 1.0);
    expect_same(m, d, n, "random");
  }
  EXPECT_GT(n.compared, 16000);
  EXPECT_GT(n.nonzero_stop, 100);
  EXPECT_GT(n.signed_zero, 10);
  EXPECT_GT(n.inside, 1000);
}

}  // namespace joint_resistance_shortcut_test
}  // namespace seatsim
