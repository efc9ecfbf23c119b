#include "sim/run.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "io/atomic_file.hpp"
#include "version.hpp"

namespace seatsim {

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::completed: return "completed";
    case RunStatus::failed: return "failed";
    case RunStatus::interrupted: return "interrupted";
  }
  return "?";
}

namespace {

using json = nlohmann::ordered_json;
constexpr double kRadToDeg = 180.0 / kPi;

// Paper's Euler angles (psi about Z, theta about y', phi about x'') of R = Rz Ry Rx.
Vec3 yaw_pitch_roll(const Mat3& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  return {std::atan2(r(1, 0), r(0, 0)) + 0.0, pitch + 0.0, std::atan2(r(2, 1), r(2, 2)) + 0.0};
}

// Channel group 6 of the paper: aircraft displacement, velocity and acceleration.
void add_aircraft_columns(std::vector<std::string>& names) {
  for (const char* n : {"aircraft_x_m", "aircraft_y_m", "aircraft_z_m", "aircraft_vx_m_s", "aircraft_vy_m_s",
                        "aircraft_vz_m_s", "aircraft_ax_g", "aircraft_ay_g", "aircraft_az_g", "aircraft_pulse_g",
                        "aircraft_yaw_deg", "aircraft_pitch_deg", "aircraft_roll_deg"})
    names.emplace_back(n);
}

void append_aircraft_row(const Model& m, double t, std::vector<double>& v) {
  AircraftState a;
  evaluate_aircraft(m.crash, m.trajectory, t, a);
  const Vec3 e = yaw_pitch_roll(a.rotation);
  const double g = kStandardGravity;
  for (double x : {a.position.x(), a.position.y(), a.position.z(), a.velocity.x(), a.velocity.y(), a.velocity.z(),
                   a.body_acceleration.x() / g, a.body_acceleration.y() / g, a.body_acceleration.z() / g,
                   pulse_magnitude(m.crash.pulse, t) / g, e[0] * kRadToDeg, e[1] * kRadToDeg, e[2] * kRadToDeg})
    v.push_back(x + 0.0);  // + 0.0 turns -0 into 0 in the CSV
}

json assumptions_json(const Model& m) {
  json a = json::array();
  for (const auto& x : m.assumptions) a.push_back({{"key", x.key}, {"value", x.value}, {"source", x.source}});
  return a;
}

json model_json(const Model& m) {
  json j;
  j["frame"] = "aircraft: x forward, y left, z up, m";
  j["crash"] = {{"pulse_shape", to_string(m.crash.pulse.shape)},
                {"impact_direction", {m.crash.pulse.impact_direction.x(), m.crash.pulse.impact_direction.y(),
                                      m.crash.pulse.impact_direction.z()}}};
  return j;
}

}  // namespace

RunOutput run_simulation(const Model& m, const RunOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  RunOutput out;
  auto& ch = out.channels;
  ch.names.emplace_back("time_s");
  if (m.sim.outputs.aircraft) add_aircraft_columns(ch.names);
  const std::size_t n_rows = static_cast<std::size_t>(std::floor(m.sim.duration / m.sim.output_interval + 1e-9)) + 1;
  ch.values.reserve(n_rows * ch.names.size());

  // The occupant is not built yet: this run computes the crash conditions only (the aircraft's
  // motion, tabulated by RK4 at 10 us), and says so.
  long steps = static_cast<long>(m.trajectory.t.size()) - 1;
  for (std::size_t i = 0; i < n_rows; ++i) {
    if (opt.interrupt && opt.interrupt->load() != 0) {
      out.status = RunStatus::interrupted;
      out.interrupt_signal = opt.interrupt->load();
      out.failure = fmt::format("interrupted by signal {} at t = {} s", out.interrupt_signal,
                                static_cast<double>(i) * m.sim.output_interval);
      break;
    }
    const double t = std::min(static_cast<double>(i) * m.sim.output_interval, m.sim.duration);
    ch.values.push_back(t);
    if (m.sim.outputs.aircraft) append_aircraft_row(m, t, ch.values);
    if (opt.on_progress && (i % 64 == 0 || i + 1 == n_rows)) {
      Progress p{t, m.sim.duration, steps,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count()};
      opt.on_progress(p);
    }
  }

  const double t_reached = ch.rows() ? ch.values[(ch.rows() - 1) * ch.names.size()] : 0.0;
  json& s = out.summary;
  s["seatsim_version"] = kVersion;
  s["case"] = {{"name", m.name}, {"description", m.description}};
  s["status"] = to_string(out.status);
  if (out.status != RunStatus::completed) s["failure"] = out.failure;
  s["duration_s"] = t_reached;
  s["solver"] = {{"method", "aircraft motion only: classical RK4 at a fixed 10 us"},
                 {"steps", steps},
                 {"rhs_evaluations", 4 * steps},
                 {"rejected_steps", 0}};
  s["crash"] = {{"pulse_shape", to_string(m.crash.pulse.shape)},
                {"pulse_peak_g", m.crash.pulse.peak / kStandardGravity},
                {"pulse_duration_s", m.crash.pulse.duration},
                {"pulse_velocity_change_m_s", pulse_velocity_change(m.crash.pulse)},
                {"initial_speed_m_s", m.crash.initial_velocity.norm()}};
  s["warnings"] = json::array({"the occupant model is not built yet: this run computes the crash conditions "
                               "(aircraft motion) only"});
  s["assumptions"] = assumptions_json(m);
  out.model = model_json(m);
  out.timing = {{"wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count()}};
  return out;
}

void write_outputs(const RunOutput& out, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  write_file_atomic(dir / "channels.csv", to_csv(out.channels));
  write_file_atomic(dir / "model.json", out.model.dump(2) + "\n");
  write_file_atomic(dir / "timing.json", out.timing.dump(2) + "\n");
  write_file_atomic(dir / "summary.json", out.summary.dump(2) + "\n");
}

std::string format_summary(const RunOutput& out, const std::string& units) {
  const auto& s = out.summary;
  std::string r;
  r += fmt::format("seatsim {}  case {}: {}\n", s.value("seatsim_version", ""), s["case"].value("name", ""),
                   s.value("status", ""));
  if (s.contains("failure")) r += fmt::format("  failure: {}\n", s["failure"].get<std::string>());
  r += fmt::format("  simulated {:.4f} s, {} steps, {} rhs evaluations, {} rejected ({})\n", s.value("duration_s", 0.0),
                   s["solver"].value("steps", 0L), s["solver"].value("rhs_evaluations", 0L),
                   s["solver"].value("rejected_steps", 0L), s["solver"].value("method", ""));
  const bool english = units == "English";
  if (s.contains("crash")) {
    const auto& c = s["crash"];
    const double dv = c.value("pulse_velocity_change_m_s", 0.0), v0 = c.value("initial_speed_m_s", 0.0);
    r += fmt::format("  pulse {} {:.2f} g, {:.4f} s, velocity change {:.3f} {}, initial speed {:.3f} {}\n",
                     c.value("pulse_shape", ""), c.value("pulse_peak_g", 0.0), c.value("pulse_duration_s", 0.0),
                     english ? dv / 0.3048 : dv, english ? "ft/s" : "m/s", english ? v0 / 0.3048 : v0,
                     english ? "ft/s" : "m/s");
  }
  if (s.contains("warnings"))
    for (const auto& w : s["warnings"]) r += fmt::format("  warning: {}\n", w.get<std::string>());
  if (out.timing.contains("wall_s")) r += fmt::format("  wall time {:.3f} s\n", out.timing["wall_s"].get<double>());
  return r;
}

}  // namespace seatsim
