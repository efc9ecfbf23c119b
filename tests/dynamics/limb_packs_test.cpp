// OccupantData::limb_packs, the limbs' kinematics kept four segments a pack for the packed RNEA,
// against the per-segment arrays compute_kinematics fills with them (and the model's joint
// centres): every lane bit for bit (memcmp: signed zeros too), on random asymmetric occupants in
// random states, at rest and in the reference position.
#include <gtest/gtest.h>

#include <cstring>

#include "../same_bits.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/lanes4.hpp"
#include "test_model.hpp"

namespace seatsim {
namespace limb_packs_test {

using seatsim::test::same_bits;

// Compares every packed value with its per-segment original; returns the number compared.
int expect_packs_match(const OccupantModel& m, const OccupantData& d, const char* what) {
  int compared = 0;
  const lanes4::Segments groups[2] = {lanes4::kLimbBalls, lanes4::kLimbHinges};
  for (int g = 0; g < 2; ++g) {
    const LimbKinematicsPacks& p = d.limb_packs[static_cast<std::size_t>(g)];
    for (int l = 0; l < 4; ++l) {
      const int i = groups[g][static_cast<std::size_t>(l)];
      const int nv = kSegmentLayout[static_cast<std::size_t>(i)].nv;
      auto expect = [&](double packed, double original, const char* name, int k) {
        EXPECT_TRUE(same_bits(packed, original)) << what << ": " << name << " " << k << " of segment " << i;
        ++compared;
      };
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          expect(p.rotation[3 * r + c][l], d.rotation[i](r, c), "rotation", 3 * r + c);
          expect(p.joint_rotation[3 * r + c][l], d.joint_rotation[i](r, c), "joint rotation", 3 * r + c);
        }
      for (int k = 0; k < 3; ++k) {
        expect(p.joint_offset[k][l], d.joint_offset[i][k], "joint offset", k);
        expect(p.in_child[k][l], m.joints[static_cast<std::size_t>(i - 1)].in_child[k], "in_child", k);
      }
      for (int k = 0; k < 6; ++k) {
        expect(p.body_velocity[k][l], d.body_velocity[i][k], "body velocity", k);
        expect(p.velocity_bias[k][l], d.velocity_bias[i][k], "velocity bias", k);
      }
      for (int c = 0; c < nv; ++c)
        for (int k = 0; k < 3; ++k) expect(p.subspace_lower[3 * c + k][l], d.motion_subspace[i](3 + k, c), "S", 3 * c + k);
    }
  }
  return compared;
}

TEST(LimbPacks, EqualThePerSegmentKinematicsBitForBit) {
  int compared = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const OccupantModel m = testing::make_random_model(seed);
    OccupantData d;
    testing::set_random_state(d, seed + 500, seed % 5 == 0 ? 0.0 : 3.0);  // some at rest
    compute_kinematics(m, d);
    compared += expect_packs_match(m, d, "random state");
  }
  // The reference position (zero rotations, unit quaternions): exact zeros everywhere.
  const OccupantModel m = testing::make_random_model(77);
  OccupantData d;
  d.q.setZero();
  for (int i = 0; i < kNumSegments; ++i) {
    const SegmentLayout& L = kSegmentLayout[static_cast<std::size_t>(i)];
    if (L.type != JointType::kHinge) d.q[L.type == JointType::kFree ? 3 : L.q_index] = 1.0;
  }
  for (int k = 0; k < kNv; ++k) d.v[k] = (k % 3) - 1.0;
  compute_kinematics(m, d);
  compared += expect_packs_match(m, d, "reference position");
  // Per group and lane: 18 + 6 + 12 values and 3 per DOF (balls 3 DOFs, hinges 1).
  EXPECT_EQ(compared, 21 * 4 * ((36 + 9) + (36 + 3)));
}

}  // namespace limb_packs_test
}  // namespace seatsim
