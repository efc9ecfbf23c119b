#include "sim/settle.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "integrate/integrate.hpp"
#include "sim/instability.hpp"
#include "sim/run.hpp"
#include "sim/step.hpp"

namespace seatsim {

namespace {

// Stops the settle on an interrupt, or once it has used more evaluations than `budget_end`.
struct SettleObserver {
  const std::atomic<int>* interrupt;
  const SimData& d;
  long budget_end = std::numeric_limits<long>::max();
  bool over_budget = false;
  template <class View>
  bool on_step(const View&) {
    if (d.evaluations > budget_end) {
      over_budget = true;
      return false;
    }
    return !(interrupt && interrupt->load() != 0);
  }
};

}  // namespace

IntegratorSettings settle_settings(const Model& m) {
  IntegratorSettings s = integrator_settings(m);
  // Only the settle's end state is kept: the equilibrium its drag brings the occupant to. Its
  // stiffest modes are real (joint damping and the slope of the joint friction's tanh at rest:
  // up to ~6e3 1/s on cami-sled, its oscillatory ones below 130 1/s), which held Dormand-Prince at
  // h ~ 0.5 ms for the whole 0.2 s (2587 calls, 14 % of the run). RKC's stability interval grows
  // with its stage count, so the step follows accuracy; and since the path is not an output, the
  // tolerances are 300x the crash's: every summary peak of the example cases moves by < 1 % (2 %
  // for fe-seat-example's lateral Brinkley DR; the chaotic left-femur dips aside), cami-sled
  // settles in 348 calls (docs/integrators.md). 1000x left the test seat's 12 kg stroking pan
  // vibrating on its absorber's onset at 0.53 % of its load after t = 0 (0.06 % at 300x).
  constexpr double kSettleToleranceFactor = 300.0;
  constexpr double kSettleMaxStep = 0.02;  // s: 10 steps at least over the default 0.2 s settle
  s.method = IntegrationMethod::chebyshev_rkc;
  s.h_max = std::max(s.h_max, kSettleMaxStep);
  s.rtol *= kSettleToleranceFactor;
  s.atol *= kSettleToleranceFactor;
  for (double& a : s.atol_components) a *= kSettleToleranceFactor;
  for (double& r : s.rtol_components) r *= kSettleToleranceFactor;
  return s;
}

long settle_evaluation_budget(const Model& m) {
  // Dormand-Prince's 6 calls per step at h_max over the settle, and a margin for its start.
  return 6 * static_cast<long>(std::ceil(m.settle_time / integrator_settings(m).h_max)) + 100;
}

SettleOutcome settle_occupant(const Model& m, SimData& d, const SimState& y0, const std::atomic<int>* interrupt) {
  SettleOutcome o;
  d.crash_active = false;
  d.t_last_accept = -m.settle_time;
  SimSystem sys{m, d};
  SimState y_end;
  // RKC first, with a budget of what Dormand-Prince would spend at h_max throughout. RKC is
  // for stiff modes that are real; a stiff oscillatory one (a light mass on a stiff spring:
  // the test seat with a 12 kg stroking pan on its absorber's elastic onset) holds it at
  // small steps. Over budget, or failed, the settle starts again from the same state with the
  // crash's integrator and tolerances, as it was integrated before RKC.
  const long budget = settle_evaluation_budget(m);
  const SimData d_start = d;
  SettleObserver so{interrupt, d, d.evaluations + budget};
  IntegratorSettings ss = settle_settings(m);
  IntegrationResult r = integrate(sys, ss, -m.settle_time, y0, 0.0, so, y_end);
  const bool interrupted = interrupt && interrupt->load() != 0;
  long rkc_evaluations = 0;
  std::string rkc_outcome;
  if (!interrupted && r.status != IntegrationStatus::completed) {
    rkc_evaluations = d.evaluations - d_start.evaluations;
    rkc_outcome = so.over_budget ? fmt::format("over its budget of {} evaluations at t = {:.6g} s", budget, r.t_reached)
                                 : r.message;
    d = d_start;
    d.evaluations += rkc_evaluations;  // spent, if abandoned
    so.budget_end = std::numeric_limits<long>::max();
    so.over_budget = false;
    ss = integrator_settings(m);
    r = integrate(sys, ss, -m.settle_time, y0, 0.0, so, y_end);
  }
  o.summary = {{"time_s", m.settle_time},
               {"method", to_string(ss.method)},
               {"steps", r.steps},
               {"rejected_steps", r.rejected_steps},
               {"rhs_evaluations", r.rhs_evaluations},
               {"status", r.message}};
  if (rkc_evaluations > 0) {
    o.summary["abandoned_chebyshev_rkc_evaluations"] = rkc_evaluations;
    o.summary["abandoned_chebyshev_rkc_status"] = rkc_outcome;
  }
  if (r.status != IntegrationStatus::completed) {
    o.completed = false;
    o.interrupted = r.status == IntegrationStatus::stopped;
    o.failure = "while settling the occupant into the seat: " + r.message;
    if (!o.interrupted) o.failure += "; " + describe_stiffest_dof(m, d, r.t_reached, y_end);
  }
  o.y = y_end;
  o.summary["residual_speed_m_s"] = o.y.segment<kNv>(kNq).head<3>().norm();
  return o;
}

}  // namespace seatsim
