#pragma once
// Dormand-Prince embedded Runge-Kutta 5(4) (Dormand & Prince, J. Comp. Appl. Math. 6, 1980),
// with FSAL (the 7th stage is f at the new point, the next step's 1st), Hairer's PI step
// control and Hairer's 4th-order continuous extension, as in the code DOPRI5 of Hairer,
// Norsett & Wanner, Solving ODEs I, 2nd ed., Sec. II.5 (Table 5.2) and II.6 (dense output).
// The tableau's order conditions are checked in tests/integrate/dormand_prince_test.cpp.
//
// Projection: the end state of every trial is projected (System::project, e.g. unit
// quaternions) before the FSAL stage is evaluated there, so f_new() is f at the state the step
// commits and the system's last evaluation is at exactly that state (sim/step.cpp's
// accept_step reuses it instead of evaluating again). The driver then does not project a second
// time (kProjectsEndState): renormalising twice is not bit-idempotent.
#include <algorithm>
#include <array>
#include <cmath>

#include "integrate/counted_derivative.hpp"
#include "integrate/error_norm.hpp"
#include "integrate/integrator_settings.hpp"
#include "integrate/state_blocks.hpp"

namespace seatsim {

// Butcher tableau, Hairer I Table 5.2. b (5th order, propagated) is row 7 of a; bhat is the
// embedded 4th-order solution; e = b - bhat gives the error estimate.
struct DormandPrinceTableau {
  static constexpr double c[7] = {0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0};
  static constexpr double a[7][6] = {
      {0, 0, 0, 0, 0, 0},
      {1.0 / 5.0, 0, 0, 0, 0, 0},
      {3.0 / 40.0, 9.0 / 40.0, 0, 0, 0, 0},
      {44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0, 0, 0},
      {19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0, 0},
      {9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0},
      {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0}};
  static constexpr double b[7] = {35.0 / 384.0,     0.0, 500.0 / 1113.0, 125.0 / 192.0,
                                  -2187.0 / 6784.0, 11.0 / 84.0, 0.0};
  static constexpr double bhat[7] = {5179.0 / 57600.0,    0.0,           7571.0 / 16695.0,
                                     393.0 / 640.0,       -92097.0 / 339200.0,
                                     187.0 / 2100.0,      1.0 / 40.0};
  // Dense output (Hairer's contd5, from dopri5.f): with theta in [0, 1], r = 1 - theta,
  //   y(t0 + theta h) = y0 + theta (dy + r (bspl + theta (dy - h k7 - bspl + r h sum d_i k_i)))
  // where dy = y1 - y0 and bspl = h k1 - dy. Its error is O(h^5) locally (4th order).
  static constexpr double d[7] = {-12715105075.0 / 11282082432.0, 0.0,
                                  87487479700.0 / 32700410799.0,  -10690763975.0 / 1880347072.0,
                                  701980252875.0 / 199316789632.0, -1453857185.0 / 822651844.0,
                                  69997945.0 / 29380423.0};
};

template <OdeSystem System>
class DormandPrinceStepper {
 public:
  using State = StateOf<System>;
  using T = DormandPrinceTableau;
  using Outputs = OutputsOf<System>;
  static constexpr bool kProjectsEndState = true;  // integrate.hpp: no project() after the step
  static constexpr bool kStageOutputs = HasStageOutputs<System>;

  DormandPrinceStepper(const IntegratorSettings& s, Eigen::Index n)
      : fixed_(s.fixed_step), norm_(s, n), k2_(State::Zero(n)), k3_(State::Zero(n)),
        k4_(State::Zero(n)), k5_(State::Zero(n)), k6_(State::Zero(n)), stage_(State::Zero(n)),
        y_new_(State::Zero(n)), f_new_(State::Zero(n)), error_(State::Zero(n)),
        r0_(State::Zero(n)), r1_(State::Zero(n)), r2_(State::Zero(n)), r3_(State::Zero(n)),
        r4_(State::Zero(n)) {
    if constexpr (kStageOutputs) {
      for (Outputs& g : g_) g.setZero();
      o1_ = o2_ = o3_ = o4_ = Outputs::Zero();
    }
  }

