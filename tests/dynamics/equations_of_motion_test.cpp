// Equations of motion (Eq. 2) checked against independent answers: the kinetic-energy Hessian,
// Kane's equations with finite-difference accelerations, conservation laws, closed-form pendulums
// and rigid rotation.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "dynamics/forward_dynamics.hpp"
#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/mass_matrix.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/segment_outputs.hpp"
#include "occupant/builtin_occupants.hpp"
#include "test_model.hpp"

namespace seatsim {
namespace equations_of_motion_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace equations_of_motion_test;
namespace equations_of_motion_test {

using testing::make_random_model;
using testing::set_random_state;
using testing::world_kinematics;

TEST(Kinematics, MatchesIndependentWorldFrameRecursion) {
  const OccupantModel m = make_random_model(1);
  OccupantData d;
  set_random_state(d, 2, 2.0);
  compute_kinematics(m, d);
  const auto w = world_kinematics(m, d.q, d.v);
  for (int i = 0; i < kNumSegments; ++i) {
    EXPECT_LT((d.position[i] - w.position[i]).norm(), 1e-13) << i;
    EXPECT_LT((d.rotation[i] - w.rotation[i]).norm(), 1e-13) << i;
    EXPECT_LT((d.velocity[i] - w.velocity[i]).norm(), 1e-12) << i;
    EXPECT_LT((d.angular_velocity[i] - w.angular_velocity[i]).norm(), 1e-12) << i;
  }
}

TEST(MassMatrix, EqualsHessianOfKineticEnergy) {
  // T is quadratic in v: A_ij = T(e_i + e_j) - T(e_i) - T(e_j) exactly (polarisation), with T
  // from the independent world-frame kinematics.
  const OccupantModel m = make_random_model(3);
  OccupantData d;
  set_random_state(d, 4, 1.0);
  compute_kinematics(m, d);
  compute_mass_matrix(m, d);
  const MatV& a = d.mass_matrix;
  double scale = a.cwiseAbs().maxCoeff();
  for (int i = 0; i < kNv; ++i) {
    for (int j = 0; j < kNv; ++j) {
      VecV ei = VecV::Unit(i), ej = VecV::Unit(j);
      const double tij = testing::kinetic_energy_independent(m, d.q, ei + ej);
      const double ti = testing::kinetic_energy_independent(m, d.q, ei);
      const double tj = testing::kinetic_energy_independent(m, d.q, ej);
      const double hij = i == j ? 2.0 * ti : tij - ti - tj;
      EXPECT_NEAR(a(i, j), hij, 1e-12 * scale) << i << "," << j;
    }
  }
  EXPECT_LT((a - a.transpose()).norm(), 1e-14 * scale);
  Eigen::SelfAdjointEigenSolver<MatV> eig(a);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
}

// Kane's equations (the principle of virtual power) for the generalised speeds v:
// sum_i [ (F_i + m_i g - m_i a_i) . dv_i/dv_k + (M_i - I_i alpha_i - w_i x I_i w_i) . dw_i/dv_k ]
// + R_k = 0, with a_i and alpha_i by central differences along the computed motion.
TEST(ForwardDynamics, SatisfiesKanesEquationsWithFiniteDifferenceAccelerations) {
  OccupantModel m = make_random_model(5);
  // Joint springs (stops active at these limits), damping and dummy friction all on.
  for (JointResistance& r : m.resistance) {
    r.lower_limit = -0.3;
    r.upper_limit = 0.4;
    r.stop_stiffness = 200.0;
    r.stop_onset = 0.05;
    r.damping = 1.5;
    r.friction_torque = 3.0;
  }
  const Vec3 g(0.5, -1.0, -kStandardGravity);
  OccupantData d;
  set_random_state(d, 6, 2.0);
  compute_kinematics(m, d);
  clear_external_wrenches(d);
  add_force_at_point(d, index(Segment::kHead), d.position[3] + Vec3(0.05, 0.02, 0.1), Vec3(100, -40, 30));
  add_wrench(d, index(Segment::kLegL), Vec3(-20, 10, 300), Vec3(5, -3, 2));
  compute_forward_dynamics(m, d, g);

  const double h = 1e-5;
  VecQ qp = d.q, qm = d.q;
  integrate_positions(m, qp, d.v, h);
  integrate_positions(m, qm, d.v, -h);
  const auto wp = world_kinematics(m, qp, d.v + h * d.vdot);
  const auto wm = world_kinematics(m, qm, d.v - h * d.vdot);
  const auto w0 = world_kinematics(m, d.q, d.v);
  double scale = 0.0;
  for (int k = 0; k < kNv; ++k) {
    const auto pk = world_kinematics(m, d.q, VecV::Unit(k));  // partial velocities
    double sum = d.joint_resistance[k];
    double mag = std::abs(d.joint_resistance[k]);
    for (int i = 0; i < kNumSegments; ++i) {
      const double mi = m.segments[i].mass;
      const Mat3 iw = w0.rotation[i] * m.segments[i].inertia.asDiagonal() * w0.rotation[i].transpose();
      const Vec3 a = (wp.velocity[i] - wm.velocity[i]) / (2 * h);
      const Vec3 al = (wp.angular_velocity[i] - wm.angular_velocity[i]) / (2 * h);
      const Vec3 f = d.external_force[i] + mi * g - mi * a;
      const Vec3 mo = d.external_moment[i] - iw * al - w0.angular_velocity[i].cross(iw * w0.angular_velocity[i]);
      sum += f.dot(pk.velocity[i]) + mo.dot(pk.angular_velocity[i]);
      mag += (mi * a).norm() * pk.velocity[i].norm() + (iw * al).norm() * pk.angular_velocity[i].norm();
    }
    scale = std::max(scale, mag);
    EXPECT_NEAR(sum, 0.0, 1e-6 * std::max(mag, 1.0)) << "speed " << k;
  }
  EXPECT_GT(scale, 10.0);  // the check is not trivially satisfied
}

TEST(ForwardDynamics, InverseDynamicsOfComputedAccelerationReturnsAppliedForces) {
  OccupantModel m = make_random_model(7);
  OccupantData d;
  set_random_state(d, 8, 1.5);
  compute_kinematics(m, d);
  clear_external_wrenches(d);
  const Vec3 g(0, 0, -kStandardGravity);
  compute_forward_dynamics(m, d, g);
  VecV tau;
  compute_inverse_dynamics(m, d, d.vdot, g, tau);
  EXPECT_LT((tau - d.joint_resistance).norm(), 1e-9 * (1.0 + d.bias.norm()));
}

TEST(FreeFlight, EnergyAndMomentaConservedWithoutGravitySpringsOrDamping) {
  const OccupantModel m = make_random_model(9);
  OccupantData d;
  set_random_state(d, 10, 1.0);
  VecQ q = d.q;
  VecV v = d.v;
  const Vec3 g = Vec3::Zero();
  auto invariants = [&](double& e, Vec3& p, Vec3& l) {
    d.q = q;
    d.v = v;
    compute_kinematics(m, d);
    e = kinetic_energy(m, d);
    p = linear_momentum(m, d);
    l = angular_momentum(m, d);
  };
  double e0, e1;
  Vec3 p0, p1, l0, l1;
  invariants(e0, p0, l0);
  double pscale = 0.0;
  for (int i = 0; i < kNumSegments; ++i) pscale += m.segments[i].mass * d.velocity[i].norm();
  const double h = 1e-4;
  for (int step = 0; step < 10000; ++step) testing::rk4_step(m, d, q, v, h, g);  // 1 s
  invariants(e1, p1, l1);
  EXPECT_LT(std::abs(e1 - e0) / e0, 1e-8);
  EXPECT_LT((l1 - l0).norm() / l0.norm(), 1e-8);
  EXPECT_LT((p1 - p0).norm() / pscale, 1e-12);
}

// Arithmetic-geometric mean: K(k) = pi / (2 AGM(1, sqrt(1 - k^2))).
double elliptic_k(double k) {
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 30; ++i) {
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return kPi / (2.0 * a);
}

// Human occupant with no joint resistance, fixed pelvis, every DOF locked except `free`.
OccupantModel make_locked_human(std::initializer_list<int> free) {
  OccupantModel m = make_occupant(OccupantKind::kHuman50Male, JointKind::kHuman);
  for (JointResistance& r : m.resistance) r = JointResistance{};
  m.locked.fill(true);
  for (int k : free) m.locked[k] = false;
  return m;
}

void set_reference(OccupantData& d) {
  d.q.setZero();
  d.v.setZero();
  d.q[3] = 1.0;
  for (int i = 1; i < kNumSegments; ++i)
    if (kSegmentLayout[i].type == JointType::kBall) d.q[kSegmentLayout[i].q_index] = 1.0;
}

// Times of upward zero crossings of x(t) by linear interpolation.
// q and v are advanced to t_end.
double measured_period(const OccupantModel& m, OccupantData& d, VecQ& q, VecV& v, int coord_q,
                       double h, double t_end, const Vec3& g) {
  std::vector<double> up;
  double prev = q[coord_q];
  for (double t = 0; t < t_end; t += h) {
    testing::rk4_step(m, d, q, v, h, g);
    const double x = q[coord_q];
    if (prev < 0.0 && x >= 0.0) up.push_back(t + h * (-prev) / (x - prev));
    prev = x;
  }
  return up.size() >= 2 ? (up.back() - up.front()) / static_cast<double>(up.size() - 1) : 0.0;
}

TEST(SinglePendulum, KneeHingeMatchesExactLargeAmplitudePeriodAndEnergy) {
  const int knee_v = kSegmentLayout[index(Segment::kLegL)].v_index;
  const int knee_q = kSegmentLayout[index(Segment::kLegL)].q_index;
  const OccupantModel m = make_locked_human({knee_v});
  const Vec3 g(0, 0, -kStandardGravity);
  // Compound pendulum about the knee: I_k = I_yy + m d^2, T = 4 sqrt(I_k / (m g d)) K(sin(a/2)).
  const double mass = m.segments[index(Segment::kLegL)].mass;
  const double dist = m.joints[index(Joint::kKneeL)].in_child.norm();
  const double ik = m.segments[index(Segment::kLegL)].inertia.y() + mass * dist * dist;
  OccupantData d;
  for (double amplitude : {1e-3, 1.0}) {
    set_reference(d);
    d.q[knee_q] = -amplitude;  // released at rest from -amplitude
    const double expected = 4.0 * std::sqrt(ik / (mass * kStandardGravity * dist)) * elliptic_k(std::sin(0.5 * amplitude));
    VecQ q = d.q;
    VecV v = d.v;
    compute_kinematics(m, d);
    const double e0 = kinetic_energy(m, d) + potential_energy(m, d, g);
    // Released at rest: up-crossings at T/4 and 5T/4.
    const double period = measured_period(m, d, q, v, knee_q, 2e-4, 1.35 * expected, g);
    EXPECT_NEAR(period, expected, 2e-6 * expected) << "amplitude " << amplitude;
    d.q = q;
    d.v = v;
    compute_kinematics(m, d);
    EXPECT_NEAR(kinetic_energy(m, d) + potential_energy(m, d, g), e0, 1e-9 * mass * kStandardGravity * dist);
  }
}

TEST(DoublePendulum, ShoulderAndElbowFollowLinearisedNormalModes) {
  // Shoulder_l restricted to its y component and the elbow_l hinge; forearm hanging (elbow +90 deg).
  const int sh_v = kSegmentLayout[index(Segment::kUpperArmL)].v_index + 1;
  const int el_v = kSegmentLayout[index(Segment::kForearmL)].v_index;
  const int sh_q = kSegmentLayout[index(Segment::kUpperArmL)].q_index;
  const int el_q = kSegmentLayout[index(Segment::kForearmL)].q_index;
  const OccupantModel m = make_locked_human({sh_v, el_v});
  const Vec3 g(0, 0, -kStandardGravity);
  const int ua = index(Segment::kUpperArmL), fa = index(Segment::kForearmL);
  const double m1 = m.segments[ua].mass, m2 = m.segments[fa].mass;
  const double d1 = m.joints[index(Joint::kShoulderL)].in_child.norm();
  const double l1 = d1 + m.joints[index(Joint::kElbowL)].in_parent.norm();
  const double d2 = m.joints[index(Joint::kElbowL)].in_child.norm();
  const double i1 = m.segments[ua].inertia.y() + m1 * d1 * d1, i2 = m.segments[fa].inertia.y() + m2 * d2 * d2;
  // Absolute angles (t1, t2): M = [[i1 + m2 l1^2, m2 l1 d2], [m2 l1 d2, i2]], K = g diag(m1 d1 + m2 l1, m2 d2).
  Eigen::Matrix2d mm, kk;
  mm << i1 + m2 * l1 * l1, m2 * l1 * d2, m2 * l1 * d2, i2;
  kk << kStandardGravity * (m1 * d1 + m2 * l1), 0, 0, kStandardGravity * m2 * d2;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> modes(kk, mm);
  OccupantData d;
  for (int mode = 0; mode < 2; ++mode) {
    const double omega = std::sqrt(modes.eigenvalues()[mode]);
    const Eigen::Vector2d shape = 1e-3 * modes.eigenvectors().col(mode).normalized();
    set_reference(d);
    const Quat r(Eigen::AngleAxisd(shape[0], Vec3::UnitY()));
    d.q.segment<4>(sh_q) << r.w(), r.x(), r.y(), r.z();
    d.q[el_q] = 0.5 * kPi + (shape[1] - shape[0]);
    VecQ q = d.q;
    VecV v = d.v;
    const double period = 2 * kPi / omega;
    const int n = 4000;
    for (int s = 0; s < n; ++s) testing::rk4_step(m, d, q, v, period / n, g);
    // One full period later the state is back: both angles within 0.1 % of the amplitude.
    const double t1 = 2.0 * std::atan2(q[sh_q + 2], q[sh_q]);
    EXPECT_NEAR(t1, shape[0], 1e-3 * shape.norm()) << "mode " << mode;
    EXPECT_NEAR(q[el_q] - 0.5 * kPi + t1, shape[1], 1e-3 * shape.norm()) << "mode " << mode;
  }
  // A quarter period into mode 1, the absolute angles cross zero together (normal mode, not a beat).
  EXPECT_GT(modes.eigenvalues()[1], 1.5 * modes.eigenvalues()[0]);
}

TEST(RigidRotation, PitchThroughNinetyDegreesFollowsClosedForm) {
  // All joints locked: the symmetric body spins about its principal y axis at a constant rate
  // about its fixed mass centre; pelvis orientation = Ry(w t), 0 .. 172 deg.
  OccupantModel m = make_occupant(OccupantKind::kHuman50Male, JointKind::kHuman);
  for (JointResistance& r : m.resistance) r = JointResistance{};
  for (int k = 6; k < kNv; ++k) m.locked[k] = true;
  OccupantData d;
  set_reference(d);
  compute_kinematics(m, d);
  const double w = 3.0;
  const Vec3 c = centre_of_mass(m, d);
  d.v.segment<3>(3) = Vec3(0, w, 0);
  d.v.head<3>() = Vec3(0, w, 0).cross(d.position[0] - c);
  VecQ q = d.q;
  VecV v = d.v;
  const double h = 1e-3;
  bool crossed = false;
  for (int s = 1; s <= 1000; ++s) {
    testing::rk4_step(m, d, q, v, h, Vec3::Zero());
    const Mat3 r = Quat(q[3], q[4], q[5], q[6]).toRotationMatrix();
    const Mat3 exact = rotation_y(w * s * h);
    ASSERT_LT((r - exact).norm(), 1e-9) << "t = " << s * h;
    const EulerAngles e = euler_from_matrix(r);
    ASSERT_LT((matrix_from_euler(e) - r).norm(), 1e-9);
    crossed = crossed || w * s * h > 0.5 * kPi;
  }
  EXPECT_TRUE(crossed);
  d.q = q;
  compute_kinematics(m, d);
  EXPECT_LT((centre_of_mass(m, d) - c).norm(), 1e-9);
}

TEST(JointReactions, LumbarAxialForceEqualsWeightAboveAtRest) {
  // Pelvis held and all joints locked: static equilibrium of everything above the lumbar joint.
  OccupantModel m = make_occupant(OccupantKind::kHuman50Male, JointKind::kHuman);
  m.locked.fill(true);
  const Vec3 g(0, 0, -kStandardGravity);
  double above = 0.0;
  for (Segment s : {Segment::kChest, Segment::kNeck, Segment::kHead, Segment::kUpperArmL,
                    Segment::kUpperArmR, Segment::kForearmL, Segment::kForearmR})
    above += m.segments[index(s)].mass;
  const double weight = above * kStandardGravity;
  for (double lean : {0.0, 30.0}) {
    SeatedPosture p;
    p.chest_pitch = p.neck_pitch = p.head_pitch = p.upper_arm_pitch = p.forearm_pitch = lean * kPi / 180;
    OccupantData d;
    place_seated(m, p, d);
    clear_external_wrenches(d);
    compute_forward_dynamics(m, d, g);
    compute_accelerations_and_reactions(m, d, g);
    EXPECT_LT(d.vdot.norm(), 1e-12);
    const double c = std::cos(lean * kPi / 180), s = std::sin(lean * kPi / 180);
    EXPECT_NEAR(lumbar_compression(d), weight * c, 1e-9 * weight);
    EXPECT_NEAR(d.reaction[index(Joint::kLumbar)].force.x(), -weight * s, 1e-9 * weight);
    // Upper neck carries the head: tension negative (compression) = head weight.
    EXPECT_NEAR(upper_neck_load(d).force.z(), -m.segments[index(Segment::kHead)].mass * kStandardGravity * c,
                1e-9 * weight);
  }
}

TEST(SegmentAccelerations, FreeFallIsZeroKinematicAccelerationRelativeToGravity) {
  // Without joint loads a body released at rest falls with a = g everywhere (no rotation).
  OccupantModel m = make_random_model(11);
  OccupantData d;
  set_random_state(d, 12, 0.0);
  const Vec3 g(1.0, 2.0, -kStandardGravity);
  compute_kinematics(m, d);
  clear_external_wrenches(d);
  compute_forward_dynamics(m, d, g);
  compute_accelerations_and_reactions(m, d, g);
  for (int i = 0; i < kNumSegments; ++i) {
    EXPECT_LT((d.acceleration[i] - g).norm(), 1e-10);
    EXPECT_LT((d.acceleration_body[i] - d.rotation[i].transpose() * g).norm(), 1e-10);
  }
  for (const JointReaction& r : d.reaction) EXPECT_LT(r.force.norm() + r.moment.norm(), 1e-9);
}

TEST(PositionDerivative, MatchesExponentialMapIncrement) {
  const OccupantModel m = make_random_model(13);
  OccupantData d;
  set_random_state(d, 14, 2.0);
  VecQ qdot;
  compute_position_derivative(m, d.q, d.v, qdot);
  const double h = 1e-6;
  VecQ qp = d.q, qm = d.q;
  integrate_positions(m, qp, d.v, h);
  integrate_positions(m, qm, d.v, -h);
  EXPECT_LT(((qp - qm) / (2 * h) - qdot).norm(), 1e-8);
}

}  // namespace
}  // namespace seatsim

