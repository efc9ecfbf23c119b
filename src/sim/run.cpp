#include "sim/run.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/kinematics.hpp"
#include "injury/certification_limits.hpp"
#include "injury/compute_injury.hpp"
#include "injury/j211_filter.hpp"
#include "integrate/integrate.hpp"
#include "math/rotation.hpp"
#include "io/atomic_file.hpp"
#include "report/write_report.hpp"
#include "sim/instability.hpp"
#include "sim/record.hpp"
#include "sim/settle.hpp"
#include "sim/step.hpp"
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

json assumptions_json(const Model& m) {
  json a = json::array();
  for (const auto& x : m.assumptions) a.push_back({{"key", x.key}, {"value", x.value}, {"source", x.source}});
  return a;
}

json vec_json(const Vec3& v) { return json::array({v.x() + 0.0, v.y() + 0.0, v.z() + 0.0}); }

json plane_json(const std::string& name, const Plane& p) {
  json j = {{"name", name}, {"point_m", vec_json(p.point)}, {"normal", vec_json(p.normal)}};
  if (p.bounded) {
    j["u_axis"] = vec_json(p.axis_u);
    j["half_extent_m"] = {p.half_u, p.half_v};
  }
  return j;
}

// A joint's resistance constants after scaling and overrides (SI; angles in deg).
json joint_resistance_json(const JointResistance& r, JointType type) {
  constexpr double deg = 180.0 / kPi;
  json j;
  if (type == JointType::kHinge) {
    j["lower_limit_deg"] = r.lower_limit * deg;
    j["upper_limit_deg"] = r.upper_limit * deg;
  } else if (!r.ball_limit_positive.isZero() || !r.ball_limit_negative.isZero()) {
    j["limit_positive_deg"] = vec_json(r.ball_limit_positive * deg);
    j["limit_negative_deg"] = vec_json(r.ball_limit_negative * deg);
  } else {
    j["cone_limit_deg"] = r.upper_limit * deg;
  }
  j["stop_stiffness_N_m_per_rad"] = r.stop_stiffness;
  j["stop_onset_deg"] = r.stop_onset * deg;
  j["stop_damping_N_m_s_per_rad"] = r.stop_damping;
  j["damping_N_m_s_per_rad"] = r.damping;
  j["friction_torque_N_m"] = r.friction_torque;
  j["friction_rate_rad_s"] = r.friction_rate;
  return j;
}