  // Six derivative calls; k1 = f is the previous step's k7 (FSAL). f_new() = k7 always, at the
  // projected y_new().
  StepTrial attempt(CountedDerivative<System>& rhs, double t, const State& y, const State& k1,
                    double h) {
    // Each combination in whole packets (state_blocks.hpp: the same operations per element).
    for_state_blocks<State>([&](auto b) { b(stage_) = b(y) + (h * T::a[1][0]) * b(k1); });
    rhs(t + T::c[1] * h, stage_, k2_);  // (no stage outputs: b_2 = d_2 = 0, g_2 is never used)
    for_state_blocks<State>([&](auto b) { b(stage_) = b(y) + h * (T::a[2][0] * b(k1) + T::a[2][1] * b(k2_)); });
    rhs(t + T::c[2] * h, stage_, k3_);
    stage_outputs(rhs, 2);
    for_state_blocks<State>([&](auto b) {
      b(stage_) = b(y) + h * (T::a[3][0] * b(k1) + T::a[3][1] * b(k2_) + T::a[3][2] * b(k3_));
    });
    rhs(t + T::c[3] * h, stage_, k4_);
    stage_outputs(rhs, 3);
    for_state_blocks<State>([&](auto b) {
      b(stage_) = b(y) + h * (T::a[4][0] * b(k1) + T::a[4][1] * b(k2_) + T::a[4][2] * b(k3_) + T::a[4][3] * b(k4_));
    });
    rhs(t + T::c[4] * h, stage_, k5_);
    stage_outputs(rhs, 4);
    for_state_blocks<State>([&](auto b) {
      b(stage_) = b(y) + h * (T::a[5][0] * b(k1) + T::a[5][1] * b(k2_) + T::a[5][2] * b(k3_) + T::a[5][3] * b(k4_) +
                              T::a[5][4] * b(k5_));
    });
    rhs(t + h, stage_, k6_);
    stage_outputs(rhs, 5);
    for_state_blocks<State>([&](auto b) {
      b(y_new_) = b(y) + h * (T::b[0] * b(k1) + T::b[2] * b(k3_) + T::b[3] * b(k4_) + T::b[4] * b(k5_) + T::b[5] * b(k6_));
    });
    rhs.system.project(y_new_);  // the accepted state (a rejected trial's projection is discarded)
    rhs(t + h, y_new_, f_new_);
    stage_outputs(rhs, 6);
    // e = b - bhat (b[1] = bhat[1] = 0; b[6] = 0).
    for_state_blocks<State>([&](auto b) {
      b(error_) = h * ((T::b[0] - T::bhat[0]) * b(k1) + (T::b[2] - T::bhat[2]) * b(k3_) +
                       (T::b[3] - T::bhat[3]) * b(k4_) + (T::b[4] - T::bhat[4]) * b(k5_) +
                       (T::b[5] - T::bhat[5]) * b(k6_) - T::bhat[6] * b(f_new_));
    });
    const double error = norm_(error_, y, y_new_);  // NaN if any stage was not finite
    StepTrial trial;
    trial.error = fixed_ ? 0.0 : error;
    trial.finite = std::isfinite(error) && all_finite(y_new_) && all_finite(f_new_);
    return trial;
  }

  const State& y_new() const { return y_new_; }
  const State& f_new() const { return f_new_; }

  // Coefficients of the continuous extension (Hairer's rcont1..5).
  void prepare_dense(double t, double h, const State& y, const State& k1) {
    t0_ = t;
    h_ = h;
    for_state_blocks<State>([&](auto b) {
      b(r0_) = b(y);
      b(r1_) = b(y_new_) - b(y);
      b(r2_) = h * b(k1) - b(r1_);
      b(r3_) = b(r1_) - h * b(f_new_) - b(r2_);
      b(r4_) = h * (T::d[0] * b(k1) + T::d[2] * b(k3_) + T::d[3] * b(k4_) + T::d[4] * b(k5_) + T::d[5] * b(k6_) +
                    T::d[6] * b(f_new_));
    });
    if constexpr (kStageOutputs) {
      // The same extension for z' = g (z0 = 0, k_i = g_i), divided by h: o1 = dz / h,
      // o2 = bspl / h, o3 = (dz - h g7 - bspl) / h, o4 = sum d_i g_i (b_2 = d_2 = 0: no g_2).
      for_state_blocks<Outputs>([&](auto b) {
        b(o1_) = T::b[0] * b(g_[0]) + T::b[2] * b(g_[2]) + T::b[3] * b(g_[3]) + T::b[4] * b(g_[4]) + T::b[5] * b(g_[5]);
        b(o2_) = b(g_[0]) - b(o1_);
        b(o3_) = b(o1_) - b(g_[6]) - b(o2_);
        b(o4_) = T::d[0] * b(g_[0]) + T::d[2] * b(g_[2]) + T::d[3] * b(g_[3]) + T::d[4] * b(g_[4]) +
                 T::d[5] * b(g_[5]) + T::d[6] * b(g_[6]);
      });
    }
  }

