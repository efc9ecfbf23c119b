#pragma once
// Coupling of the seat structure with the occupant (paper, "Seat Model" and "Solution
// Procedure"): the occupant's loads on the seat (pan and back cushions, belt anchors on the seat)
// go into the quasi-static finite-element seat analysis (seat/seat_analysis.hpp), whose
// deflection moves the cushion planes and the seat anchors the occupant sees; an energy
// absorber's stroke is one more integrated degree of freedom with the stroking seat's mass.
//
// Model side: SeatStructureModel (in Model, const during a run). State side: SeatCouplingData
// (in SimData). The hooks in step.cpp are compute_seat_frames (before the contacts),
// move_seat_anchors (inside update_restraint_input), compute_absorber_rate (after the
// belts) and accept_seat (after an accepted step).
//
// Coupling: the seat is analysed at accepted steps only (its hinge history must not see rejected
// trials); between analyses the occupant sees the last equilibrium deflection. In mode every_step
// an analysis runs after every accepted step; in mode load_increments (the paper's economy) when
// any load group has changed by the increment since the last one. Each analysis is a fixed-point
// iteration with the occupant frozen at the accepted state: trial seat analysis from the committed
// hinge state, cushion and belt loads re-evaluated at the trial cushion planes and anchors, Aitken
// under-relaxation of the interface motion, until the interface moves less than the tolerance;
// then the trial is committed (docs/seat.md, "Coupling in a run").
#include <Eigen/Core>
#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "contact/surface_plane.hpp"
#include "math/types.hpp"
#include "restraint/restraint_system.hpp"
#include "seat/energy_absorber.hpp"
#include "seat/floor_deformation.hpp"
#include "seat/seat_analysis.hpp"
#include "seat/seat_model.hpp"

