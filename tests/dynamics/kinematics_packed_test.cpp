// The packed forward kinematics of kinematics.cpp against the Eigen-expression kinematics it
// replaced, kept verbatim below as the second method: every rotation, position, velocity, spatial
// velocity, velocity-product term, joint transform and motion subspace column bit for bit (memcmp:
// signed zeros too), on random asymmetric occupants in random states, at rest and in the
// reference position. (That kinematics is itself checked against the independent world-frame
// recursion of test_model.hpp in equations_of_motion_test.cpp.)
#include <gtest/gtest.h>

#include <cstring>

#include "../same_bits.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/spatial.hpp"
#include "math/rotation.hpp"
#include "test_model.hpp"

namespace seatsim {
namespace kinematics_packed_test {

// ---- compute_kinematics before (src/dynamics/kinematics.cpp at 561ea26), unchanged ----
Quat quat_at(const VecQ& q, int i) { return Quat(q[i], q[i + 1], q[i + 2], q[i + 3]); }

Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

void reference_kinematics(const OccupantModel& model, OccupantData& d) {
  for (int i = 0; i < kNumSegments; ++i) {
    const SegmentLayout& L = kSegmentLayout[i];
    Mat6& s = d.motion_subspace[i];
    if (L.type == JointType::kFree) {
      // Pelvis: world-axes translation rate, body-axes angular velocity.
      const Mat3 r = quat_at(d.q, 3).normalized().toRotationMatrix();
      d.joint_rotation[0] = r;
      d.joint_offset[0] = d.q.head<3>();
      d.rotation[0] = r;
      d.position[0] = d.q.head<3>();
      const Vec3 w = d.v.segment<3>(3);
      const Vec3 u = r.transpose() * d.v.head<3>();
      d.body_velocity[0].head<3>() = w;
      d.body_velocity[0].tail<3>() = u;
      s.block<3, 3>(0, 0).setZero();
      s.block<3, 3>(3, 0) = r.transpose();
      s.block<3, 3>(0, 3).setIdentity();
      s.block<3, 3>(3, 3).setZero();
      d.velocity_bias[0] << Vec3::Zero(), -w.cross(u);
    } else {
      const int p = L.parent;
      const JointGeometry& g = model.joints[i - 1];
      Mat3 e;
      Vec6 vj;
      if (L.type == JointType::kBall) {
        e = quat_at(d.q, L.q_index).normalized().toRotationMatrix();
        const Vec3 w = d.v.segment<3>(L.v_index);
        s.block<3, 3>(0, 0).setIdentity();
        s.block<3, 3>(3, 0) = skew(g.in_child);
        vj.head<3>() = w;
        vj.tail<3>() = g.in_child.cross(w);
      } else {
        e = rotation_y(d.q[L.q_index]);
        const Vec3 ey = Vec3::UnitY();
        s.col(0).head<3>() = ey;
        s.col(0).tail<3>() = g.in_child.cross(ey);
        vj = s.col(0) * d.v[L.v_index];
      }
      const Vec3 r = g.in_parent - e * g.in_child;
      d.joint_rotation[i] = e;
      d.joint_offset[i] = r;
      d.rotation[i] = d.rotation[p] * e;
      d.position[i] = d.position[p] + d.rotation[p] * r;
      d.body_velocity[i] = spatial::motion_to_child(e, r, d.body_velocity[p]) + vj;
      d.velocity_bias[i] = spatial::cross_motion(d.body_velocity[i], vj);
    }
    d.angular_velocity[i] = d.rotation[i] * d.body_velocity[i].head<3>();
    d.velocity[i] = d.rotation[i] * d.body_velocity[i].tail<3>();
  }
}
// ---- end of the old kinematics ----

using seatsim::test::same_bits;

// Compares every output; returns the number of compared doubles.
int expect_same_kinematics(const OccupantModel& m, const OccupantData& state, const char* what) {
  OccupantData ref = state, d = state;
  reference_kinematics(m, ref);
  compute_kinematics(m, d);
  int compared = 0;
  for (int i = 0; i < kNumSegments; ++i) {
    EXPECT_TRUE(same_bits(d.rotation[i], ref.rotation[i])) << what << " rotation " << i;
    EXPECT_TRUE(same_bits(d.position[i], ref.position[i])) << what << " position " << i;
    EXPECT_TRUE(same_bits(d.velocity[i], ref.velocity[i])) << what << " velocity " << i;
    EXPECT_TRUE(same_bits(d.angular_velocity[i], ref.angular_velocity[i])) << what << " angular velocity " << i;
    EXPECT_TRUE(same_bits(d.joint_rotation[i], ref.joint_rotation[i])) << what << " joint rotation " << i;
    EXPECT_TRUE(same_bits(d.joint_offset[i], ref.joint_offset[i])) << what << " joint offset " << i;
    EXPECT_TRUE(same_bits(d.body_velocity[i], ref.body_velocity[i])) << what << " body velocity " << i;
    EXPECT_TRUE(same_bits(d.velocity_bias[i], ref.velocity_bias[i])) << what << " velocity bias " << i;
    const int nv = kSegmentLayout[i].nv;
    for (int c = 0; c < nv; ++c)
      EXPECT_TRUE(same_bits(Vec6(d.motion_subspace[i].col(c)), Vec6(ref.motion_subspace[i].col(c))))
          << what << " S column " << c << " of segment " << i;
    compared += 2 * 9 + 4 * 3 + 2 * 6 + 6 * nv;
  }
  return compared;
}

TEST(KinematicsPacked, EqualsTheEigenExpressionKinematicsBitForBit) {
  int compared = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const OccupantModel m = testing::make_random_model(seed);
    OccupantData d;
    testing::set_random_state(d, seed + 300, seed % 5 == 0 ? 0.0 : 3.0);  // some at rest
    compared += expect_same_kinematics(m, d, "random state");
  }
  // The reference position (zero rotations, unit quaternions): exact zeros everywhere.
  const OccupantModel m = testing::make_random_model(99);
  OccupantData d;
  d.q.setZero();
  for (int i = 0; i < kNumSegments; ++i) {
    const SegmentLayout& L = kSegmentLayout[i];
    if (L.type != JointType::kHinge) d.q[L.type == JointType::kFree ? 3 : L.q_index] = 1.0;
  }
  for (int k = 0; k < kNv; ++k) d.v[k] = (k % 3) - 1.0;
  compared += expect_same_kinematics(m, d, "reference position");
  EXPECT_EQ(compared, 41 * (12 * 42 + 6 * 29));
}

// Not vacuous: the packed kinematics moves the segments (a check that the comparison above is
// not between two unwritten arrays).
TEST(KinematicsPacked, ProducesMotion) {
  const OccupantModel m = testing::make_random_model(3);
  OccupantData d;
  testing::set_random_state(d, 5, 2.0);
  compute_kinematics(m, d);
  const testing::WorldKinematics w = testing::world_kinematics(m, d.q, d.v);
  for (int i = 0; i < kNumSegments; ++i) {
    EXPECT_LT((d.position[i] - w.position[i]).norm(), 1e-12) << i;
    EXPECT_LT((d.velocity[i] - w.velocity[i]).norm(), 1e-11) << i;
    EXPECT_GT(d.velocity[i].norm(), 0.1) << i;
  }
}

}  // namespace kinematics_packed_test
}  // namespace seatsim
