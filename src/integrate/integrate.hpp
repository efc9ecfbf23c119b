#pragma once
// The time-integration driver: advances an OdeSystem from t0 to t_end with the method the case
// chooses, calling project() and accept() once per accepted step and the observer after them
// (and, if it has before_accept(), also between project() and accept()). A stepper with
// kProjectsEndState (Dormand-Prince, Adams-Moulton, RK4) projects the trial's end state itself,
// before its last derivative evaluation there; the driver then leaves y as the stepper gave it.
// No heap allocation after the buffers are sized at the start (fixed-size Eigen states when
// System::kSize is fixed); no exceptions or printing inside the step loop. Deterministic: the
// result depends only on the inputs.
//
// Step logic shared by the methods (docs/integrators.md):
//  - h is kept in [h_min, h_max]; the step that would pass t_end (or come within 1 % of it)
//    lands on it exactly, and no step shorter than h_min is left before t_end.
//  - error <= 1 (weighted RMS, error_norm.hpp) accepts; otherwise the method's controller
//    shrinks h. A rejection at h = h_min ends the run with step_underflow.
//  - a NaN/Inf state or derivative retries with h / 4, at most kNonfiniteRetries times in a row,
//    then ends the run with nonfinite.
#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdio>
#include <string>
#include <type_traits>

#include "integrate/adams_moulton.hpp"
#include "integrate/chebyshev_rkc.hpp"
#include "integrate/counted_derivative.hpp"
#include "integrate/dormand_prince.hpp"
#include "integrate/integrator_settings.hpp"
#include "integrate/ode_system.hpp"
#include "integrate/runge_kutta4.hpp"
#include "integrate/state_blocks.hpp"
#include "integrate/step_view.hpp"