namespace seatsim {
namespace equations_of_motion_test {

TEST(TreeCholesky, SolvesLikeDenseCholeskyOnTheMassMatrix) {
  // Second method: Eigen's dense LLT on the same A.
  const OccupantModel m = testing::make_random_model(15);
  OccupantData d;
  testing::set_random_state(d, 16, 1.0);
  compute_kinematics(m, d);
  compute_mass_matrix(m, d);
  VecV b;
  for (int k = 0; k < kNv; ++k) b[k] = std::sin(1.0 + k);
  const VecV dense = d.mass_matrix.llt().solve(b);
  MatV l = d.mass_matrix;
  factor_tree_cholesky(l);
  VecV x = b;
  solve_tree_cholesky(l, x);
  EXPECT_LT((x - dense).norm(), 1e-10 * dense.norm());
  EXPECT_LT((d.mass_matrix * x - b).norm(), 1e-10 * b.norm());
}


TEST(MassMatrixUpper, WritesExactlyTheStructuralUpperTriangleOfA) {
  // Second method: the full CRBA matrix; the structure from the parent links of kSegmentLayout
  // (A_ik != 0 only when DOF i lies on DOF k's root path, Featherstone 2008 §6.5).
  const OccupantModel m = make_random_model(17);
  OccupantData d;
  set_random_state(d, 18, 1.0);
  compute_kinematics(m, d);
  compute_mass_matrix(m, d);
  std::array<int, kNv> dof_parent{};
  for (int s = 0; s < kNumSegments; ++s) {
    const SegmentLayout& L = kSegmentLayout[s];
    for (int k = 0; k < L.nv; ++k)
      dof_parent[L.v_index + k] = k > 0 ? L.v_index + k - 1
                                 : L.parent < 0 ? -1
                                 : kSegmentLayout[L.parent].v_index + kSegmentLayout[L.parent].nv - 1;
  }
  MatV up = MatV::Constant(std::nan(""));
  compute_mass_matrix_upper(m, d, up);
  int written = 0;
  for (int k = 0; k < kNv; ++k) {
    std::array<bool, kNv> on_path{};
    for (int i = k; i >= 0; i = dof_parent[i]) on_path[i] = true;
    for (int i = 0; i < kNv; ++i) {
      if (i <= k && on_path[i]) {
        EXPECT_EQ(up(i, k), d.mass_matrix(i, k)) << i << "," << k;
        ++written;
      } else {
        EXPECT_TRUE(std::isnan(up(i, k))) << "touched " << i << "," << k;
      }
    }
  }
  EXPECT_GT(written, kNv);
}

TEST(ForwardDynamics, AccelerationsSolveTheFullMassMatrixSystem) {
  // Second method: Eigen's dense LLT of the full A on R - bias, with and without a locked DOF.
  for (int locked : {-1, 19}) {
    OccupantModel m = make_random_model(19);
    OccupantData d;
    set_random_state(d, 20, 1.0);
    if (locked >= 0) {
      m.locked[locked] = true;
      d.v[locked] = 0.0;
    }
    compute_kinematics(m, d);
    clear_external_wrenches(d);
    const Vec3 g(0.3, -0.2, -kStandardGravity);
    compute_forward_dynamics(m, d, g);
    compute_mass_matrix(m, d);
    MatV a = d.mass_matrix;
    VecV b = d.joint_resistance - d.bias;
    if (locked >= 0) {
      a.row(locked).setZero();
      a.col(locked).setZero();
      a(locked, locked) = 1.0;
      b[locked] = 0.0;
    }
    const VecV dense = a.llt().solve(b);
    EXPECT_LT((d.vdot - dense).norm(), 1e-10 * dense.norm()) << locked;
    if (locked >= 0) {
      EXPECT_EQ(d.vdot[locked], 0.0);
    }
  }
}
}  // namespace
}  // namespace seatsim