// model.json: the run's static geometry, so a report or a script can draw the run.
json model_json(const Model& m) {
  // Room for every key at once: an ordered_json object is a vector of pair<const string, json>,
  // whose move copies the key and so is not noexcept, and growing it copied every member made
  // so far (the segments and joints arrays) in full. The arrays are moved in, not copied.
  json j = json::object();
  j.get_ptr<json::object_t*>()->reserve(12);
  j["frame"] = "aircraft: x forward, y left, z up, m";
  json segs = json::array();
  for (int s = 0; s < kNumSegments; ++s) {
    json surf = json::array();
    for (const BodySurface& b : m.occupant.surfaces) {
      if (b.segment != s) continue;
      const Mat3 r = b.orientation.toRotationMatrix();
      const char* shape = b.shape == ContactShape::kEllipsoid ? "ellipsoid" : b.shape == ContactShape::kSphere ? "sphere" : "cylinder";
      surf.push_back({{"name", std::string(b.name)}, {"shape", shape}, {"semi_axes_m", vec_json(b.semi_axes)},
                      {"offset_m", vec_json(b.offset)},
                      {"rotation", json::array({vec_json(r.row(0)), vec_json(r.row(1)), vec_json(r.row(2))})}});
    }
    segs.push_back({{"name", std::string(kSegmentLayout[static_cast<std::size_t>(s)].name)},
                    {"mass_kg", m.occupant.segments[static_cast<std::size_t>(s)].mass},
                    {"inertia_kg_m2", vec_json(m.occupant.segments[static_cast<std::size_t>(s)].inertia)},
                    {"surfaces", std::move(surf)}});
  }
  j["occupant"] = {{"type", m.occupant_type}, {"mass_kg", total_mass(m.occupant)}};
  // Case keys that overrode a built-in property (occupant.segments / joints_override / surfaces).
  json overridden = json::array();
  for (const Assumption& a : m.assumptions)
    if (a.key.rfind("occupant.segments.", 0) == 0 || a.key.rfind("occupant.joints_override.", 0) == 0 ||
        a.key.rfind("occupant.surfaces.", 0) == 0)
      overridden.push_back({{"key", a.key}, {"value", a.value}});
  j["occupant"]["overridden"] = std::move(overridden);
  j["segments"] = std::move(segs);
  json joints = json::array();
  for (int k = 0; k < kNumJoints; ++k)
    joints.push_back({{"name", std::string(kJointNames[static_cast<std::size_t>(k)])},
                      {"parent", std::string(kSegmentLayout[static_cast<std::size_t>(kSegmentLayout[static_cast<std::size_t>(k + 1)].parent)].name)},
                      {"child", std::string(kSegmentLayout[static_cast<std::size_t>(k + 1)].name)},
                      {"in_parent_m", vec_json(m.occupant.joints[static_cast<std::size_t>(k)].in_parent)},
                      {"in_child_m", vec_json(m.occupant.joints[static_cast<std::size_t>(k)].in_child)},
                      {"resistance", joint_resistance_json(m.occupant.resistance[static_cast<std::size_t>(k)],
                                                           kSegmentLayout[static_cast<std::size_t>(k + 1)].type)}});
  j["joints"] = std::move(joints);
  const auto& planes = m.contact.planes;
  j["seat"] = {{"type", "rigid"},
               {"reference_point_m", vec_json(m.seat.reference_point)},
               {"planes", json::array({plane_json("pan", planes[static_cast<std::size_t>(m.seat.pan_plane)].plane),
                                       plane_json("back", planes[static_cast<std::size_t>(m.seat.back_plane)].plane)})}};
  if (m.seat_structure.finite_element) j["seat"]["type"] = "finite_element";
  if (m.seat_structure.finite_element) j["seat"]["structure"] = seat_structure_json(m);
  const Plane& fl = planes[static_cast<std::size_t>(m.seat.floor_plane)].plane;
  j["floor"] = {{"point_m", vec_json(fl.point)}, {"normal", vec_json(fl.normal)}};
  j["cabin_planes"] = json::array();
  for (int p : m.cabin_planes) j["cabin_planes"].push_back(plane_json(planes[static_cast<std::size_t>(p)].name, planes[static_cast<std::size_t>(p)].plane));
  if (!m.airbag_planes.empty()) {
    j["airbags"] = json::array();
    for (int p : m.airbag_planes) {
      json a = plane_json(planes[static_cast<std::size_t>(p)].name, planes[static_cast<std::size_t>(p)].plane);
      a["trigger_time_s"] = planes[static_cast<std::size_t>(p)].active_from;
      j["airbags"].push_back(std::move(a));
    }
  }
  if (m.has_restraint) {
    static const char* names[kBeltSectionCount] = {"A1", "A2", "A3", "A4"};
    json anchors = json::object();
    json sections = json::array();
    for (int s = 0; s < kBeltSectionCount; ++s) {
      if (!section_active(m.restraint.configuration, s)) continue;
      const int a = m.restraint.sections[static_cast<std::size_t>(s)].anchor;
      anchors[names[a]] = vec_json(m.anchors[static_cast<std::size_t>(a)]);
      sections.push_back({{"name", std::string(s == 0 ? "lap_left" : s == 1 ? "lap_right" : s == 2 ? "shoulder" : "shoulder_right")},
                          {"from", names[a]}, {"to", "B"},
                          {"free_length_m", m.restraint.sections[static_cast<std::size_t>(s)].webbing.free_length}});
    }
    j["belts"] = {{"configuration", m.restraint.configuration == RestraintConfiguration::lap ? "lap"
                                   : m.restraint.configuration == RestraintConfiguration::lap_double_harness ? "lap_double_harness"
                                   : m.restraint.configuration == RestraintConfiguration::lap_diagonal_left ? "lap_diagonal_left"
                                                                                                             : "lap_diagonal_right"},
                  {"anchors", std::move(anchors)}, {"sections", std::move(sections)}};
  }
  return j;
}


// Fills the evaluated state of d at time t from a state vector: forces, accelerations, reactions.
void evaluate_outputs(const Model& m, SimData& d, double t, const SimState& y) {
  SimState scratch;
  evaluate_step(m, d, t, y, scratch, EvaluationUse::forces_only);
  compute_accelerations_and_reactions(m.occupant, d.occupant, Vec3(0, 0, -m.crash.gravity));
}