  void interpolate(double t, State& out) const {
    const double s = (t - t0_) / h_;
    const double r = 1.0 - s;
    for_state_blocks<State>([&](auto b) { b(out) = b(r0_) + s * (b(r1_) + r * (b(r2_) + s * (b(r3_) + r * b(r4_)))); });
  }

  // The stage outputs g(t0 + theta h) as d/dt of the extension above applied to z' = g:
  //   g = o1 + (1 - 2 theta) o2 + theta (2 - 3 theta) o3 + 2 theta r (1 - 2 theta) o4,
  // equal to g_1 at theta = 0 and to g_7 (the end state's own) at theta = 1. The extension is
  // O(h^5) locally, so its derivative is O(h^4) (dense_output_test.cpp checks the order).
  void interpolate_outputs(double t, Outputs& out) const
    requires kStageOutputs
  {
    const double s = (t - t0_) / h_;
    const double r = 1.0 - s;
    const double c2 = 1.0 - 2.0 * s, c3 = s * (2.0 - 3.0 * s), c4 = 2.0 * s * r * (1.0 - 2.0 * s);
    for_state_blocks<Outputs>([&](auto b) { b(out) = b(o1_) + c2 * b(o2_) + c3 * b(o3_) + c4 * b(o4_); });
  }
  const Outputs& end_outputs() const { return g_[6]; }
  // The next step's first stage outputs: those of the system's current evaluation (the start,
  // or a re-evaluation after accept()), or the last stage's when f at the accepted point is the
  // FSAL stage itself.
  void capture_start_outputs(System& system) {
    if constexpr (kStageOutputs) system.outputs(g_[0]);
  }
  void carry_outputs() {
    if constexpr (kStageOutputs) g_[0] = g_[6];
  }
  // The first stage's outputs given by a caller that keeps them (the Adams method, whose starter
  // this is: adams_moulton.hpp).
  void set_start_outputs(const Outputs& g) {
    if constexpr (kStageOutputs) g_[0] = g;
  }

  // One-step method: no history to start or to update.
  void restart(double /*t*/, const State& /*f*/) {}
  void push(double /*t*/, const State& /*f*/, bool /*discontinuous*/) {}

  // Hairer's PI controller (dopri5.f) after an accepted step: fac = err^(0.2 - 0.75 beta) /
  // err_old^beta / safety, beta = 0.04, safety 0.9, h_new / h in [0.2, 10]. After a rejection
  // (the driver then allows no growth) the asymptotic exponent 1/5 and safety 0.8: a second
  // rejection costs six more calls, so the retry aims at err ~ 0.8^5 = 0.33, not dopri5.f's
  // ~0.9^5 / err^0.03. Over the 11 example cases at 15 tolerances 1e-6 (1 + k 1e-9) that is 27 %
  // fewer rejections and 2.3 % fewer crash calls (cami-sled alone: unchanged, +0.1 %).
  double propose(double h, double error, bool accepted) {
    if (fixed_) return h;
    constexpr double kBeta = 0.04, kSafety = 0.9, kFacMin = 0.2, kFacMax = 10.0;
    constexpr double kRejectExponent = 0.2, kRejectSafety = 0.8;
    const double e = std::max(error, 1.0e-10);
    if (!accepted) return h / std::min(1.0 / kFacMin, std::pow(e, kRejectExponent) / kRejectSafety);
    double fac = std::pow(e, 0.2 - 0.75 * kBeta) / std::pow(error_old_, kBeta) / kSafety;
    fac = std::clamp(fac, 1.0 / kFacMax, 1.0 / kFacMin);
    error_old_ = std::max(error, 1.0e-4);
    return h / fac;
  }

 private:
  bool fixed_;
  ErrorNorm<State> norm_;
  State k2_, k3_, k4_, k5_, k6_, stage_, y_new_, f_new_, error_;
  double t0_ = 0.0, h_ = 1.0;
  State r0_, r1_, r2_, r3_, r4_;
  double error_old_ = 1.0e-4;  // Hairer's facold initial value
  std::array<Outputs, 7> g_{};  // stage outputs: g_[0] at the step's start, g_[i] after stage i + 1 (g_[1] unused)
  Outputs o1_{}, o2_{}, o3_{}, o4_{};

  void stage_outputs(CountedDerivative<System>& rhs, int i) {
    if constexpr (kStageOutputs) rhs.system.outputs(g_[static_cast<std::size_t>(i)]);
  }
};

}  // namespace seatsim
