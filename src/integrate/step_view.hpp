#pragma once
// What an observer sees after each accepted step: the step's ends and an interpolant valid
// inside it (the method's dense output), so outputs can be sampled at fixed intervals (print
// interval, 20 kHz injury record) without constraining the steps.
#include <Eigen/Core>

#include "integrate/ode_system.hpp"

namespace seatsim {

template <class State, class Outputs = NoOutputs>
class StepView {
 public:
  using InterpolateFn = void (*)(const void* context, double t, State& out);
  using InterpolateOutputsFn = void (*)(const void* context, double t, Outputs& out);

  StepView(double t_prev, double t, const State& y, const State& dydt, const void* context,
           InterpolateFn fn, const Outputs* end_outputs = nullptr,
           InterpolateOutputsFn outputs_fn = nullptr)
      : t_prev_(t_prev), t_(t), y_(&y), dydt_(&dydt), context_(context), fn_(fn),
        end_outputs_(end_outputs), outputs_fn_(outputs_fn) {}

  double t_prev() const { return t_prev_; }  // start of the accepted step, s
  double t() const { return t_; }            // end of the accepted step, s
  double h() const { return t_ - t_prev_; }  // step length, s
  const State& y() const { return *y_; }     // state at t(), after project() and accept()
  const State& dydt() const { return *dydt_; }  // derivative the next step starts from

  // State at time t_prev() <= time <= t() (outside: polynomial extrapolation, avoid). At
  // time == t() returns y() exactly (the projected state); inside, the method's interpolant.
  // Dormand-Prince's, Adams-Moulton's and RK4's end at the projected state itself; Chebyshev
  // RKC's carries the unprojected end value (differs from y() by the projection, ~ tolerance).
  void interpolate(double time, State& out) const {
    if (time == t_) {
      out = *y_;
    } else {
      fn_(context_, time, out);
    }
  }

  // True when the method interpolates the system's stage outputs (ode_system.hpp): then
  // interpolate_outputs gives them at t_prev() < time <= t() (at t(), the outputs of the end
  // state's own evaluation, before accept()).
  bool interpolates_outputs() const { return outputs_fn_ != nullptr; }
  void interpolate_outputs(double time, Outputs& out) const {
    if (time == t_) {
      out = *end_outputs_;
    } else {
      outputs_fn_(context_, time, out);
    }
  }

 private:
  double t_prev_;
  double t_;
  const State* y_;
  const State* dydt_;
  const void* context_;
  InterpolateFn fn_;
  const Outputs* end_outputs_;
  InterpolateOutputsFn outputs_fn_;
};

}  // namespace seatsim