namespace seatsim {

// Observer contract: bool on_step(const StepView<State, Outputs>&) (Outputs: the system's stage
// outputs, ode_system.hpp, else NoOutputs); false stops the run (status stopped).
template <class O, class State, class Outputs = NoOutputs>
concept StepObserver = requires(O& o, const StepView<State, Outputs>& v) {
  { o.on_step(v) } -> std::convertible_to<bool>;
};

// Optional: void before_accept(const StepView<State, Outputs>&), called after project() and before
// accept() with the same view (y() projected, dydt() the step's own end derivative). An observer
// that evaluates the system inside the step (dense output samples) must do it here: accept()
// commits history (hysteresis, belt positions) at t(), and an evaluation at an earlier time with
// that later history is not the function the step integrated (docs/integrators.md, Observer).
template <class O, class View>
concept ObservesBeforeAccept = requires(O& o, const View& v) { o.before_accept(v); };

// An observer that watches nothing.
struct NullObserver {
  template <class View>
  bool on_step(const View&) { return true; }
};

namespace detail {

// True for a stepper that interpolates the system's stage outputs (Dormand-Prince with a system
// that has them: ode_system.hpp).
template <class Stepper, class System>
constexpr bool interpolates_outputs() {
  if constexpr (requires { Stepper::kStageOutputs; }) {
    return Stepper::kStageOutputs && HasStageOutputs<System>;
  } else {
    return false;
  }
}

// True for a stepper whose y_new() is already projected (and f_new() evaluated there).
template <class Stepper>
constexpr bool projects_end_state() {
  if constexpr (requires { Stepper::kProjectsEndState; }) {
    return Stepper::kProjectsEndState;
  } else {
    return false;
  }
}

inline constexpr int kNonfiniteRetries = 2;  // brief: "after trying a smaller step once or twice"
inline constexpr double kNonfiniteShrink = 0.25;

// accept() may return an AcceptEffect, or bool ("f changed discontinuously here"); a void
// accept() never changes f.
template <class System>
AcceptEffect call_accept(System& system, double t, const StateOf<System>& y) {
  using R = decltype(system.accept(t, y));
  if constexpr (std::is_same_v<R, AcceptEffect>) {
    return system.accept(t, y);
  } else if constexpr (std::is_same_v<R, bool>) {
    return system.accept(t, y) ? AcceptEffect::discontinuous : AcceptEffect::none;
  } else {
    system.accept(t, y);
    return AcceptEffect::none;
  }
}

inline std::string describe(const IntegrationResult& r) {
  char buf[160];
  switch (r.status) {
    case IntegrationStatus::completed:
      std::snprintf(buf, sizeof buf, "completed at t = %.9g s", r.t_reached);
      break;
    case IntegrationStatus::step_underflow:
      std::snprintf(buf, sizeof buf,
                    "step underflow at t = %.9g s: the error test needs a step below h_min",
                    r.t_reached);
      break;
    case IntegrationStatus::nonfinite:
      std::snprintf(buf, sizeof buf,
                    "non-finite state or derivative after t = %.9g s, smaller steps did not help",
                    r.t_reached);
      break;
    case IntegrationStatus::stopped:
      std::snprintf(buf, sizeof buf, "stopped by the observer at t = %.9g s", r.t_reached);
      break;
  }
  return buf;
}

template <class Stepper, OdeSystem System, class Observer>
IntegrationResult run(System& system, const IntegratorSettings& s, double t0,
                      const StateOf<System>& y0, double t_end, Observer& observer,
                      StateOf<System>& y) {
  using State = StateOf<System>;
  using Outputs = OutputsOf<System>;
  using View = StepView<State, Outputs>;
  constexpr bool kOutputs = interpolates_outputs<Stepper, System>();
  const Eigen::Index n = state_size(system);
  Stepper stepper(s, n);
  CountedDerivative<System> rhs{system};
  State f = State::Zero(n);
  IntegrationResult result;
  result.t_reached = t0;

  double t = t0;
  y = y0;
  rhs(t, y, f);
  if constexpr (kOutputs) stepper.capture_start_outputs(system);
  bool finite_start = all_finite(y) && all_finite(f);
  stepper.restart(t, f);

  const auto interpolate_fn = [](const void* context, double time, State& out) {
    static_cast<const Stepper*>(context)->interpolate(time, out);
  };
  typename View::InterpolateOutputsFn outputs_fn = nullptr;
  const Outputs* end_outputs = nullptr;
  if constexpr (kOutputs) {
    outputs_fn = [](const void* context, double time, Outputs& out) {
      static_cast<const Stepper*>(context)->interpolate_outputs(time, out);
    };
    end_outputs = &stepper.end_outputs();
  }

  double h = s.h_initial;
  bool last_rejected = false;
  int nonfinite_in_row = 0;
  result.status = IntegrationStatus::completed;
  while (finite_start && t < t_end) {
    // Land on t_end exactly: a step within 1 % of the rest is stretched to it (Hairer's
    // dopri5.f does the same, so round-off in t never leaves a sliver step); a rest that would
    // leave less than h_min after this step is halved instead.
    const double remaining = t_end - t;
    double h_try = std::min(h, s.h_max);
    bool last = false;
    if (remaining <= 1.01 * h_try) {
      h_try = remaining;
      last = true;
    } else if (remaining - h_try < s.h_min) {
      h_try = 0.5 * remaining;
    }

    const StepTrial trial = stepper.attempt(rhs, t, y, f, h_try);
    if (!trial.finite) {
      ++result.rejected_steps;
      if (++nonfinite_in_row > kNonfiniteRetries || h_try * kNonfiniteShrink < s.h_min) {
        result.status = IntegrationStatus::nonfinite;
        break;
      }
      stepper.restart(t, f);
      h = h_try * kNonfiniteShrink;
      last_rejected = true;
      continue;
    }
    if (!s.fixed_step && trial.error > 1.0) {
      ++result.rejected_steps;
      if (h_try <= s.h_min) {
        result.status = IntegrationStatus::step_underflow;
        break;
      }
      h = std::max(stepper.propose(h_try, trial.error, false), s.h_min);
      last_rejected = true;
      continue;
    }

    // Accepted: dense output from the step as computed, then project, commit, observe.
    nonfinite_in_row = 0;
    stepper.prepare_dense(t, h_try, y, f);
    const double t_prev = t;
    t = last ? t_end : t + h_try;
    for_state_blocks<State>([&](auto b) {  // whole packets (state_blocks.hpp)
      b(y) = b(stepper.y_new());
      b(f) = b(stepper.f_new());
    });
    if constexpr (!projects_end_state<Stepper>()) system.project(y);
    if constexpr (ObservesBeforeAccept<Observer, View>) {
      const View before(t_prev, t, y, f, &stepper, interpolate_fn, end_outputs, outputs_fn);
      observer.before_accept(before);
    }
    const AcceptEffect effect = call_accept(system, t, y);
    const bool discontinuous = effect == AcceptEffect::discontinuous;
    if (effect != AcceptEffect::none) {
      rhs(t, y, f);  // the next step starts from the committed f
      if constexpr (kOutputs) stepper.capture_start_outputs(system);
    } else if constexpr (kOutputs) {
      stepper.carry_outputs();
    }
    stepper.push(t, f, discontinuous);

    ++result.steps;
    result.t_reached = t;
    result.h_last = h_try;
    result.h_min_used = result.steps == 1 ? h_try : std::min(result.h_min_used, h_try);

    double h_next = stepper.propose(h_try, trial.error, true);
    if (last_rejected) h_next = std::min(h_next, h_try);  // Hairer: no growth right after a rejection
    h = std::clamp(h_next, s.h_min, s.h_max);
    last_rejected = false;

    const View view(t_prev, t, y, f, &stepper, interpolate_fn, end_outputs, outputs_fn);
    if (!observer.on_step(view)) {
      if (t < t_end) result.status = IntegrationStatus::stopped;
      break;
    }
    if (!all_finite(f)) {  // a discontinuous accept() can make f non-finite at the new point
      result.status = IntegrationStatus::nonfinite;
      break;
    }
  }
  if (!finite_start) result.status = IntegrationStatus::nonfinite;
  result.rhs_evaluations = rhs.calls;
  result.message = describe(result);
  return result;
}

}  // namespace detail

// Advances `system` from (t0, y0) to t_end (s); y_end receives the last accepted state.
// check_settings() runs first (throws std::invalid_argument before any step).
template <OdeSystem System, class Observer>
  requires StepObserver<Observer, StateOf<System>, OutputsOf<System>>
IntegrationResult integrate(System& system, const IntegratorSettings& settings, double t0,
                            const StateOf<System>& y0, double t_end, Observer& observer,
                            StateOf<System>& y_end) {
  check_settings(settings, static_cast<long>(state_size(system)));
  switch (settings.method) {
    case IntegrationMethod::adams_moulton:
      return detail::run<AdamsMoultonStepper<System>>(system, settings, t0, y0, t_end, observer, y_end);
    case IntegrationMethod::dormand_prince:
      return detail::run<DormandPrinceStepper<System>>(system, settings, t0, y0, t_end, observer, y_end);
    case IntegrationMethod::runge_kutta4:
      return detail::run<RungeKutta4Stepper<System>>(system, settings, t0, y0, t_end, observer, y_end);
    case IntegrationMethod::chebyshev_rkc:
      return detail::run<ChebyshevRkcStepper<System>>(system, settings, t0, y0, t_end, observer, y_end);
  }
  return {};
}

// As above when only the observer needs the states.
template <OdeSystem System, class Observer>
  requires StepObserver<Observer, StateOf<System>, OutputsOf<System>>
IntegrationResult integrate(System& system, const IntegratorSettings& settings, double t0,
                            const StateOf<System>& y0, double t_end, Observer& observer) {
  StateOf<System> y_end = y0;
  return integrate(system, settings, t0, y0, t_end, observer, y_end);
}

}  // namespace seatsim