namespace seatsim {

struct Model;
struct SimData;

// Extra integrated states after the occupant's [q; v]: absorber stroke s (m) and rate (m/s).
inline constexpr int kSeatStateSize = 2;
// Plane-carrying frames of a run: [0] aircraft, [1] seat pan cushion, [2] seat back cushion.
inline constexpr int kSeatFrameCount = 3;
inline constexpr int kPanFrame = 1, kBackFrame = 2;

enum class SeatCouplingMode { every_step, load_increments };

// Load groups whose change triggers an analysis in load_increments mode.
inline constexpr int kSeatLoadGroups = 3 + kBeltSectionCount;  // pan, back, absorber, anchors A1..A4
inline constexpr int kPanGroup = 0, kBackGroup = 1, kAbsorberGroup = 2, kFirstAnchorGroup = 3;

// Least-squares rigid motion of a set of nodes (a plane's carriers): translation = mean, small
// rotation θ = A⁻¹ Σ r × (u − ū), A = Σ (|r|² I − r rᵀ), r from the centroid.
struct RigidFit {
  std::vector<int> nodes;
  Vec3 centroid = Vec3::Zero();  // m, aircraft axes
  Mat3 inverse = Mat3::Zero();   // A⁻¹ (regularised for collinear nodes), 1/m²
};

struct AbsorberCoupling {
  bool present = false;
  EnergyAbsorberModel device;
  Vec3 direction = -Vec3::UnitZ();   // unit, aircraft axes: the seat's motion when stroking
  double stroking_mass = 0.0;        // kg
  std::array<bool, kBeltSectionCount> carries_anchor{};  // anchors A1..A4 ride on the stroking seat
  int node = -1;                     // FE seat: structure node the absorber and guides bear on
};

// The test-2 floor-deformation preload (seat.structure.floor_deformation; floor_deformation.hpp):
// [0] the pitched rail's supports (about y), [1] the rolled rail's (about x); either may be empty.
struct FloorDeformationModel {
  bool present = false;
  std::array<FloorRotation, 2> rails;
  FloorTranslation translation = FloorTranslation::linearized;
  Eigen::VectorXd support_displacement;  // (6 nodes) the full prescribed values
  // The supports' best-fit rigid motion under it: deflections are measured from it for the
  // small-displacement collapse rule (a preload that mostly tilts the seat is not collapse).
  SupportRigidMotion rigid;
};

struct SeatStructureModel {
  bool finite_element = false;
  std::optional<SeatModel> fe;
  RigidFit pan_fit, back_fit;                          // carriers of the cushion planes
  std::array<int, kBeltSectionCount> anchor_node{-1, -1, -1, -1};  // FE node under A1..A4, or -1
  std::vector<int> output_nodes;                       // seat_<node>_d{x,y,z}_m channels
  SeatCouplingMode mode = SeatCouplingMode::load_increments;
  double load_increment = 200.0, yielded_increment = 50.0;  // N
  double deflection_limit = 0.0;  // m, a tenth of the seat's largest node distance (small-displacement range)
  // Interface fixed point: converged when no cushion-plane point (within the seat's size of the
  // plane's centre) and no seat anchor moves by more than `tolerance` between iterates.
  double tolerance = 1e-5;        // m
  int max_iterations = 30;
  double interface_length = 1.0;  // m, the seat's largest node distance: weights plane rotations
  AbsorberCoupling absorber;
  FloorDeformationModel floor_deformation;
};

// What the preload did (make_seat_coupling_data), for summary.json seat.floor_deformation.
struct FloorPreloadResult {
  SeatUpdateStatus status = SeatUpdateStatus::Reached;
  std::size_t events = 0;             // the first `events` hinge events of the seat state are the preload's
  int hinges_formed = 0;
  int plastic_hinges = 0;             // plastic at its end
  double plastic_work = 0.0;          // J
  double largest_deflection = 0.0;    // m, from the undeformed geometry
  int largest_node = -1;
  double largest_from_rigid = 0.0;    // m, from the supports' rigid motion (the collapse measure)
  int largest_from_rigid_node = -1;
  std::vector<FloorReaction> reactions;  // at its end, floor on seat
  bool collapsed = false;
  bool out_of_range = false;          // collapsed by the small-displacement rule
};

struct SeatCouplingData {
  // ---- compute_seat_frames (from y and the last seat analysis) ------------------------------
  double stroke = 0.0, stroke_rate = 0.0;   // absorber DOF at the evaluation, m, m/s
  // ---- compute_absorber_acceleration ---------------------------------------------------------
  double absorber_force = 0.0;              // N, on the stroking seat against the stroke (>= 0 in the device's sense)
  double stroke_acceleration = 0.0;         // m/s^2
  // ---- accept_seat --------------------------------------------------------------------------
  std::optional<SeatState> fe;              // the quasi-static seat (finite-element seat only)
  Eigen::VectorXd load;                     // (6 nodes) occupant loads on the seat at the last accept, N, N m
  std::array<Vec3, kSeatLoadGroups> group_force{};     // resultants at the last accept, N, aircraft axes
  std::array<Vec3, kSeatLoadGroups> analysed_force{};  // resultants at the last analysis
  // Rigid motion of the [0] pan and [1] back cushion planes from the last analysis, aircraft axes:
  // x -> c + t + R(θ)(x − c).
  std::array<Vec3, 2> plane_center{Vec3::Zero(), Vec3::Zero()};       // c, m
  std::array<Vec3, 2> plane_translation{Vec3::Zero(), Vec3::Zero()};  // t, m
  std::array<Vec3, 2> plane_rotation{Vec3::Zero(), Vec3::Zero()};     // θ, rad
  // Displacement of each anchor on the seat (A1..A4; zero if on the airframe) from the last
  // analysis, aircraft axes, m (the absorber's stroke is added separately).
  std::array<Vec3, kBeltSectionCount> anchor_displacement{};
  std::optional<SeatState> trial;           // the fixed-point iterate's analysis (discarded until converged)
  std::optional<SeatState> best;            // the trial with the smallest residual so far, and its load groups
  std::array<Vec3, kSeatLoadGroups> best_force{};
  long coupling_iterations = 0;             // trial analyses over the run
  int most_iterations = 0;                  // largest number in one analysis
  long unconverged_analyses = 0;            // analyses that hit max_iterations (the last trial is committed)
  double relaxation = 1.0;                  // last Aitken factor (start of the next analysis)
  double largest_residual = 0.0;            // m, largest interface residual of a committed analysis
  std::vector<FloorReaction> reactions;     // at the last analysis, floor on seat, N, N m
  std::vector<double> peak_reaction_force, peak_reaction_moment;  // (supports) largest |F| N, |M| N m
  long analyses = 0;                        // seat analyses run
  bool collapsed = false;                   // the seat stays at its last equilibrium from here on
  double collapse_time = 0.0;               // s
  bool deflection_out_of_range = false;     // collapse declared because a deflection left the small-displacement range
  int event_limit_hits = 0;
  EnergyAbsorberState absorber;             // committed absorber state
  double max_stroke = 0.0;                  // m
  FloorPreloadResult preload;               // the floor-deformation preload, if any (not copied: set at make)
};

// Builds the state for a model (sizes everything once). With a floor-deformation preload the
// seat starts from it: the preload is analysed here, before settling.
SeatCouplingData make_seat_coupling_data(const Model& m);

// Frames 1 (pan) and 2 (back) from the aircraft frame, the seat's last deflection and the
// absorber stroke in y.
void compute_seat_frames(const Model& m, SimData& d, double stroke, double stroke_rate);
// Anchors on the seat follow its deflection and the stroke (after the aircraft-fixed anchors are set).
void move_seat_anchors(const Model& m, SimData& d);
// d/dt of the absorber DOF (zeros without an absorber), from the occupant's loads on the seat.
// Returns (ds/dt, d²s/dt²).
Eigen::Vector2d compute_absorber_rate(const Model& m, SimData& d);
// After an accepted step at time t (forces evaluated at the accepted state): commit the absorber,
// analyse the seat when due.
void accept_seat(const Model& m, SimData& d, double t);

// Channel names of the seat group (deflections, floor reactions, absorber) for this model.
std::vector<std::string> seat_channel_names(const Model& m);
// The values of those channels from the current data.
void append_seat_channels(const Model& m, const SimData& d, std::vector<double>& row);
// summary.json `seat`: type, analyses, hinge events, peak floor reactions, absorber stroke and energy.
nlohmann::ordered_json seat_summary(const Model& m, const SimData& d);
// model.json `seat.structure`: nodes, beams and supports (absent for a rigid seat).
nlohmann::ordered_json seat_structure_json(const Model& m);

}  // namespace seatsim