// The crash's system: SimSystem, plus the injury record's channels after every derivative
// evaluation (stage outputs, integrate/ode_system.hpp), which Dormand-Prince and Adams-Moulton
// interpolate for the Recorder's 20 kHz samples. `enabled` false
// (RunOptions::evaluate_injury_samples) leaves them out and the Recorder evaluates each sample
// instead.
struct CrashSystem : SimSystem {
  using Outputs = InjurySample;
  bool enabled = true;
  void outputs(Outputs& g) {
    if (!enabled) return;
    // Only what injury_sample_values reads (nothing else reads d's outputs: the rows are
    // evaluated in the Recorder's own SimData).
    compute_injury_accelerations_and_reactions(model.occupant, data.occupant, Vec3(0, 0, -model.crash.gravity));
    injury_sample_values(model, data, g);
  }
};

// Samples outputs on the fixed grids inside each accepted step, and watches for trouble.
// The samples are evaluated in their own SimData (`out`, given the committed state of d before
// each step's samples), not in d: d keeps the integrator's last evaluation, Dormand-Prince's FSAL
// stage at the accepted state, which accept_step then commits from without evaluating again.
struct Recorder {
  const Model& m;
  SimData& d;
  SimData& out;
  const RunOptions& opt;
  ChannelTable& table;
  ChannelSet& injury;
  std::size_t n_rows, n_injury;
  std::size_t next_row = 0, next_sample = 0;
  long steps = 0;
  std::chrono::steady_clock::time_point wall0{};
  RunStatus status = RunStatus::completed;
  std::string message{};
  int signal = 0;
  InstabilityBounds bounds{};
  bool interpolate_samples = false;  // the 20 kHz samples from the stepper's stage outputs

  double row_time(std::size_t i) const { return std::min(static_cast<double>(i) * m.sim.output_interval, m.sim.duration); }
  double sample_time(std::size_t i) const { return static_cast<double>(i) * injury.dt_s; }

  // Rows and 20 kHz samples due up to t_end, in time order, with one evaluation where a row and
  // a sample fall at the same instant (the 0.5 ms rows are every 10th sample; on cami-sled 334 of
  // the 401 row times equal their sample time exactly). An evaluation depends only on (t, y) and
  // the committed state, so the order and the sharing leave every value as it was.
  void record_until(double t_end, const auto& interpolate) {
    SimState y;
    constexpr double kNever = std::numeric_limits<double>::infinity();
    bool synced = false;
    for (;;) {
      const double tr = next_row < n_rows && row_time(next_row) <= t_end ? row_time(next_row) : kNever;
      const double ts = next_sample < n_injury && sample_time(next_sample) <= t_end ? sample_time(next_sample) : kNever;
      const double t = std::min(tr, ts);
      if (t == kNever) break;
      if (!synced) copy_committed_state(d, out);  // once per step, and only for a step with samples
      synced = true;
      interpolate(t, y);
      evaluate_outputs(m, out, t, y);
      if (tr == t) {
        append_channel_row(m, out, t, table);
        ++next_row;
      }
      if (ts == t) {
        store_injury_sample(m, out, next_sample, injury);
        ++next_sample;
      }
    }
  }

  // Samples inside the step (and at its end) are taken before accept_step commits the history
  // (cushion and webbing hysteresis, capstan splits, belt and latch-plate positions) at t: the
  // step was integrated with the history of its start, and an earlier time evaluated with the
  // later history reads, e.g., a webbing past its yield point on its unloading curve (a sawtooth
  // of ~0.4 kN per step on cami-sled's shoulder strap, which made the injury figures depend on
  // the step size).
  template <class View>
  void before_accept(const View& v) {
    if (interpolate_samples && v.interpolates_outputs()) {
      record_rows_until(v.t(), [&](double t, SimState& y) { v.interpolate(t, y); });
      InjurySample g;
      while (next_sample < n_injury && sample_time(next_sample) <= v.t()) {
        v.interpolate_outputs(sample_time(next_sample), g);
        store_injury_values(g, next_sample, injury);
        ++next_sample;
      }
      return;
    }
    record_until(v.t(), [&](double t, SimState& y) { v.interpolate(t, y); });
  }

  // The rows alone (each an evaluation at the interpolated state), when the samples come from
  // the stage outputs.
  void record_rows_until(double t_end, const auto& interpolate) {
    SimState y;
    bool synced = false;
    while (next_row < n_rows && row_time(next_row) <= t_end) {
      if (!synced) copy_committed_state(d, out);
      synced = true;
      const double t = row_time(next_row);
      interpolate(t, y);
      evaluate_outputs(m, out, t, y);
      append_channel_row(m, out, t, table);
      ++next_row;
    }
  }

