#pragma once
// Quasi-static, event-to-event analysis of the seat structure (paper, "Solution Procedure": the
// seat is analysed at increments of the applied loads; the frame's mass is small against the
// occupant's, so each call finds the static equilibrium under the current load vector).
//
// Small displacements, linear elastic members between events, perfectly plastic hinges at beam
// ends (plastic_hinge.hpp). Within one call the load moves proportionally from the current to the
// target load vector; the step is cut exactly where the next hinge forms (smallest load fraction
// over all elastic ends), the hinge is inserted, the tangent is rebuilt and the rest is applied.
// A hinge whose plastic rotation would reverse is returned to elastic and the step is redone
// (elastic unloading). A singular tangent stiffness (a mechanism) is collapse, and so is a tangent
// whose flexibility along the load exceeds 1e5 times the elastic one (Bergan's current stiffness
// parameter below 1e-5: a mechanism held only by round-off or by a hinge direction a fraction of a
// degree off the mechanism's).
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <array>
#include <vector>

#include "seat/frame_element.hpp"
#include "seat/seat_model.hpp"

namespace seatsim {

enum class HingeStatus { Elastic, Plastic };

struct HingeState {
  HingeStatus status = HingeStatus::Elastic;
  Eigen::Vector3d plastic_deformation = Eigen::Vector3d::Zero();  // (extension m, θy rad, θz rad), local, accumulated
};

enum class HingeEventKind { Formed, Unloaded };

struct HingeEvent {
  double parameter = 0.0;  // load-path parameter at the event (time in s, or load factor; see LoadPath)
  int element = -1;        // beam index
  int end = 0;             // 0 = node1 end, 1 = node2 end
  HingeEventKind kind = HingeEventKind::Formed;
  double axial_force = 0.0;  // N (tension +) at the event
  double moment_y = 0.0;     // local My at the end, N m
  double moment_z = 0.0;     // local Mz at the end, N m
};

// The parameter that labels a call's load path: the load goes linearly from the state's current
// load (parameter `start`) to the target (parameter `end`). Dynamic coupling: previous and current
// time; static strength: previous and next load factor.
struct LoadPath {
  double start = 0.0;
  double end = 1.0;
};

enum class SeatUpdateStatus { Reached, Collapsed, EventLimit };

struct SeatState {
  // --- filled by advance_seat_state ---
  Eigen::VectorXd applied_load;   // (6 nodes) current applied nodal forces N / moments N m, global
  Eigen::VectorXd displacement;   // (6 nodes) translations m / rotations rad, global
  // (6 nodes) prescribed displacement of held support DOFs (floor deformation,
  // floor_deformation.hpp), zero elsewhere; `displacement` includes it.
  Eigen::VectorXd support_displacement;
  std::vector<Vector12> beam_end_forces;        // per beam: local forces on the element at its ends, N / N m
  std::vector<std::array<HingeState, 2>> hinges;  // per beam end
  double parameter = 0.0;         // load-path parameter of the current equilibrium
  double plastic_work = 0.0;      // energy dissipated in hinges, J
  double external_work = 0.0;     // work of the applied loads along the event-to-event path, J
  int plastic_hinge_count = 0;    // hinges currently plastic
  bool collapsed = false;         // a mechanism formed; the state stays at the last equilibrium
  double collapse_parameter = 0.0;
  std::vector<HingeEvent> events;  // capacity reserved; events past it are counted, not stored
  int events_dropped = 0;

  // --- workspace (sized once by make_seat_state, reused every call) ---
  struct Workspace {
    Eigen::MatrixXd k_free;          // tangent stiffness on the free DOFs (Jacobi-scaled before factoring)
    Eigen::VectorXd load_free, du_free, scale, du_full, dp_full, work_full;
    Eigen::VectorXd dc_full, uc_full, fc_full;   // prescribed support increment, its expansion and its forces
    Eigen::LDLT<Eigen::MatrixXd> ldlt;
    Eigen::LDLT<Eigen::MatrixXd> elastic_ldlt;   // factor of the virgin (all-elastic) tangent
    Eigen::VectorXd elastic_scale, tmp_free;
    std::vector<Matrix12> beam_tangent;                  // condensed local stiffness per beam
    std::vector<Eigen::Matrix<double, 2, 12>> beam_mu;   // plastic multipliers μ = beam_mu · Δd_local
    std::vector<std::array<Vector12, 2>> flow;           // hinge flow columns G per end
    std::vector<Vector12> beam_dforce;                   // local force increment of the trial step
    std::vector<Eigen::Vector2d> beam_dmu;               // μ of the trial step per end
    std::vector<std::array<bool, 2>> suppressed;         // ends kept elastic in this call (dependent flows)
    // ldlt/scale factor the all-elastic tangent (no plastic hinge), reused across calls while no
    // hinge forms; cleared by every hinge change. With hinges the tangent is rebuilt every call
    // (their flow follows the end forces). Not re-checked for load on a held null mode.
    bool tangent_current = false;
  } work;
};

// A zero-load, undeformed, all-elastic state sized for the model.
SeatState make_seat_state(const SeatModel& model, int event_capacity = 512);

// Moves the state from its current load to `target_load` (6 nodes, global), event to event.
// Reached: equilibrium at the target. Collapsed: a mechanism formed on the way; the state holds
// the last equilibrium (applied_load is the collapse load) and stays collapsed. EventLimit: more
// events than 8 per beam end in one call (cycling); the state holds the last equilibrium.
// Written to run without heap allocation after make_seat_state (fixed-size element algebra,
// reused workspace, in-place LDLT solves; a full event list counts events instead of growing);
// not verified with an allocation counter.
SeatUpdateStatus advance_seat_state(const SeatModel& model, SeatState& state, const Eigen::VectorXd& target_load,
                                    LoadPath path = {});
// The same with prescribed support displacements on the load path: the held DOFs of the supports
// go linearly from state.support_displacement to `target_support` (6 nodes; only held support
// DOFs are read) together with the load. Each step solves the reduced free-DOF system
// K_ff du_f = dp_f − K_fc du_c; element end forces and floor reactions follow from the total
// displacements, the prescribed ones included. Free DOFs are never prescribed.
SeatUpdateStatus advance_seat_state(const SeatModel& model, SeatState& state, const Eigen::VectorXd& target_load,
                                    const Eigen::VectorXd& target_support, LoadPath path);

// Copies the history of `from` (loads, displacements, end forces, hinges, work, events, collapse)
// into `to`, a state of the same model, without reallocating; `to`'s workspace is kept (its
// elastic factor stays valid only if `from` has no plastic hinge). Used by the coupling to start a
// trial analysis from the committed state and to commit a converged trial.
void copy_seat_history(const SeatState& from, SeatState& to);

// Floor reaction at one attachment: force and moment the floor exerts on the seat at the node,
// global axes (the load on the floor fitting is the negative). Free DOFs of the support are ~0.
struct FloorReaction {
  int node = -1;
  Vec3 force = Vec3::Zero();   // N
  Vec3 moment = Vec3::Zero();  // N m, about the attachment node
};
std::vector<FloorReaction> compute_floor_reactions(const SeatModel& model, const SeatState& state);

Vec3 node_translation(const SeatState& state, int node);  // m, global
Vec3 node_rotation(const SeatState& state, int node);     // rad (small rotations), global

}  // namespace seatsim
