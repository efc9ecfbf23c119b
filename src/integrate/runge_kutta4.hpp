#pragma once
// Classical fourth-order Runge-Kutta step (Kutta 1901; Hairer, Norsett & Wanner I, Table 1.2
// of Sec. II.1): the paper's starter for the Adams-Moulton method, usable alone. Error control
// by step doubling: one step of h against two of h/2; by Richardson extrapolation the error of
// the two half steps is (y_half - y_full) / (2^4 - 1) (Hairer I, Sec. II.4, Eq. (4.4)).
// A passing step's end state is projected (System::project) before f is evaluated there, as in
// the other methods (kProjectsEndState; adams_moulton.hpp).
#include <cmath>

#include "integrate/counted_derivative.hpp"
#include "integrate/error_norm.hpp"
#include "integrate/hermite_interpolation.hpp"
#include "integrate/integrator_settings.hpp"

namespace seatsim {

// One RK4 step from (t, y) with k1 = f(t, y) given; writes y_out (must not alias y).
// Three derivative calls. k2, k3, k4, y_stage are work buffers.
template <class Rhs, class State>
void runge_kutta4_step(Rhs& rhs, double t, const State& y, const State& k1, double h, State& k2,
                       State& k3, State& k4, State& y_stage, State& y_out) {
  y_stage = y + (0.5 * h) * k1;
  rhs(t + 0.5 * h, y_stage, k2);
  y_stage = y + (0.5 * h) * k2;
  rhs(t + 0.5 * h, y_stage, k3);
  y_stage = y + h * k3;
  rhs(t + h, y_stage, k4);
  y_out = y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

template <OdeSystem System>
class RungeKutta4Stepper {
 public:
  using State = StateOf<System>;
  static constexpr bool kProjectsEndState = true;  // integrate.hpp: no project() after the step

  RungeKutta4Stepper(const IntegratorSettings& s, Eigen::Index n)
      : fixed_(s.fixed_step), norm_(s, n), k2_(State::Zero(n)), k3_(State::Zero(n)),
        k4_(State::Zero(n)), stage_(State::Zero(n)), y_full_(State::Zero(n)),
        y_mid_(State::Zero(n)), f_mid_(State::Zero(n)), y_new_(State::Zero(n)),
        f_new_(State::Zero(n)), error_(State::Zero(n)), dense_(n) {}

  // Fixed step: one RK4 step (4 calls incl. f at the end). Otherwise step doubling (7 calls
  // for the error estimate, 4 more when the step passes). f_new() is filled only for a step
  // that will be accepted.
  StepTrial attempt(CountedDerivative<System>& rhs, double t, const State& y, const State& f,
                    double h) {
    StepTrial trial;
    if (fixed_) {
      runge_kutta4_step(rhs, t, y, f, h, k2_, k3_, k4_, stage_, y_new_);
    } else {
      runge_kutta4_step(rhs, t, y, f, h, k2_, k3_, k4_, stage_, y_full_);
      runge_kutta4_step(rhs, t, y, f, 0.5 * h, k2_, k3_, k4_, stage_, y_mid_);
      rhs(t + 0.5 * h, y_mid_, f_mid_);
      runge_kutta4_step(rhs, t + 0.5 * h, y_mid_, f_mid_, 0.5 * h, k2_, k3_, k4_, stage_, y_new_);
      error_ = (y_new_ - y_full_) / 15.0;
      trial.error = norm_(error_, y, y_new_);
    }
    trial.finite = std::isfinite(trial.error) && y_new_.allFinite();
    if (trial.finite && (fixed_ || trial.error <= 1.0)) {
      rhs.system.project(y_new_);
      rhs(t + h, y_new_, f_new_);
      trial.finite = f_new_.allFinite();
    }
    return trial;
  }

  const State& y_new() const { return y_new_; }
  const State& f_new() const { return f_new_; }

  void prepare_dense(double t, double h, const State& y, const State& f) {
    dense_.set(t, h, y, f, y_new_, f_new_);
  }
  void interpolate(double t, State& out) const { dense_.evaluate(t, out); }
  // One-step method: no history to start or to update.
  void restart(double /*t*/, const State& /*f*/) {}
  void push(double /*t*/, const State& /*f*/, bool /*discontinuous*/) {}

  // Local error O(h^5): exponent 1/5; growth at most x2, cut at most x0.2 per step.
  double propose(double h, double error, bool accepted) {
    if (fixed_) return h;
    return h * elementary_step_factor(error, 0.2, 0.2, accepted ? 2.0 : 1.0);
  }

 private:
  bool fixed_;
  ErrorNorm<State> norm_;
  State k2_, k3_, k4_, stage_, y_full_, y_mid_, f_mid_, y_new_, f_new_, error_;
  HermiteInterpolant<State> dense_;
};

}  // namespace seatsim
