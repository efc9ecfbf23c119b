#pragma once
// Adams-Bashforth-Moulton predictor-corrector of order 4 in PECE mode, variable-coefficient form,
// started by classical RK4: the paper's "Solution Procedure". Hairer, Norsett & Wanner I,
// Sec. III.1 (Adams methods), III.5 (variable step size), III.7 (Milne's device).
//
// With the last four accepted points t_n, t_{n-1}, t_{n-2}, t_{n-3} (any spacing) and h:
//   P: y^p = y_n + int_{t_n}^{t_n+h} p(t) dt,  p = cubic through f at t_n .. t_{n-3}  (AB4)
//   E: f^p = f(t_n + h, y^p)
//   C: y^c = y_n + int_{t_n}^{t_n+h} q(t) dt,  q = cubic through f^p and f at t_n .. t_{n-2} (AM4)
//   E: f_{n+1} = f(t_n + h, y^c)  (only when the step passes)
// The integrals of the Lagrange basis polynomials are taken by 3-point Gauss-Legendre
// quadrature, exact for these cubics, so the weights follow any step sequence: no restart is
// needed when h changes. With constant h they reduce to (55, -59, 37, -9)/24 and (9, 19, -5, 1)/24.
// Error (Milne's device): both formulas have local error C y^(5)/4! with
//   C_p = int prod_{j=0..3} (t - t_{n-j}) dt,  C_c = int (t - t_{n+1}) prod_{j=0..2} (t - t_{n-j}) dt,
// so the corrector's error is  C_c / (C_p - C_c) * (y^c - y^p)  (-19/270 (y^c - y^p) at constant h).
// No local extrapolation: y^c is kept (classical ABM4).
#include <algorithm>
#include <array>
#include <cmath>

#include "integrate/counted_derivative.hpp"
#include "integrate/error_norm.hpp"
#include "integrate/hermite_interpolation.hpp"
#include "integrate/integrator_settings.hpp"
#include "integrate/runge_kutta4.hpp"

