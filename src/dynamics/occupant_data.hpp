#pragma once
// Everything about the occupant that changes during a run, laid out in the order a right-hand-side
// evaluation fills it. Frames: "world" = inertial X, Y, Z; "body" = the segment's principal axes at
// its mass centre. Spatial 6-vectors are [angular; linear] in body axes at the segment CoM.
#include <array>

#include <Eigen/Core>

#include "dynamics/occupant_model.hpp"
#include "math/types.hpp"

namespace seatsim {

using VecQ = Eigen::Matrix<double, kNq, 1>;
using VecV = Eigen::Matrix<double, kNv, 1>;
using MatV = Eigen::Matrix<double, kNv, kNv>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// Load across a joint: what the parent segment applies to the child, at the joint centre, in the
// child's axes (N, N m). Filled by compute_accelerations_and_reactions.
struct JointReaction {
  Vec3 force = Vec3::Zero();
  Vec3 moment = Vec3::Zero();
};

// The limbs' kinematics once more, four segments a pack (one group: the upper arms and thighs,
// lanes4::kLimbBalls; the other: the forearms and lower legs, kLimbHinges), as the packed RNEA
// loads them: the same values as the per-segment arrays, without a gather per pack. [pack][lane];
// a 3 x 3 matrix's packs row by row (row * 3 + column), S's lower rows column by column.
struct LimbKinematicsPacks {
  double rotation[9][4];
  double joint_rotation[9][4];
  double joint_offset[3][4];
  double body_velocity[6][4];
  double velocity_bias[6][4];
  double subspace_lower[9][4];  // rows 3..5 of S's columns 0..nv-1 (hinges: column 0 only)
  double in_child[3][4];        // the joint centre b from the segment CoM (the model's)
};

struct OccupantData {
  // ---- state (the integrator owns these) -----------------------------------------------------
  // q: [0..2] pelvis CoM position, world, m; [3..6] pelvis orientation quaternion (w, x, y, z),
  // body -> world; then per segment (kSegmentLayout) a relative quaternion child -> parent (ball)
  // or an angle about y (hinge, rad), all zero rotation in the reference position.
  VecQ q = VecQ::Zero();
  // v: [0..2] pelvis CoM velocity, world, m/s; [3..5] pelvis angular velocity, pelvis axes, rad/s;
  // ball: relative angular velocity child w.r.t. parent in child axes, rad/s; hinge: angle rate.
  VecV v = VecV::Zero();
  VecV vdot = VecV::Zero();  // dv/dt (m/s^2, rad/s^2), from compute_forward_dynamics

  // ---- compute_kinematics -------------------------------------------------------------------
  std::array<Mat3, kNumSegments> rotation{};          // body -> world
  std::array<Vec3, kNumSegments> position{};          // CoM, world, m
  std::array<Vec3, kNumSegments> velocity{};          // CoM velocity, world, m/s
  std::array<Vec3, kNumSegments> angular_velocity{};  // world axes, rad/s
  std::array<Mat3, kNumSegments> joint_rotation{};    // child -> parent axes (pelvis: -> world)
  std::array<Vec3, kNumSegments> joint_offset{};      // child CoM from parent CoM, parent axes, m
  std::array<Vec6, kNumSegments> body_velocity{};     // spatial velocity, body axes
  std::array<Vec6, kNumSegments> velocity_bias{};     // velocity-product acceleration c_i, body axes
  std::array<Mat6, kNumSegments> motion_subspace{};   // S_i, first nv columns used, body axes
  std::array<LimbKinematicsPacks, 2> limb_packs{};    // the limbs' of the above, packed (balls, hinges)

  // ---- external loads (cleared by clear_external_wrenches; contacts and belts add to them) ------
  std::array<Vec3, kNumSegments> external_force{};    // world axes, N
  std::array<Vec3, kNumSegments> external_moment{};   // world axes, about the segment CoM, N m

  // ---- compute_forward_dynamics -------------------------------------------------------------
  VecV joint_resistance = VecV::Zero();   // generalised joint forces R (Eq. 2), N m / N
  VecV bias = VecV::Zero();               // -(B + P + Q) of Eq. (2): inverse dynamics at vdot = 0
  // A(q) of Eq. (2), full and symmetric: filled only by compute_mass_matrix (tests, diagnostics);
  // compute_forward_dynamics builds A's upper triangle straight into `factor` instead.
  MatV mass_matrix = MatV::Zero();
  // Tree-sparse Cholesky factor A = L^T L (Featherstone 2008 §6.5), L^T in the structurally
  // non-zero entries of the upper triangle (the rest is never read); locked DOFs factored as unit
  // rows.
  MatV factor = MatV::Zero();

  // ---- compute_accelerations_and_reactions --------------------------------------------------
  std::array<Vec6, kNumSegments> body_acceleration{};      // spatial, body axes (no gravity)
  std::array<Vec3, kNumSegments> acceleration_body{};      // CoM acceleration, body axes, m/s^2
  std::array<Vec3, kNumSegments> acceleration{};           // CoM acceleration, world, m/s^2
  std::array<Vec3, kNumSegments> angular_acceleration{};   // world axes, rad/s^2
  std::array<JointReaction, kNumJoints> reaction{};

  // ---- scratch (CRBA / RNEA) -----------------------------------------------------------------
  std::array<Vec6, kNumSegments> scratch_acc{};
  std::array<Vec6, kNumSegments> scratch_force{};
  // The composite body of each segment with children (CRBA; a leaf's is read from the model).
  std::array<Mat3, kNumSegments> scratch_inertia{};   // composite rotational inertia about origin
  std::array<Vec3, kNumSegments> scratch_moment{};    // composite first moment m c
  std::array<double, kNumSegments> scratch_mass{};
};

}  // namespace seatsim