  template <class View>
  bool on_step(const View& v) {
    ++steps;
    // d holds the evaluation at the accepted state (accept_step's, or the FSAL stage it reused):
    // it must still be physical (sim/instability.cpp).
    // The step was recorded before the commit (before_accept), so the outputs show the run up to
    // where it failed.
    std::string unstable = check_instability(m, bounds, d, v.t());
    if (!unstable.empty()) {
      status = RunStatus::failed;
      message = std::move(unstable);
      return false;
    }
    if (opt.interrupt && opt.interrupt->load() != 0) {
      status = RunStatus::interrupted;
      signal = opt.interrupt->load();
      message = fmt::format("interrupted by signal {} at t = {} s", signal, v.t());
      return false;
    }
    if (opt.on_progress && steps % 200 == 0)
      opt.on_progress({v.t(), m.sim.duration, steps,
                       std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count()});
    return true;
  }
};

// A channel J211-filtered at `cfc`: compute_injury's own filtered series where it used that class
// (the same input, dt and class, so the same numbers), else filtered here.
struct FilteredSource {
  const ChannelSet& rec;
  const FilteredChannels& injury_filtered;
  const InjuryResults& injury;
  std::vector<double> operator()(Channel c, int cfc) const {
    const std::vector<double>& pre = injury_filtered[static_cast<std::size_t>(c)];
    const int applied = injury.cfc[static_cast<std::size_t>(channel_info(c).group)];
    if (cfc > 0 && applied == cfc && !pre.empty() && pre.size() == rec[c].size()) return pre;
    return filter_j211(rec[c], rec.dt_s, cfc);
  }
};

json peak_json(const FilteredSource& source, Channel x, Channel y, Channel z, int cfc, std::size_t n) {
  std::array<std::vector<double>, 3> f;
  const Channel cs[3] = {x, y, z};
  for (int k = 0; k < 3; ++k) {
    const auto& raw = source.rec[cs[k]];
    const std::span<const double> used(raw.data(), n);
    f[static_cast<std::size_t>(k)] = n > 2 && n == raw.size() ? source(cs[k], cfc)
                                     : n > 2                  ? filter_j211(used, source.rec.dt_s, cfc)
                                                              : std::vector<double>(used.begin(), used.end());
  }
  double px = 0, py = 0, pz = 0, pr = 0;
  for (std::size_t i = 0; i < n; ++i) {
    px = std::max(px, std::abs(f[0][i]));
    py = std::max(py, std::abs(f[1][i]));
    pz = std::max(pz, std::abs(f[2][i]));
    pr = std::max(pr, std::sqrt(f[0][i] * f[0][i] + f[1][i] * f[1][i] + f[2][i] * f[2][i]));
  }
  const double g = kStandardGravity;
  return {{"x_g", px / g}, {"y_g", py / g}, {"z_g", pz / g}, {"resultant_g", pr / g}};
}

}  // namespace

IntegratorSettings integrator_settings(const Model& m) {
  IntegratorSettings s;
  s.method = m.sim.integrator == "dormand_prince" ? IntegrationMethod::dormand_prince : IntegrationMethod::adams_moulton;
  s.h_initial = m.sim.h_initial;
  s.h_min = m.sim.h_min;
  s.h_max = m.sim.h_max;
  s.rtol = m.sim.rtol;
  s.atol = m.sim.atol;
  // The absorber's stroke and the belts' slides enter the error test only where they are states
  // of this problem; otherwise they stay zero and would dilute the RMS norm (error_norm.hpp).
  s.counted_components.assign(kStateSize, true);
  for (int i = 0; i < kSeatStateSize; ++i)
    s.counted_components[static_cast<std::size_t>(kSeatStateOffset + i)] = m.seat_structure.absorber.present;
  for (int i = 0; i < kRestraintSlideSize; ++i)
    s.counted_components[static_cast<std::size_t>(kRestraintStateOffset + i)] =
        m.has_restraint && m.restraint.integrated_sliding;
  // Slide states (integrated sliding): absolute tolerance 100 x atol (1 um at the default 1e-8 m).
  // They are displacements of a few mm to cm, so atol + rtol |y| made them the tightest states
  // of the run: on cami-sled the latch plate's and lap belts' slides were the largest term of
  // the error norm in ~85 % of the rejected steps. 1 um of belt position is far below the mm a
  // belt load depends on; cami-sled's peaks move <= 1 % with it (tau = 0.1 ms), the steps drop 3x
  // (docs/validation.md, Numerical convergence).
  s.atol_components.assign(kStateSize, s.atol);
  if (m.has_restraint && m.restraint.integrated_sliding) {
    constexpr double kSlideAtolFactor = 100.0;
    for (int i = 0; i < kRestraintSlideSize; ++i)
      s.atol_components[static_cast<std::size_t>(kRestraintStateOffset + i)] = kSlideAtolFactor * s.atol;
  }
  // Velocity states (the occupant's v, the absorber's stroke rate): absolute tolerance atol / T_v,
  // T_v = 10 ms, i.e. 1e-6 m/s and rad/s at the default 1e-8. A velocity error dv persisting over
  // T_v moves a position by dv T_v, so the test weighs both alike over the crash's shortest load
  // time scale (belt and cushion loads, a head strike, rise over ~10 ms). One atol for every state
  // in its own SI unit held a joint rate passing through zero to 1e-8 rad/s: on cami-sled the
  // largest term of the error norm was a joint rate (lumbar, lower neck, elbow, hip) in nearly
  // every step. With T_v the crash takes 4885 calls instead of 7507, every summary peak is within
  // 0.6 % of a 1e-8 run and within 1 % on tightening tenfold (docs/validation.md, Numerical
  // convergence); 1 ms (1000 x atol) gains little more (4399 calls).
  constexpr double kVelocityToleranceTime = 0.01;  // s
  for (int i = 0; i < kNv; ++i) s.atol_components[static_cast<std::size_t>(kNq + i)] = s.atol / kVelocityToleranceTime;
  s.atol_components[static_cast<std::size_t>(kSeatStateOffset + 1)] = s.atol / kVelocityToleranceTime;
  return s;
}