namespace seatsim {

// Integration weights w_j = int_0^h L_j(s) ds of the Lagrange basis on nodes s_0..s_3
// (times relative to t_n, s); 3-point Gauss-Legendre on [0, h] (exact to degree 5).
// error_constant = int_0^h prod_j (s - s_j) ds, s^5 scale.
struct AdamsWeights {
  std::array<double, 4> w{};
  double error_constant = 0.0;
};

inline AdamsWeights compute_adams_weights(const std::array<double, 4>& nodes, double h) {
  // Gauss-Legendre 3 points on [0, 1]: 1/2 -+ sqrt(15)/10, weights 5/18, 8/18, 5/18.
  constexpr double kX[3] = {0.5 - 0.3872983346207416885, 0.5, 0.5 + 0.3872983346207416885};
  constexpr double kW[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  AdamsWeights out;
  for (int g = 0; g < 3; ++g) {
    const double s = kX[g] * h;
    double omega = 1.0;
    for (int j = 0; j < 4; ++j) omega *= (s - nodes[j]);
    out.error_constant += kW[g] * h * omega;
    for (int j = 0; j < 4; ++j) {
      double l = 1.0;
      for (int m = 0; m < 4; ++m) {
        if (m != j) l *= (s - nodes[m]) / (nodes[j] - nodes[m]);
      }
      out.w[j] += kW[g] * h * l;
    }
  }
  return out;
}

template <OdeSystem System>
class AdamsMoultonStepper {
 public:
  using State = StateOf<System>;
  static constexpr int kHistory = 4;  // f values an order-4 Adams pair needs

  AdamsMoultonStepper(const IntegratorSettings& s, Eigen::Index n)
      : fixed_(s.fixed_step), norm_(s, n), starter_(s, n), y_pred_(State::Zero(n)),
        f_pred_(State::Zero(n)), y_new_(State::Zero(n)), f_new_(State::Zero(n)),
        error_(State::Zero(n)), dense_(n) {
    for (auto& f : f_hist_) f = State::Zero(n);
  }

  // Start (or restart) the history at the point the driver holds.
  void restart(double t, const State& f) {
    count_ = 0;
    push_point(t, f);
  }

  // RK4 while fewer than 4 points are known, then P-E-C(-E): 1 call, 2 when the step passes.
  StepTrial attempt(CountedDerivative<System>& rhs, double t, const State& y, const State& f,
                    double h) {
    starting_ = count_ < kHistory;
    if (starting_) return starter_.attempt(rhs, t, y, f, h);

    std::array<double, 4> nodes;
    for (int j = 0; j < 4; ++j) nodes[j] = t_hist(j) - t;  // nodes[0] = 0
    const AdamsWeights p = compute_adams_weights(nodes, h);
    y_pred_ = y + p.w[0] * f_hist(0) + p.w[1] * f_hist(1) + p.w[2] * f_hist(2) + p.w[3] * f_hist(3);
    rhs(t + h, y_pred_, f_pred_);

    const std::array<double, 4> cnodes = {h, nodes[0], nodes[1], nodes[2]};
    const AdamsWeights c = compute_adams_weights(cnodes, h);
    y_new_ = y + c.w[0] * f_pred_ + c.w[1] * f_hist(0) + c.w[2] * f_hist(1) + c.w[3] * f_hist(2);

    const double milne = c.error_constant / (p.error_constant - c.error_constant);
    error_ = milne * (y_new_ - y_pred_);
    StepTrial trial;
    const double error = norm_(error_, y, y_new_);
    trial.error = fixed_ ? 0.0 : error;
    trial.finite = std::isfinite(error) && y_new_.allFinite() && f_pred_.allFinite();
    if (trial.finite && (fixed_ || trial.error <= 1.0)) {
      rhs(t + h, y_new_, f_new_);
      trial.finite = f_new_.allFinite();
    }
    return trial;
  }

  const State& y_new() const { return starting_ ? starter_.y_new() : y_new_; }
  const State& f_new() const { return starting_ ? starter_.f_new() : f_new_; }

  void prepare_dense(double t, double h, const State& y, const State& f) {
    dense_.set(t, h, y, f, y_new(), f_new());
  }
  void interpolate(double t, State& out) const { dense_.evaluate(t, out); }

  // After project() and accept(): the accepted point enters the history; a discontinuity in f
  // (accept() returned true) starts a new history there.
  void push(double t, const State& f, bool discontinuous) {
    rejections_in_row_ = 0;
    if (discontinuous) count_ = 0;
    push_point(t, f);
  }

  // Local error O(h^5). Two rejections in a row usually mean the history straddles a sudden
  // change of f (contact onset); a restart by RK4 then discards it.
  double propose(double h, double error, bool accepted) {
    if (fixed_) return h;
    if (!accepted && !starting_ && ++rejections_in_row_ >= 2) {
      const double t = t_hist(0);
      count_ = 0;
      push_point(t, f_hist(0));
      rejections_in_row_ = 0;
    }
    // The starter keeps its step (no growth): RK4 with step doubling has a far smaller error
    // constant than ABM4 (Milne: 19/270 of the predictor-corrector gap), so a step it would
    // grow to makes the first Adams steps fail and restart the cycle.
    if (!accepted || starting_) return h * elementary_step_factor(error, 0.2, 0.2, 1.0);
    // Accepted Adams step: PI control (Gustafsson 1991; Hairer & Wanner II, Sec. IV.2,
    // Eq. (2.43c)) with beta = 0.08, which damps the accept/reject cycling of an explicit
    // method at its stability limit (stiff contacts).
    constexpr double kBeta = 0.08, kSafety = 0.9;
    const double e = std::max(error, 1.0e-10);
    double fac = kSafety * std::pow(e, -(0.2 - 0.75 * kBeta)) * std::pow(error_old_, kBeta);
    fac = std::clamp(fac, 0.2, 2.0);
    error_old_ = std::max(error, 1.0e-4);
    return h * fac;
  }

 private:
  // History ring: index 0 = newest.
  double t_hist(int j) const { return t_ring_[(newest_ - j + kHistory) % kHistory]; }
  const State& f_hist(int j) const { return f_hist_[(newest_ - j + kHistory) % kHistory]; }
  void push_point(double t, const State& f) {
    // Copy before moving the index: f may be f_hist(0) itself (restart from the ring).
    const int slot = (newest_ + 1) % kHistory;
    t_ring_[slot] = t;
    f_hist_[slot] = f;
    newest_ = slot;
    if (count_ < kHistory) ++count_;
  }

  bool fixed_;
  ErrorNorm<State> norm_;
  RungeKutta4Stepper<System> starter_;
  std::array<State, kHistory> f_hist_;
  std::array<double, kHistory> t_ring_{};
  int newest_ = 0;
  int count_ = 0;
  bool starting_ = true;
  int rejections_in_row_ = 0;
  double error_old_ = 1.0e-4;  // previous accepted error, for the PI controller
  State y_pred_, f_pred_, y_new_, f_new_, error_;
  HermiteInterpolant<State> dense_;
};

}  // namespace seatsim
