// Built-in occupants: documented totals, physically possible inertias, the 23 surfaces,
// symmetry, scaling rule and seated placement.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "dynamics/kinematics.hpp"
#include "dynamics/segment_outputs.hpp"
#include "occupant/builtin_occupants.hpp"

namespace seatsim {
namespace builtin_occupants_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace builtin_occupants_test;
namespace builtin_occupants_test {

constexpr double kPound = 0.45359237;

TEST(BuiltinOccupants, TotalMassesEqualDocumentedTotals) {
  // Human: de Leva's reference body mass 73.0 kg (data.md §2.1/§2.2). Dummy: Hybrid II 164 lb
  // (data.md §1.1 [R], §1.3 rule).
  EXPECT_NEAR(total_mass(make_occupant(OccupantKind::kHuman50Male, JointKind::kHuman)), 73.0, 1e-9);
  EXPECT_NEAR(total_mass(make_occupant(OccupantKind::kHybrid2Dummy50, JointKind::kDummy)), 164.0 * kPound, 1e-9);
}

TEST(BuiltinOccupants, PrincipalInertiasSatisfyTriangleInequality) {
  for (OccupantKind k : {OccupantKind::kHuman50Male, OccupantKind::kHybrid2Dummy50}) {
    const OccupantModel m = make_occupant(k, JointKind::kHuman);
    for (int i = 0; i < kNumSegments; ++i) {
      const Vec3 in = m.segments[i].inertia;
      EXPECT_GT(in.minCoeff(), 0.0) << kSegmentLayout[i].name;
      EXPECT_LE(in.x(), in.y() + in.z()) << kSegmentLayout[i].name;
      EXPECT_LE(in.y(), in.x() + in.z()) << kSegmentLayout[i].name;
      EXPECT_LE(in.z(), in.x() + in.y()) << kSegmentLayout[i].name;
      EXPECT_GT(m.segments[i].mass, 0.0);
    }
  }
}

TEST(BuiltinOccupants, HeadAndNeckTogetherKeepDeLevaHeadNeckInertia) {
  // Parallel-axis recombination of the split must give data.md §2.2's head+neck I_ML 0.0208.
  const OccupantModel m = make_occupant(OccupantKind::kHuman50Male, JointKind::kHuman);
  OccupantData d;
  place_seated(m, SeatedPosture{}, d);
  const int h = index(Segment::kHead), n = index(Segment::kNeck);
  const double mh = m.segments[h].mass, mn = m.segments[n].mass;
  const Vec3 c = (mh * d.position[h] + mn * d.position[n]) / (mh + mn);
  const double iy = m.segments[h].inertia.y() + m.segments[n].inertia.y() +
                    mh * (d.position[h] - c).squaredNorm() + mn * (d.position[n] - c).squaredNorm();
  EXPECT_NEAR(iy, 0.0208, 1e-9);
  EXPECT_NEAR(mh + mn, 0.0694 * 73.0, 1e-9);
}

TEST(BuiltinOccupants, TwentyThreeSymmetricContactSurfaces) {
  const OccupantModel m = make_occupant(OccupantKind::kHybrid2Dummy50, JointKind::kDummy);
  ASSERT_EQ(m.surfaces.size(), 23u);
  std::set<std::string> names;
  for (const BodySurface& s : m.surfaces) {
    names.insert(std::string(s.name));
    EXPECT_GT(s.semi_axes.minCoeff(), 0.0) << s.name;
    EXPECT_GE(s.segment, 0);
    EXPECT_LT(s.segment, kNumSegments);
  }
  EXPECT_EQ(names.size(), 23u);
  for (const char* base : {"shoulder", "upper_arm", "elbow", "forearm", "hand", "thigh", "knee", "leg", "foot"}) {
    const std::string l = std::string(base) + "_l", r = std::string(base) + "_r";
    const BodySurface *sl = nullptr, *sr = nullptr;
    for (const BodySurface& s : m.surfaces) {
      if (s.name == l) sl = &s;
      if (s.name == r) sr = &s;
    }
    ASSERT_TRUE(sl && sr) << base;
    EXPECT_LT((sl->semi_axes - sr->semi_axes).norm(), 1e-15);
    EXPECT_NEAR(sl->offset.y(), -sr->offset.y(), 1e-15);
  }
}

TEST(BuiltinOccupants, PelvisSurfaceBottomLiesHPointHeightBelowHips) {
  // data.md §1.4: H-point 86 mm above the seat surface (Hybrid III 50th), scaled for the dummy.
  const OccupantModel m = make_occupant(OccupantKind::kHuman50Male, JointKind::kHuman);
  const BodySurface* p = nullptr;
  for (const BodySurface& s : m.surfaces)
    if (s.name == "pelvis") p = &s;
  ASSERT_TRUE(p);
  const double bottom = p->offset.z() - p->semi_axes.z();
  EXPECT_NEAR(m.joints[index(Joint::kHipL)].in_parent.z() - bottom, 0.086, 1e-12);
}

TEST(Scaling, MassesByMassRatioLengthsByStatureRatioInertiasByMassTimesLengthSquared) {
  const OccupantModel m = make_occupant(OccupantKind::kHuman50Male, JointKind::kHuman);
  const double stature = 1.90, mass = 95.0;
  const OccupantModel s = scale_occupant(m, stature, mass);
  const double ls = stature / m.stature, ms = mass / total_mass(m);
  EXPECT_NEAR(total_mass(s), mass, 1e-9);
  EXPECT_NEAR(s.stature, stature, 1e-15);
  for (int i = 0; i < kNumSegments; ++i) {
    EXPECT_NEAR(s.segments[i].mass, ms * m.segments[i].mass, 1e-12);
    EXPECT_LT((s.segments[i].inertia - ms * ls * ls * m.segments[i].inertia).norm(), 1e-12);
  }
  for (int j = 0; j < kNumJoints; ++j)
    EXPECT_LT((s.joints[j].in_child - ls * m.joints[j].in_child).norm(), 1e-12);
  EXPECT_NEAR(s.surfaces[0].semi_axes.x(), ls * m.surfaces[0].semi_axes.x(), 1e-12);
}

TEST(JointResistanceDefaults, DummyElbowFrictionIsTheOneGLimbSetting) {
  // Part 572 rule (data.md §1.5): the joint just supports the limb at 1 g: T = m g d. data.md §3.2
  // derives ~3.8 N m for the elbow from recalled Hybrid III masses; ours uses our own masses.
  const OccupantModel m = make_occupant(OccupantKind::kHybrid2Dummy50, JointKind::kDummy);
  const int fa = index(Segment::kForearmL);
  const double expected = m.segments[fa].mass * kStandardGravity * m.joints[index(Joint::kElbowL)].in_child.norm();
  EXPECT_NEAR(m.resistance[index(Joint::kElbowL)].friction_torque, expected, 1e-9);
  EXPECT_NEAR(expected, 3.8, 0.4);  // consistent with data.md's independent estimate
  const OccupantModel h = make_occupant(OccupantKind::kHybrid2Dummy50, JointKind::kHuman);
  for (const JointResistance& r : h.resistance) EXPECT_EQ(r.friction_torque, 0.0);
  EXPECT_NEAR(h.resistance[index(Joint::kLowerNeck)].upper_limit + h.resistance[index(Joint::kUpperNeck)].upper_limit,
              76.0 * kPi / 180.0, 1e-12);  // Glanville & Kreezer via the paper
  EXPECT_FALSE(m.assumptions.empty());
}

TEST(SeatedPosition, PlacesPelvisAndKeepsEverySegmentYAxisAlongWorldY) {
  const OccupantModel m = make_occupant(OccupantKind::kHuman50Male, JointKind::kHuman);
  SeatedPosture p;
  p.pelvis_position = Vec3(0.3, 0.0, 0.5);
  p.pelvis_pitch = -0.2;
  p.chest_pitch = 0.15;
  p.neck_pitch = 0.1;
  p.head_pitch = 0.05;
  p.upper_arm_pitch = 0.3;
  p.forearm_pitch = -0.2;
  p.thigh_pitch = -0.1;
  p.leg_pitch = 0.25;
  OccupantData d;
  place_seated(m, p, d);
  EXPECT_LT((d.position[0] - p.pelvis_position).norm(), 1e-15);
  const std::array<double, kNumSegments> pitch{p.pelvis_pitch, p.chest_pitch, p.neck_pitch, p.head_pitch,
                                               p.upper_arm_pitch, p.upper_arm_pitch, p.forearm_pitch,
                                               p.forearm_pitch, p.thigh_pitch, p.thigh_pitch, p.leg_pitch, p.leg_pitch};
  for (int i = 0; i < kNumSegments; ++i) {
    EXPECT_LT((d.rotation[i].col(1) - Vec3::UnitY()).norm(), 1e-12) << i;
    const EulerAngles e = segment_euler_angles(d, i, Mat3::Identity());
    EXPECT_NEAR(e.pitch, pitch[i], 1e-12) << i;
  }
  // The joints stay joined: each joint centre is the same point seen from parent and child.
  for (int j = 0; j < kNumJoints; ++j) {
    const int c = j + 1, par = kSegmentLayout[c].parent;
    const Vec3 from_parent = d.position[par] + d.rotation[par] * m.joints[j].in_parent;
    const Vec3 from_child = d.position[c] + d.rotation[c] * m.joints[j].in_child;
    EXPECT_LT((from_parent - from_child).norm(), 1e-12);
  }
  EXPECT_EQ(d.v.norm(), 0.0);
}

}  // namespace
}  // namespace seatsim