RunOutput run_simulation(const Model& model_in, const RunOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  RunOutput out;
  Model m = model_in;  // completed below by the initial-position procedure, then const
  SimData d;
  d.contact = make_contact_state(m.contact);
  d.seat = make_seat_coupling_data(m);
  place_seated(m.occupant, m.posture, d.occupant);
  turn_with_initial_attitude(m, d.occupant);
  const IntegratorSettings settings = integrator_settings(m);
  json settle_json;

  // ---- initial position (paper, "Program Input and Initialization"): the weight loads the
  // cushions and floor in the aircraft at rest at its t = 0 attitude (a damped settle).
  SimState y = pack_state(d.occupant);
  if (m.settle_time > 0.0) {
    SettleOutcome settled = settle_occupant(m, d, y, opt.interrupt);
    if (!settled.completed) {
      out.status = settled.interrupted ? RunStatus::interrupted : RunStatus::failed;
      out.failure = settled.failure;
      if (opt.interrupt) out.interrupt_signal = opt.interrupt->load();
    }
    y = settled.y;
    settle_json = std::move(settled.summary);
  }
  const auto wall_settled = std::chrono::steady_clock::now();
  invalidate_evaluation(d);  // d.occupant is set here outside evaluate_step
  d.occupant.q = y.head<kNq>();
  set_uniform_velocity(d.occupant, m.crash.initial_attitude * m.crash.initial_velocity);
  compute_kinematics(m.occupant, d.occupant);
  // The position found (paper Fig. 9 quantities): segment mass centres and pitch angles relative
  // to the aircraft at t = 0.
  json initial = json::object();
  for (int s = 0; s < kNumSegments; ++s) {
    const auto i = static_cast<std::size_t>(s);
    const Mat3 rel = m.crash.initial_attitude.transpose() * d.occupant.rotation[i];
    const EulerAngles e = euler_from_matrix(rel);
    initial[std::string(kSegmentLayout[i].name)] = {
        {"position_m", vec_json(m.crash.initial_attitude.transpose() * d.occupant.position[i])},
        {"pitch_deg", e.pitch * 180.0 / kPi + 0.0}};
  }
  const double settled_stroke = y(kSeatStateOffset);  // the absorber's stroke under the occupant's weight
  y = pack_state(d.occupant);
  y(kSeatStateOffset) = settled_stroke;
  if (m.has_restraint) {
    d.crash_active = false;  // the aircraft's t = 0 pose
    SimState scratch;
    evaluate_step(m, d, 0.0, y, scratch, EvaluationUse::forces_only);
    fit_belts(m, d);
  }

  // ---- the crash --------------------------------------------------------------------------
  const auto wall_fitted = std::chrono::steady_clock::now();
  d.crash_active = true;
  d.t_last_accept = 0.0;
  ChannelTable& table = out.channels;
  table.names = channel_names(m);
  const std::size_t n_rows = static_cast<std::size_t>(std::floor(m.sim.duration / m.sim.output_interval + 1e-9)) + 1;
  table.values.reserve(n_rows * table.names.size());
  ChannelSet injury_record;
  const std::size_t n_injury = static_cast<std::size_t>(std::floor(m.sim.duration / injury_record.dt_s + 1e-9)) + 1;
  prepare_injury_record(m, n_injury, injury_record);
  // The Recorder's SimData, built as d was (sizes and capacities: copy_committed_state allocates
  // nothing in the step loop).
  SimData out_d;
  out_d.contact = make_contact_state(m.contact);
  out_d.seat = make_seat_coupling_data(m);
  out_d.occupant = d.occupant;
  Recorder rec{m, d, out_d, opt, table, injury_record, n_rows, n_injury};
  rec.wall0 = wall0;
  rec.bounds = instability_bounds(m);
  // Dormand-Prince interpolates its stages' outputs, Adams-Moulton its accepted points'
  // (integrate/adams_moulton.hpp); fixed-step RK4 has no interpolant of them.
  rec.interpolate_samples = !opt.evaluate_injury_samples && (settings.method == IntegrationMethod::dormand_prince ||
                                                             settings.method == IntegrationMethod::adams_moulton);
  IntegrationResult result;
  if (out.status == RunStatus::completed) {
    rec.record_until(0.0, [&](double, SimState& yy) { yy = y; });
    CrashSystem sys{{m, d}};
    sys.enabled = rec.interpolate_samples;
    SimState y_end;
    result = integrate(sys, settings, 0.0, y, m.sim.duration, rec, y_end);
    if (rec.status != RunStatus::completed) {
      out.status = rec.status;
      out.failure = rec.message;
      out.interrupt_signal = rec.signal;
    } else if (result.status != IntegrationStatus::completed) {
      out.status = RunStatus::failed;
      out.failure = result.message + "; " + describe_stiffest_dof(m, d, result.t_reached, y_end);
    }
  }
  const double t_reached = table.rows() ? table.values[(table.rows() - 1) * table.names.size()] : 0.0;
  const auto wall_crash = std::chrono::steady_clock::now();

  // ---- summary.json ---------------------------------------------------------------------------
  json& s = out.summary;
  s["seatsim_version"] = kVersion;
  s["case"] = {{"name", m.name}, {"description", m.description}};
  s["status"] = to_string(out.status);
  if (out.status != RunStatus::completed) s["failure"] = out.failure;
  s["duration_s"] = t_reached;
  s["solver"] = {{"method", m.sim.integrator},
                 {"instruction_set", kInstructionSet},
                 {"steps", result.steps},
                 {"rhs_evaluations", result.rhs_evaluations},
                 {"rejected_steps", result.rejected_steps},
                 {"injury_samples", rec.interpolate_samples ? "stage_interpolated" : "evaluated"}};
  if (!settle_json.is_null()) s["settling"] = settle_json;
  s["initial_position"] = initial;
  s["crash"] = {{"pulse_shape", to_string(m.crash.pulse.shape)},
                {"pulse_peak_g", m.crash.pulse.peak / kStandardGravity},
                {"pulse_duration_s", m.crash.pulse.duration},
                {"pulse_velocity_change_m_s", pulse_velocity_change(m.crash.pulse)},
                {"initial_speed_m_s", m.crash.initial_velocity.norm()}};
  // Criteria and peaks come from the 20 kHz record up to where the run got.
  const std::size_t n_done = rec.next_sample;
  if (n_done > 8) {
    // The record as far as the run got (a copy only when it stopped early: ~0.9 MB otherwise).
    ChannelSet trimmed;
    const bool whole = n_done == n_injury;  // every recorded channel holds n_injury samples
    if (!whole) {
      trimmed = injury_record;
      for (auto& v : trimmed.values)
        if (!v.empty()) v.resize(n_done);
    }
    const ChannelSet& used = whole ? injury_record : trimmed;
    InjuryOptions io;
    io.si_until_s = m.si_until;
    // Head strikes: contact events of the head surface that begin with a normal approach speed of
    // at least 1 m/s (assumption: slower contacts, such as a head resting on the seat back, are
    // not impacts); HIC is also computed over their intervals.
    constexpr double kStrikeSpeed = 1.0;  // m/s
    for (const ContactEvent& e : d.contact.events)
      if (m.contact.surfaces[static_cast<std::size_t>(e.surface)].name == "head" && e.impact_velocity >= kStrikeSpeed)
        io.head_contact_intervals.emplace_back(e.start_time, std::isnan(e.end_time) ? t_reached : e.end_time);
    // Criteria first: their filtered channels serve the peaks below (summary key order unchanged).
    FilteredChannels injury_filtered;
    const InjuryResults ir = compute_injury(used, io, injury_filtered);
    const FilteredSource filtered{used, injury_filtered, ir};
    json peaks;
    peaks["head"] = peak_json(filtered, Channel::kHeadAx, Channel::kHeadAy, Channel::kHeadAz, kDefaultCfc[0], n_done);
    peaks["chest"] = peak_json(filtered, Channel::kChestAx, Channel::kChestAy, Channel::kChestAz, kDefaultCfc[1], n_done);
    peaks["pelvis"] = peak_json(filtered, Channel::kPelvisAx, Channel::kPelvisAy, Channel::kPelvisAz, kDefaultCfc[2], n_done);
    peaks["cfc"] = {{"head", kDefaultCfc[0]}, {"chest", kDefaultCfc[1]}, {"pelvis", kDefaultCfc[2]},
                    {"note", "SAE J211-1 filtered, segment axes, SAE J211 signs, accelerometer reading (gravity included)"}};
    s["peaks"] = peaks;
    // summary.json `injury` holds plain numbers (criteria and their times); the rest of the
    // injury module's report (case names, Brinkley detail, what could not be computed) goes to
    // `injury_details`.
    json inj = json::object(), details = json::object();
    const nlohmann::json all = to_json(ir);
    for (auto it = all.cbegin(); it != all.cend(); ++it) (it->is_number() ? inj : details)[it.key()] = *it;
    s["injury"] = inj;
    s["injury_details"] = details;
    if (m.has_restraint) {
      json pt;
      auto peak_of = [&](Channel c) {
        double p = 0;
        for (double v : filtered(c, kDefaultCfc[6])) p = std::max(p, v);
        return p;
      };
      pt["lap_left"] = peak_of(Channel::kLapLeftTension);
      pt["lap_right"] = peak_of(Channel::kLapRightTension);
      if (used.has(Channel::kShoulderTension)) pt["shoulder"] = peak_of(Channel::kShoulderTension);
      if (used.has(Channel::kShoulderLeftTension)) {
        pt["shoulder_left"] = peak_of(Channel::kShoulderLeftTension);
        pt["shoulder_right"] = peak_of(Channel::kShoulderRightTension);
      }
      s["restraint"] = {{"peak_tension_N", pt}, {"cfc", kDefaultCfc[6]},
                        {"submarining", d.restraint.submarining.occurred},
                        {"lap_belt_on_pelvis", !d.restraint.submarining.occurred}};
      if (d.restraint.submarining.occurred) s["restraint"]["submarining_time_s"] = d.restraint.submarining.time;
    }
  }
  json contacts = json::array();
  for (const ContactEvent& e : d.contact.events) {
    contacts.push_back({{"surface", m.contact.surfaces[static_cast<std::size_t>(e.surface)].name},
                        {"plane", m.contact.planes[static_cast<std::size_t>(e.plane)].name},
                        {"t_first_s", e.start_time},
                        {"t_end_s", std::isnan(e.end_time) ? json(nullptr) : json(e.end_time)},
                        {"normal_velocity_m_s", e.impact_velocity},
                        {"peak_force_N", e.peak_force},
                        {"point_m", vec_json(e.impact_point)}});
  }
  s["contacts"] = contacts;
  if (m.seat_structure.finite_element || m.seat_structure.absorber.present) s["seat"] = seat_summary(m, d);
  json warnings = json::array();
  if (d.contact.dropped_events) warnings.push_back(fmt::format("{} contact events not stored", d.contact.dropped_events));
  for (std::size_t k = 0; k < m.contact.pairs.size(); ++k)  // an airbag deployed into the occupant
    if (d.contact.deployed_behind[k])
      warnings.push_back(fmt::format("the {} was past the face of airbag '{}' when it deployed: no bag force on it",
                                     m.contact.surfaces[static_cast<std::size_t>(m.contact.pairs[k].surface)].name,
                                     m.contact.planes[static_cast<std::size_t>(m.contact.pairs[k].plane)].name));
  if (d.seat.collapsed) warnings.push_back(fmt::format("the seat structure collapsed at t = {} s (summary seat)", d.seat.collapse_time));
  s["warnings"] = warnings;
  // The case's regulation, checked as `seatsim check` does (certification_limits).
  if (m.rule != "none" && s.contains("injury")) s["checks"] = {{m.rule, to_json(check_certification(s, m.rule))}};
  s["assumptions"] = assumptions_json(m);
  out.model = model_json(m);
  const auto seconds = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
  const auto wall_end = std::chrono::steady_clock::now();
  // Phases of run_simulation (writing the files comes after and is not included).
  out.timing = {{"wall_s", seconds(wall0, wall_end)},
                {"settle_s", seconds(wall0, wall_settled)},
                {"belt_fit_s", seconds(wall_settled, wall_fitted)},
                {"crash_s", seconds(wall_fitted, wall_crash)},
                {"summary_s", seconds(wall_crash, wall_end)}};
  return out;
}

