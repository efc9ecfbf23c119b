#pragma once
// The whole run's Model: what does not change during a run, compiled once from the case.
#include <string>
#include <vector>

#include "crash/aircraft_motion.hpp"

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

struct Model {
  std::string name, description;
  SimulationSettings sim;
  CrashModel crash;
  AircraftTrajectory trajectory;  // tabulated aircraft motion over [0, duration]
  std::vector<Assumption> assumptions;
};

}  // namespace seatsim
