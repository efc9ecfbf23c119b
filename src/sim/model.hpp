#pragma once
// The whole run's Model: what does not change during a run, compiled once from the case.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "contact/contact_model.hpp"
#include "crash/aircraft_motion.hpp"
#include "dynamics/occupant_model.hpp"
#include "occupant/builtin_occupants.hpp"
#include "restraint/restraint_system.hpp"
#include "sim/seat_coupling.hpp"

namespace seatsim {

struct OutputGroups {
  bool positions = true, velocities = true, accelerations = true, restraint = true, cushions = true,
       aircraft = true, seat = true, floor_reactions = true, contacts = true, injury = true, joints = true;
};

struct SimulationSettings {
  double duration = 0.2;          // s
  double output_interval = 5e-4;  // s
  std::string integrator = "adams_moulton";
  double h_initial = 1e-5, h_min = 1e-9, h_max = 5e-4;  // s
  double rtol = 1e-6, atol = 1e-8;
  std::string output_units = "SI";
  OutputGroups outputs;
};

// A value the run used that the user did not give, with where it comes from (listed in
// summary.json `assumptions`).
struct Assumption {
  std::string key;     // what it is, e.g. "occupant.joints.neck.limit"
  std::string value;   // with its unit
  std::string source;  // source tag or the reasoning
};

// Rigid seat (paper, "Seat Model": pan and back fixed relative to the aircraft), aircraft axes.
struct RigidSeat {
  Vec3 reference_point = Vec3::Zero();  // m
  double pan_angle = 0.0, back_angle = 0.0;  // rad
  double pan_length = 0.5, back_height = 0.8, width = 0.5, floor_height = 0.42;  // m
  int pan_plane = -1, back_plane = -1, floor_plane = -1;  // indices in ContactModel::planes
};

struct Model {
  std::string name, description;
  SimulationSettings sim;
  CrashModel crash;
  // Tabulated aircraft motion over [0, duration] (2.1 MB for 0.2 s at 10 us), set by compile_model
  // and immutable after it: shared, so the copy run_simulation completes (belt fit) does not copy
  // it (on cami-sled that copy was ~510 of the run's 2000 page faults).
  std::shared_ptr<const AircraftTrajectory> trajectory;
  // ---- occupant, seat and contacts ---------------------------------------------------------
  std::string occupant_type;      // "hybrid2_50th" | "human_50th"
  OccupantModel occupant;
  SeatedPosture posture;          // before settling; pelvis position from the seat geometry
  double settle_time = 0.2;       // s
  RigidSeat seat;
  SeatStructureModel seat_structure;  // finite-element seat, energy absorber (seat_coupling.hpp)
  ContactModel contact;
  std::vector<int> cabin_planes;  // indices in ContactModel::planes
  std::vector<int> airbag_planes; // cabin.airbags: indices in ContactModel::planes (inflatable restraints)
  // ---- restraint --------------------------------------------------------------------------
  bool has_restraint = false;
  RestraintModel restraint;
  std::array<Vec3, kBeltSectionCount> anchors{};  // A1..A4, aircraft axes, m
  double belt_slack = 0.0, belt_preload = 0.0;    // m, N (fitted after settling)
  std::array<double, 3> belt_strain{}, belt_force{};  // webbing loading points (-, N)
  double belt_rate_coefficient = 0.0;                 // s/m
  std::optional<double> si_until;  // s, Severity Index integration end (injury.si_until)
  std::string rule = "none";       // injury.rule: regulation checked at the end of the run
  std::vector<Assumption> assumptions;
};

}  // namespace seatsim