nlohmann::ordered_json find_initial_position(const Model& model) {
  Model m = model;
  m.sim.duration = m.sim.output_interval;
  const RunOutput out = run_simulation(m);
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const char* k : {"settling", "initial_position", "failure"})
    if (out.summary.contains(k)) j[k] = out.summary[k];
  return j;
}

void write_outputs(const RunOutput& out, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const std::string model = out.model.dump(2) + "\n";
  const std::string summary = out.summary.dump(2) + "\n";
  // Atomic but not fsync'd (io/atomic_file.hpp): a run can be made again; the sweep's journal is
  // what must survive a crash, and it keeps its fsync.
  constexpr FileSync sync = FileSync::page_cache;
  // Streamed in pieces: the ~2 MB of text is never held whole (its pages cost more than its digits).
  write_file_atomic_pieces(dir / "channels.csv", [&](const PieceSink& sink) { write_csv_pieces(out.channels, sink); }, sync);
  write_file_atomic(dir / "model.json", model, sync);
  write_file_atomic(dir / "timing.json", out.timing.dump(2) + "\n", sync);
  write_file_atomic(dir / "summary.json", summary, sync);
  // report.html is drawn from what the three files hold, as `seatsim report DIR` draws it (the
  // same page, byte for byte), but from memory: reading channels.csv back cost more than writing
  // it; and from the objects themselves, not the text read back (write_run_report). A run that
  // failed before its first row (while settling) has nothing to draw.
  if (out.channels.rows() > 0) write_run_report(dir, out.channels, out.summary, summary, out.model, model, sync);
  else std::filesystem::remove(dir / "report.html");  // never a previous run's report beside this summary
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
  const double lbf = 4.4482216152605;
  if (s.contains("peaks")) {
    r += "  peaks (J211-filtered, g):      x       y       z   resultant\n";
    for (const char* seg : {"head", "chest", "pelvis"}) {
      const auto& p = s["peaks"][seg];
      r += fmt::format("    {:<8} {:>20.2f} {:>7.2f} {:>7.2f} {:>9.2f}\n", seg, p.value("x_g", 0.0), p.value("y_g", 0.0),
                       p.value("z_g", 0.0), p.value("resultant_g", 0.0));
    }
  }
  if (s.contains("restraint"))
    for (const auto& [k, v] : s["restraint"]["peak_tension_N"].items())
      r += fmt::format("  peak {} tension {:.0f} {}\n", k, english ? v.get<double>() / lbf : v.get<double>(), english ? "lbf" : "N");
  if (s.contains("injury")) {
    const auto& j = s["injury"];
    auto num = [&](const char* k) { return j.contains(k) && j[k].is_number() ? fmt::format("{:.1f}", j[k].get<double>()) : std::string("-"); };
    r += fmt::format("  HIC {} (HIC15 {}, HIC36 {}), SI head {}, SI chest {}, DRI {}\n", num("hic"), num("hic15"), num("hic36"),
                     num("si_head"), num("si_chest"), num("dri"));
    if (j.contains("lumbar_compression_N") && j["lumbar_compression_N"].is_number()) {
      const double l = j["lumbar_compression_N"].get<double>();
      r += fmt::format("  lumbar compression {:.0f} {}\n", english ? l / lbf : l, english ? "lbf" : "N");
    }
  }
  if (s.contains("checks"))
    for (const auto& [rule, c] : s["checks"].items())
      r += fmt::format("  {}: {}\n", rule, c.value("overall", std::string("?")));
  if (s.contains("warnings"))
    for (const auto& w : s["warnings"]) r += fmt::format("  warning: {}\n", w.get<std::string>());
  if (out.timing.contains("wall_s")) r += fmt::format("  wall time {:.3f} s\n", out.timing["wall_s"].get<double>());
  return r;
}

}  // namespace seatsim
