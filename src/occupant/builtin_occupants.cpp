#include "occupant/builtin_occupants.hpp"

#include <cmath>

#include "dynamics/kinematics.hpp"
#include "math/rotation.hpp"

namespace seatsim {
namespace {

constexpr double kDeg = kPi / 180.0;
constexpr double kPound = 0.45359237;  // kg per lb (international avoirdupois pound, exact)

// ---- 50th-percentile male, de Leva (1996) Table 4 via data.md §2.1/§2.2 ---------------------
// Reference subject: stature 1.741 m [V2], body mass 73.0 kg [R] (data.md §2.1).
constexpr double kHumanStature = 1.741;
constexpr double kHumanMass = 73.0;

// Mass, % of body mass (de Leva Table 4 [V]; combinations as data.md §2.2 [D]). The head+neck
// 6.94 % is split 5.44 % head + 1.50 % neck (data.md §2.2 suggestion [D]). Sums to 100.00 %.
struct HumanSegment {
  double mass_percent;
  double i_ap, i_ml, i_long;  // principal moments about the CoM, kg m^2 (data.md §2.2 [D])
  bool long_axis_x;           // long axis along x in the reference position (forearm, thigh)
};
constexpr std::array<HumanSegment, kNumSegments> kHuman{{
    {11.17, 0.0655, 0.0526, 0.0596, false},  // pelvis: lower trunk OMPH-MIDH
    {32.29, 0.579, 0.427, 0.269, false},     // chest: upper + middle trunk CERV-OMPH
    {1.50, 0.0, 0.0, 0.0, false},            // neck: uniform cylinder, computed below
    {5.44, 0.0, 0.0, 0.0, false},            // head: head+neck minus neck, computed below
    {2.71, 0.0128, 0.0114, 0.0039, false},   // upper arm SJC-EJC
    {2.71, 0.0128, 0.0114, 0.0039, false},
    {2.23, 0.0226, 0.0217, 0.0018, true},    // forearm + hand EJC-MET3
    {2.23, 0.0226, 0.0217, 0.0018, true},
    {14.16, 0.1994, 0.1994, 0.0409, true},   // thigh HJC-KJC
    {14.16, 0.1994, 0.1994, 0.0409, true},
    {5.70, 0.107, 0.105, 0.007, false},      // lower leg + foot KJC-AJC + foot
    {5.70, 0.107, 0.105, 0.007, false},
}};
// Head + neck (de Leva head VERT-CERV) about its CoM, data.md §2.2 [D], and its CoM 101.7 mm
// below the vertex, i.e. 101.6 mm above C7 (203.3 mm segment).
constexpr double kHeadNeckIap = 0.0192, kHeadNeckIml = 0.0208, kHeadNeckIlong = 0.0143;
constexpr double kHeadNeckComAboveC7 = 0.2033 - 0.1017;
// Neck: C7/T1 to occipital condyles 85 mm, radius 55 mm (data.md §4 neck semi-axis) [D].
constexpr double kNeckLength = 0.085;
constexpr double kNeckRadius = 0.055;

// Geometry of the human, m (segment CoM to joint centres), from data.md §2.1/§2.2 lengths:
constexpr double kPelvisLength = 0.1457;       // OMPH-MIDH
constexpr double kPelvisComBelowOmph = 0.0891; // 61.15 % of the length
constexpr double kChestComBelowC7 = 0.232;     // of CERV-OMPH 457.6 mm
constexpr double kChestLength = 0.4576;
constexpr double kShoulderBelowC7 = 0.050;     // [R] SJC ~5 cm below the C7 level
constexpr double kShoulderHalfWidth = 0.180;   // [R] SJC ~18 cm from the mid-sagittal plane
constexpr double kHipHalfWidth = 0.085;        // [R] hip joint centres ~17 cm apart
constexpr double kUpperArmLength = 0.2817, kUpperArmCom = 0.1626;  // SJC-EJC, CoM from SJC
constexpr double kForearmCom = 0.1815;          // forearm+hand CoM from EJC
constexpr double kForearmLength = 0.2689;       // EJC-WJC
constexpr double kThighLength = 0.4222, kThighCom = 0.1729;        // HJC-KJC, CoM from HJC
constexpr double kLegLength = 0.4340, kLegCom = 0.261;             // KJC-AJC, CoM from KJC

// ---- Hybrid II (Part 572 B) provisional set: data.md §1.2 Hybrid III 50th weights [R] scaled by
// 164 / 172.3 (§1.3 interim rule [D]); lower leg 12.5 lb so the column sums to 172.3 lb. ---------
constexpr double kDummyMassRatio = 164.0 / 172.3;
constexpr std::array<double, kNumSegments> kDummyPounds{
    50.8, 37.9, 3.4, 10.0, 4.4, 4.4, 5.0, 5.0, 13.2, 13.2, 12.5, 12.5};
constexpr double kDummyStature = 1.753;  // Hybrid III 50th stature 69.0 in [V] (data.md §1.1)

Vec3 principal(const HumanSegment& s, double scale) {
  // Reference position: upright segments have the long axis z; forearm and thigh point forward.
  return s.long_axis_x ? Vec3(s.i_long, s.i_ml, s.i_ap) * scale : Vec3(s.i_ap, s.i_ml, s.i_long) * scale;
}

void set_geometry(OccupantModel& m, double s) {
  auto& j = m.joints;
  const double pelvis_top = kPelvisComBelowOmph;              // lumbar joint above pelvis CoM
  const double pelvis_hip = -(kPelvisLength - kPelvisComBelowOmph);
  j[index(Joint::kLumbar)] = {Vec3(0, 0, pelvis_top), Vec3(0, 0, -(kChestLength - kChestComBelowC7))};
  j[index(Joint::kLowerNeck)] = {Vec3(0, 0, kChestComBelowC7), Vec3(0, 0, -0.5 * kNeckLength)};
  for (int side = 0; side < 2; ++side) {
    const double y = side == 0 ? 1.0 : -1.0;  // left = +y
    j[index(Joint::kShoulderL) + side] = {Vec3(0, y * kShoulderHalfWidth, kChestComBelowC7 - kShoulderBelowC7),
                                          Vec3(0, 0, kUpperArmCom)};
    j[index(Joint::kElbowL) + side] = {Vec3(0, 0, -(kUpperArmLength - kUpperArmCom)), Vec3(-kForearmCom, 0, 0)};
    j[index(Joint::kHipL) + side] = {Vec3(0, y * kHipHalfWidth, pelvis_hip), Vec3(-kThighCom, 0, 0)};
    j[index(Joint::kKneeL) + side] = {Vec3(kThighLength - kThighCom, 0, 0), Vec3(0, 0, kLegCom)};
  }
  for (JointGeometry& g : j) {
    g.in_parent *= s;
    g.in_child *= s;
  }
}

// Head CoM above the upper neck joint so that head + neck keep de Leva's combined CoM:
// (m_h (L_n + d) + m_n L_n / 2) / (m_h + m_n) = kHeadNeckComAboveC7.
double head_com_above_oc() {
  const double mh = kHuman[index(Segment::kHead)].mass_percent;
  const double mn = kHuman[index(Segment::kNeck)].mass_percent;
  return ((mh + mn) * kHeadNeckComAboveC7 - mn * 0.5 * kNeckLength) / mh - kNeckLength;
}

// Neck = uniform solid cylinder; head = head+neck minus neck minus both parallel-axis terms.
void set_head_and_neck_inertia(std::array<SegmentProperties, kNumSegments>& seg) {
  const double mn = seg[index(Segment::kNeck)].mass, mh = seg[index(Segment::kHead)].mass;
  const double r = kNeckRadius, l = kNeckLength;
  const double it = mn * (3 * r * r + l * l) / 12.0, il = 0.5 * mn * r * r;
  seg[index(Segment::kNeck)].inertia = Vec3(it, it, il);
  const double zh = kNeckLength + head_com_above_oc(), zn = 0.5 * kNeckLength;
  const double dh = zh - kHeadNeckComAboveC7, dn = kHeadNeckComAboveC7 - zn;
  const double shift = mh * dh * dh + mn * dn * dn;  // about the transverse axes only
  seg[index(Segment::kHead)].inertia =
      Vec3(kHeadNeckIap - it - shift, kHeadNeckIml - it - shift, kHeadNeckIlong - il);
}

void set_surfaces(OccupantModel& m, double s) {
  using S = ContactShape;
  const int pel = index(Segment::kPelvis), ch = index(Segment::kChest);
  const double shoulder_z = kChestComBelowC7 - kShoulderBelowC7;
  const double elbow_z = -(kUpperArmLength - kUpperArmCom);
  const double wrist_x = kForearmLength - kForearmCom;
  const double knee_x = kThighLength - kThighCom;
  const double ankle_z = -(kLegLength - kLegCom);
  // Semi-axes from data.md §4 [D] (given there as AP x ML x long; mapped to segment axes here).
  m.surfaces = {
      {"head", index(Segment::kHead), S::kEllipsoid, {0.100, 0.078, 0.115}, {0, 0, 0}, Quat::Identity()},
      {"neck", index(Segment::kNeck), S::kCylinder, {0.055, 0.055, 0.5 * kNeckLength}, {0, 0, 0}, Quat::Identity()},
      {"chest", ch, S::kEllipsoid, {0.125, 0.170, 0.230}, {0, 0, 0}, Quat::Identity()},
      {"shoulder_l", ch, S::kSphere, {0.070, 0.070, 0.070}, {0, kShoulderHalfWidth, shoulder_z}, Quat::Identity()},
      {"shoulder_r", ch, S::kSphere, {0.070, 0.070, 0.070}, {0, -kShoulderHalfWidth, shoulder_z}, Quat::Identity()},
      // Abdomen: on the lower torso, centred 5 cm above its CoM (toward the omphalion) [D].
      {"abdomen", pel, S::kEllipsoid, {0.110, 0.160, 0.100}, {0, 0, 0.05}, Quat::Identity()},
      // Pelvis/buttocks: lowered so its bottom lies 86 mm below the hip joints (H-point height
      // above the seat surface, Hybrid III 50th [V2], data.md §1.4).
      {"pelvis", pel, S::kEllipsoid, {0.120, 0.185, 0.110},
       {0, 0, -(kPelvisLength - kPelvisComBelowOmph) - 0.086 + 0.110}, Quat::Identity()},
  };
  for (int side = 0; side < 2; ++side) {
    const bool left = side == 0;
    const int ua = index(Segment::kUpperArmL) + side, fa = index(Segment::kForearmL) + side;
    const int th = index(Segment::kThighL) + side, lg = index(Segment::kLegL) + side;
    m.surfaces.push_back({left ? "upper_arm_l" : "upper_arm_r", ua, S::kEllipsoid, {0.050, 0.050, 0.150}, {0, 0, 0}, Quat::Identity()});
    // Elbow sphere r 40 mm at the joint centre (OpenMBD male, data.md §4.1 [V]).
    m.surfaces.push_back({left ? "elbow_l" : "elbow_r", ua, S::kSphere, {0.040, 0.040, 0.040}, {0, 0, elbow_z}, Quat::Identity()});
    m.surfaces.push_back({left ? "forearm_l" : "forearm_r", fa, S::kEllipsoid, {0.180, 0.042, 0.042}, {0, 0, 0}, Quat::Identity()});
    // Fist centred 5 cm beyond the wrist joint centre [D].
    m.surfaces.push_back({left ? "hand_l" : "hand_r", fa, S::kSphere, {0.045, 0.045, 0.045}, {wrist_x + 0.05, 0, 0}, Quat::Identity()});
    // Thigh centred mid-way between hip and knee joint centres [D].
    m.surfaces.push_back({left ? "thigh_l" : "thigh_r", th, S::kEllipsoid, {0.240, 0.080, 0.080},
                          {0.5 * kThighLength - kThighCom, 0, 0}, Quat::Identity()});
    m.surfaces.push_back({left ? "knee_l" : "knee_r", th, S::kSphere, {0.055, 0.055, 0.055}, {knee_x, 0, 0}, Quat::Identity()});
    // Lower leg centred mid-way between knee and ankle [D].
    m.surfaces.push_back({left ? "leg_l" : "leg_r", lg, S::kEllipsoid, {0.055, 0.055, 0.225},
                          {0, 0, kLegCom - 0.5 * kLegLength}, Quat::Identity()});
    // Foot: centre 79 mm forward of and 40 mm below the ankle, so the heel lies 51 mm behind the
    // ankle and the sole 80 mm below it (foot length 258 mm, de Leva) [D].
    m.surfaces.push_back({left ? "foot_l" : "foot_r", lg, S::kEllipsoid, {0.130, 0.050, 0.040},
                          {0.079, 0, ankle_z - 0.040}, Quat::Identity()});
  }
  for (BodySurface& c : m.surfaces) {
    c.semi_axes *= s;
    c.offset *= s;
  }
}

const std::vector<OccupantAssumption>& common_assumptions() {
  static const std::vector<OccupantAssumption> a{
      {"occupant.geometry.joints_on_axis",
       "joint centres lie on the segment axes through the CoM (no fore-aft offsets); shoulder joint "
       "centres 50 mm below C7 and 180 mm lateral, hip joint centres 170 mm apart [R]"},
      {"occupant.geometry.neck",
       "neck C7/T1 to occipital condyles 85 mm, radius 55 mm; head CoM placed so head+neck keep de "
       "Leva's combined CoM [D]"},
      {"occupant.surfaces",
       "23 contact surfaces: semi-axes from data.md §4 (50th-male anthropometry, [D]/[R]); elbow sphere "
       "from OpenMBD [V]; centres as documented in docs/occupants.md [D]"},
      {"joint.limits",
       "limit angles: neck 76 deg total (Glanville & Kreezer via the paper) split 38/38 over lower and "
       "upper neck; other joints the frontal-impact y-axis range from the seated reference (data.md §3.1 "
       "[R]); shoulder capped at 150 deg (rotation-vector cone)"},
      {"joint.stop_stiffness",
       "stop stiffness so the distal part held at 1 g penetrates 2 deg under 30 g, 1 deg C1 onset (data.md "
       "§3.2 [D])"},
      {"joint.stop_damping",
       "joint stops are dashpot-damped at 50 % of critical on the stop's mode (restitution 0.16), acting only "
       "while in the stop and never pulling inward: rubber bumpers absorb most of an impact [D]; no measured value"},
      {"joint.damping",
       "viscous damping 10 % of critical on each joint's gravity-pendulum mode in the reference position "
       "(data.md §3.2 [D]); the paper tuned its damping to CAMI tests (values not published)"},
  };
  return a;
}

}  // namespace

void derive_joint_resistance(OccupantModel& m, JointKind kind) {
  m.joint_kind = kind;
  // Reference position kinematics: subtree mass, CoM and inertia about each joint.
  OccupantData d;
  d.q[3] = 1.0;
  for (int i = 1; i < kNumSegments; ++i)
    if (kSegmentLayout[i].type == JointType::kBall) d.q[kSegmentLayout[i].q_index] = 1.0;
  compute_kinematics(m, d);
  // Limits (rad): hinge {lower, upper}; ball {cone}. Human values, data.md §3.1 [R] except the neck.
  struct Limit { double lower, upper; };
  const std::array<Limit, kNumJoints> limits{{
      {-80 * kDeg, 80 * kDeg},   // lumbar: trunk flexion ~80 deg
      {-38 * kDeg, 38 * kDeg},   // lower neck: half of the 76 deg head-on-torso limit
      {-38 * kDeg, 38 * kDeg},   // upper neck: other half
      {-150 * kDeg, 150 * kDeg}, // shoulder: flexion 188 deg cannot be a cone; capped
      {-150 * kDeg, 150 * kDeg},
      {-52 * kDeg, 90 * kDeg},   // elbow: flexion 142 - 90 = 52 deg; extension to straight (+90)
      {-52 * kDeg, 90 * kDeg},
      {-23 * kDeg, 23 * kDeg},   // hip: flexion 113 - 90 = 23 deg beyond the seated reference
      {-23 * kDeg, 23 * kDeg},
      {-90 * kDeg, 35 * kDeg},   // knee: extension to straight (-90); flexion 125 - 90 = 35 deg
      {-90 * kDeg, 35 * kDeg},
  }};
  for (int j = 0; j < kNumJoints; ++j) {
    const int c = j + 1;
    const Vec3 centre = d.position[c] + d.rotation[c] * m.joints[j].in_child;
    // Subtree of the child: segments whose parent chain passes through c.
    double ms = 0.0, iy = 0.0;
    Vec3 mc = Vec3::Zero();
    for (int i = c; i < kNumSegments; ++i) {
      int k = i;
      while (k > c) k = kSegmentLayout[k].parent;
      if (k != c) continue;
      const Vec3 r = d.position[i] - centre;
      ms += m.segments[i].mass;
      mc += m.segments[i].mass * r;
      iy += m.segments[i].inertia.y() + m.segments[i].mass * (r.x() * r.x() + r.z() * r.z());
    }
    const double dist = (mc / ms).norm();
    const double t1g = ms * kStandardGravity * dist;  // moment holding the distal part at 1 g
    JointResistance& r = m.resistance[j];
    r = JointResistance{};
    r.lower_limit = limits[j].lower;
    r.upper_limit = limits[j].upper;
    r.stop_onset = 1.0 * kDeg;
    r.stop_stiffness = 30.0 * t1g / (2.0 * kDeg);
    r.damping = 2.0 * 0.10 * std::sqrt(t1g * iy);
    // Stop dashpot: 50 % of critical on the stop's own mode (restitution exp(-0.5 pi / sqrt(0.75))
    // = 0.16): dummy joint stops are rubber bumpers that absorb most of an impact [D].
    r.stop_damping = 2.0 * 0.5 * std::sqrt(r.stop_stiffness * iy);
    r.friction_torque = kind == JointKind::kDummy ? t1g : 0.0;
    r.friction_rate = 0.2;
    // Dummy neck (both neck joints): the Part 572 B neck is a rubber column with no articulation
    // (data.md 3.1), so it resists elastically over its range instead of swinging free to a
    // stop. The stop law is used with its limit 5 deg from the reference position and its C1
    // onset over the rest of the former range: M = M_lim ((angle - 5 deg) / 33 deg)^2, then linear
    // at the same slope. M_lim from the 572.7 qualification [V] (data.md 1.5): the neck arrests its
    // head within 68 +- 5 deg with at most 26 g at the head, so at the end of the range the moment
    // is the one that gives 26 g at the subtree CoM, M_lim = I_joint 26 g / d [D]. The 5 deg free
    // band [D]: the example postures put each neck joint up to 6 deg from the reference, where the
    // constant (1 g) moment holds the posed head; a spring from 0 deg made it creep against the
    // regularised friction all run long. (With the whole range free the head reached the stop at
    // ~33 rad/s in the test-1 cases and peaked at 145-290 g, docs/validation.md.)
    const bool neck = j == index(Joint::kLowerNeck) || j == index(Joint::kUpperNeck);
    if (kind == JointKind::kDummy && neck) {
      const double range = limits[j].upper;
      const double m_lim = iy * 26.0 * kStandardGravity / dist;
      constexpr double kFree = 5.0 * kDeg;
      r.lower_limit = -kFree;
      r.upper_limit = kFree;
      r.stop_onset = range - kFree;
      r.stop_stiffness = 2.0 * m_lim / (range - kFree);
      r.stop_damping = 2.0 * 0.5 * std::sqrt(r.stop_stiffness * iy);
    }
  }
  // Lumbar: the trunk's clinical ranges per axis, data.md §3.1 [R]: flexion 80, extension 30,
  // lateral bend 35, axial rotation 45 deg (x roll = lateral bend, y pitch = flexion(+) /
  // extension(-), z yaw = rotation). Without them a diagonal belt twists the chest 70 deg.
  JointResistance& lumbar = m.resistance[index(Joint::kLumbar)];
  lumbar.ball_limit_positive = Vec3(35, 80, 45) * kDeg;
  lumbar.ball_limit_negative = Vec3(35, 30, 45) * kDeg;
}

OccupantModel make_occupant(OccupantKind kind, JointKind joints) {
  OccupantModel m;
  const bool dummy = kind == OccupantKind::kHybrid2Dummy50;
  m.name = dummy ? "hybrid2_50m" : "human_50m";
  // Human segments first; the dummy is derived from them (data.md §1.3 interim rule).
  std::array<SegmentProperties, kNumSegments> human{};
  for (int i = 0; i < kNumSegments; ++i) {
    human[i].mass = kHuman[i].mass_percent / 100.0 * kHumanMass;
    human[i].inertia = principal(kHuman[i], 1.0);
  }
  set_head_and_neck_inertia(human);
  const double s = dummy ? kDummyStature / kHumanStature : 1.0;
  for (int i = 0; i < kNumSegments; ++i) {
    if (dummy) {
      const double md = kDummyPounds[i] * kPound * kDummyMassRatio;
      m.segments[i].mass = md;
      m.segments[i].inertia = human[i].inertia * (md / human[i].mass) * s * s;
    } else {
      m.segments[i] = human[i];
    }
  }
  set_geometry(m, s);
  m.joints[index(Joint::kUpperNeck)] = {Vec3(0, 0, 0.5 * kNeckLength * s), Vec3(0, 0, -head_com_above_oc() * s)};
  set_surfaces(m, s);
  m.stature = dummy ? kDummyStature : kHumanStature;
  m.assumptions = common_assumptions();
  if (dummy) {
    m.assumptions.push_back({"occupant.dummy.masses",
                             "Hybrid II segment masses = Hybrid III 50th weights recalled in data.md §1.2 [R] "
                             "x 164/172.3 (data.md §1.3 interim rule [D]); total 164 lb [R]"});
    m.assumptions.push_back({"occupant.dummy.inertia",
                             "dummy inertias = human (de Leva) inertias x mass ratio x (1.753/1.741)^2 [D]; no "
                             "Part 572 B inertial data found (data.md §1.3)"});
    m.assumptions.push_back({"joint.dummy.friction",
                             "dummy constant joint moment = distal mass x g x CoM distance in the reference "
                             "position (the Part 572 '1 g' limb setting, data.md §1.5 [V] rule, §3.2 [D]); the "
                             "same rule for the lumbar and neck rubber columns [D]; tanh over 0.2 rad/s"});
    m.assumptions.push_back({"joint.dummy.neck",
                             "dummy neck joints resist elastically over their range (rubber column): free within 5 deg "
                             "of the reference (the posed head held by the constant moment), then M_lim ((angle - 5 "
                             "deg) / 33 deg)^2 and linear at the same slope beyond 38 deg; M_lim = the moment giving 26 g "
                             "at the distal CoM (I_joint 26 g / d: 572.7 pendulum test, at most 26 g at the head, "
                             "data.md 1.5 [V]; [D]); stop dashpot 50 % of critical on that spring"});
  } else {
    m.assumptions.push_back({"occupant.human.mass",
                             "body mass 73.0 kg [R] with de Leva (1996) mass fractions [V]; neck 1.5 % split "
                             "from head+neck [D]"});
    m.assumptions.push_back({"occupant.human.inertia",
                             "principal inertias from de Leva radii of gyration with combined segments by the "
                             "parallel-axis theorem (data.md §2.2 [D])"});
  }
  derive_joint_resistance(m, joints);
  return m;
}

OccupantModel scale_occupant(const OccupantModel& in, double stature, double mass) {
  OccupantModel m = in;
  const double s = stature / in.stature;
  const double k = mass / total_mass(in);
  for (SegmentProperties& seg : m.segments) {
    seg.mass *= k;
    seg.inertia *= k * s * s;
  }
  for (JointGeometry& g : m.joints) {
    g.in_parent *= s;
    g.in_child *= s;
  }
  for (BodySurface& c : m.surfaces) {
    c.semi_axes *= s;
    c.offset *= s;
  }
  m.stature = stature;
  m.assumptions.push_back({"occupant.scaling",
                           "geometric scaling: lengths x stature ratio, masses x mass ratio, inertias x "
                           "m L^2 ratio; joint resistance re-derived"});
  derive_joint_resistance(m, in.joint_kind);
  return m;
}

void place_seated(const OccupantModel& model, const SeatedPosture& p, OccupantData& d) {
  d.q.setZero();
  d.v.setZero();
  d.q.head<3>() = p.pelvis_position;
  auto set_quat = [&](int qi, double pitch) {
    const Quat r(Eigen::AngleAxisd(pitch, Vec3::UnitY()));
    d.q[qi] = r.w();
    d.q[qi + 1] = r.x();
    d.q[qi + 2] = r.y();
    d.q[qi + 3] = r.z();
  };
  // Absolute pitch of each segment; joints hold the difference to the parent's pitch.
  std::array<double, kNumSegments> pitch{p.pelvis_pitch,    p.chest_pitch,     p.neck_pitch,
                                         p.head_pitch,      p.upper_arm_pitch, p.upper_arm_pitch,
                                         p.forearm_pitch,   p.forearm_pitch,   p.thigh_pitch,
                                         p.thigh_pitch,     p.leg_pitch,       p.leg_pitch};
  set_quat(3, pitch[0]);
  for (int i = 1; i < kNumSegments; ++i) {
    const SegmentLayout& L = kSegmentLayout[i];
    const double rel = pitch[i] - pitch[L.parent];
    if (L.type == JointType::kHinge)
      d.q[L.q_index] = rel;
    else
      set_quat(L.q_index, rel);
  }
  compute_kinematics(model, d);
}

void set_uniform_velocity(OccupantData& d, const Vec3& velocity) {
  d.v.setZero();
  d.v.head<3>() = velocity;
}

}  // namespace seatsim
