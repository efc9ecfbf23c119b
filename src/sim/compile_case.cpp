#include "sim/compile_case.hpp"

#include "math/rotation.hpp"
#include "sim/instability.hpp"
#include "sim/validate_model.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <optional>
#include <stdexcept>

namespace seatsim {
namespace {

std::optional<double> opt(const Case& c, const std::string& path) {
  if (!c.present(path)) return std::nullopt;
  return c.number(path);
}

SimulationSettings compile_simulation(const Case& c) {
  SimulationSettings s;
  s.duration = c.number("simulation.duration");
  s.output_interval = c.number("simulation.output_interval");
  s.integrator = c.text("simulation.integrator");
  s.h_initial = c.number("simulation.time_step.initial");
  s.h_min = c.number("simulation.time_step.min");
  s.h_max = c.number("simulation.time_step.max");
  s.rtol = c.number("simulation.tolerance.relative");
  s.atol = c.number("simulation.tolerance.absolute");
  s.output_units = c.text("simulation.output_units");
  auto& o = s.outputs;
  o.positions = c.flag("simulation.outputs.positions");
  o.velocities = c.flag("simulation.outputs.velocities");
  o.accelerations = c.flag("simulation.outputs.accelerations");
  o.restraint = c.flag("simulation.outputs.restraint");
  o.cushions = c.flag("simulation.outputs.cushions");
  o.aircraft = c.flag("simulation.outputs.aircraft");
  o.seat = c.flag("simulation.outputs.seat");
  o.floor_reactions = c.flag("simulation.outputs.floor_reactions");
  o.contacts = c.flag("simulation.outputs.contacts");
  o.injury = c.flag("simulation.outputs.injury");
  o.joints = c.flag("simulation.outputs.joints");
  return s;
}

CrashModel compile_crash(const Case& c) {
  CrashModel m;
  check_standard_test_keys(c);
  PulseSpec spec;
  const std::string& shape = c.text("crash.pulse.shape");
  spec.shape = shape == "half_sine"   ? PulseShape::half_sine
               : shape == "triangle"  ? PulseShape::triangle
               : shape == "trapezoid" ? PulseShape::trapezoid
                                      : PulseShape::none;
  spec.peak = opt(c, "crash.pulse.peak");
  spec.duration = opt(c, "crash.pulse.duration");
  spec.velocity_change = opt(c, "crash.pulse.velocity_change");
  spec.rise_time = opt(c, "crash.pulse.rise_time");
  spec.fall_time = opt(c, "crash.pulse.fall_time");
  spec.start_time = c.number("crash.pulse.start_time");
  spec.azimuth = c.number("crash.pulse.direction.azimuth");
  spec.elevation = c.number("crash.pulse.direction.elevation");
  try {
    m.pulse = make_pulse(spec);
  } catch (const std::invalid_argument& e) {
    c.fail("crash.pulse", e.what());
  }
  static const char* lin[3] = {"crash.acceleration.x", "crash.acceleration.y", "crash.acceleration.z"};
  static const char* ang[3] = {"crash.acceleration.roll", "crash.acceleration.pitch", "crash.acceleration.yaw"};
  for (std::size_t i = 0; i < 3; ++i) {
    if (c.present(lin[i])) m.linear_tables[i] = c.table(lin[i]);
    if (c.present(ang[i])) m.angular_tables[i] = c.table(ang[i]);
  }
  // The paper's sequence (Fig. 2): psi about Z, theta about y', phi about x''.
  m.initial_attitude = matrix_from_euler({c.number("crash.initial_attitude.yaw"), c.number("crash.initial_attitude.pitch"),
                                          c.number("crash.initial_attitude.roll")});
  compile_standard_test(c, m);
  m.initial_angular_velocity = Vec3(c.number("crash.initial_rates.roll"), c.number("crash.initial_rates.pitch"),
                                    c.number("crash.initial_rates.yaw"));
  if (c.present("crash.initial_velocity")) {
    const auto v = c.vector("crash.initial_velocity");
    m.initial_velocity = Vec3(v[0], v[1], v[2]);
  } else {
    // The aircraft moves along the impact vector with the pulse's velocity change, so that the
    // pulse brings it to rest (a sled test's impact speed).
    m.initial_velocity = pulse_velocity_change(m.pulse) * m.pulse.impact_direction;
  }
  m.gravity = c.number("crash.gravity");
  return m;
}

}  // namespace

Model compile_model(const Case& c) {
  Model m;
  m.name = c.present("name") ? c.text("name") : std::filesystem::path(c.file).stem().string();
  m.description = c.text("description");
  m.sim = compile_simulation(c);
  validate_simulation(c, m.sim);  // before the trajectory below is sized from the duration
  m.crash = compile_crash(c);
  add_standard_test_assumptions(c, m);
  compile_occupant_and_seat(c, m);
  compile_restraint(c, m);
  compile_seat_structure(c, m);
  if (c.present("injury.si_until")) m.si_until = c.number("injury.si_until");
  m.rule = c.text("injury.rule");
  validate_model(c, m);
  m.assumptions.push_back({"run.instability_bounds", "", kInstabilityAssumption});
  m.assumptions.push_back({"run.velocity_tolerance", "absolute tolerance / 10 ms",
                           "numerical choice: the velocity states' absolute tolerance is the positions' over 10 ms, "
                           "the crash's shortest load time scale, so a velocity error is weighed by the position "
                           "error it makes; cami-sled's peaks stay within 1 % on tightening tenfold (docs/validation.md)"});
  if (m.settle_time > 0.0)
    m.assumptions.push_back({"run.settle_integrator", "chebyshev_rkc, tolerances x 300, h_max 20 ms",
                             "numerical choice: the settle keeps only its end state (the equilibrium), so it is "
                             "integrated with Runge-Kutta-Chebyshev at loose tolerances (Dormand-Prince at the crash's "
                             "if it fails or exceeds Dormand-Prince's cost); the example cases' summary peaks move "
                             "< 1 % against the Dormand-Prince settle (docs/integrators.md)"});
  m.trajectory = std::make_shared<const AircraftTrajectory>(integrate_aircraft_motion(m.crash, m.sim.duration));
  return m;
}

}  // namespace seatsim
