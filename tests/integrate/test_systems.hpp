#pragma once
// Small systems with closed-form solutions, shared by the integrator tests.
#include <cmath>

#include <Eigen/Core>

namespace seatsim::test {

// y' = -y, y(0) = 1: y = exp(-t).
struct ExponentialDecay {
  static constexpr int kSize = 1;
  using State = Eigen::Matrix<double, 1, 1>;
  void derivative(double, const State& y, State& dydt) { dydt = -y; }
  void project(State&) {}
  void accept(double, const State&) {}
  static State exact(double t) { return State::Constant(std::exp(-t)); }
};

// x'' = -w^2 x, x(0) = 1, x'(0) = 0: x = cos(w t), v = -w sin(w t).
struct HarmonicOscillator {
  static constexpr int kSize = 2;
  using State = Eigen::Vector2d;
  double omega = 1.0;
  void derivative(double, const State& y, State& dydt) {
    dydt[0] = y[1];
    dydt[1] = -omega * omega * y[0];
  }
  void project(State&) {}
  void accept(double, const State&) {}
  State exact(double t) const { return {std::cos(omega * t), -omega * std::sin(omega * t)}; }
};

// Damped oscillator x'' + 2 zeta w x' + w^2 x = 0, x(0) = 1, x'(0) = 0.
// zeta < 1: x = e^(-a t) (cos(wd t) + a / wd sin(wd t)), a = zeta w, wd = w sqrt(1 - zeta^2),
//           v = -e^(-a t) (a^2 / wd + wd) sin(wd t).
// zeta > 1: roots l1, l2 = -w (zeta -+ sqrt(zeta^2 - 1)); x = (l2 e^(l1 t) - l1 e^(l2 t)) / (l2 - l1),
//           v = l1 l2 (e^(l1 t) - e^(l2 t)) / (l2 - l1). With zeta = 5 the stiffness ratio is ~100.
struct DampedOscillator {
  static constexpr int kSize = 2;
  using State = Eigen::Vector2d;
  double omega = 1.0;
  double zeta = 0.1;
  void derivative(double, const State& y, State& dydt) {
    dydt[0] = y[1];
    dydt[1] = -2.0 * zeta * omega * y[1] - omega * omega * y[0];
  }
  void project(State&) {}
  void accept(double, const State&) {}
  State exact(double t) const {
    if (zeta < 1.0) {
      const double wd = omega * std::sqrt(1.0 - zeta * zeta);
      const double a = zeta * omega;
      const double e = std::exp(-a * t);
      return {e * (std::cos(wd * t) + a / wd * std::sin(wd * t)), -e * (a * a / wd + wd) * std::sin(wd * t)};
    }
    const double root = std::sqrt(zeta * zeta - 1.0);
    const double l1 = -omega * (zeta - root), l2 = -omega * (zeta + root);
    const double e1 = std::exp(l1 * t), e2 = std::exp(l2 * t);
    return {(l2 * e1 - l1 * e2) / (l2 - l1), l1 * l2 * (e1 - e2) / (l2 - l1)};
  }
};

// Two-body (Kepler) problem, unit gravitational parameter and semi-major axis, eccentricity e,
// starting at pericentre: q = (1 - e, 0), v = (0, sqrt((1 + e) / (1 - e))); period 2 pi.
// Closed form through Kepler's equation E - e sin E = t (Hairer, Norsett & Wanner I, Sec. I.9
// and II.10 use this problem with e = 0.5 for order tests):
//   x = cos E - e, y = sqrt(1 - e^2) sin E, vx = -sin E / (1 - e cos E),
//   vy = sqrt(1 - e^2) cos E / (1 - e cos E).  State (x, y, vx, vy).
struct KeplerOrbit {
  static constexpr int kSize = 4;
  using State = Eigen::Vector4d;
  double eccentricity = 0.5;
  void derivative(double, const State& y, State& dydt) {
    const double r2 = y[0] * y[0] + y[1] * y[1];
    const double r3 = r2 * std::sqrt(r2);
    dydt << y[2], y[3], -y[0] / r3, -y[1] / r3;
  }
  void project(State&) {}
  void accept(double, const State&) {}
  State exact(double t) const {
    const double e = eccentricity;
    double E = t;
    for (int i = 0; i < 50; ++i) {  // Newton on Kepler's equation, converges in a few steps
      const double dE = (E - e * std::sin(E) - t) / (1.0 - e * std::cos(E));
      E -= dE;
      if (std::abs(dE) < 1e-15) break;
    }
    const double s = std::sqrt(1.0 - e * e), d = 1.0 - e * std::cos(E);
    return {std::cos(E) - e, s * std::sin(E), -std::sin(E) / d, s * std::cos(E) / d};
  }
};

// y' = y^2, y(0) = 1: y = 1 / (1 - t), which blows up at t = 1.
struct Riccati {
  static constexpr int kSize = 1;
  using State = Eigen::Matrix<double, 1, 1>;
  void derivative(double, const State& y, State& dydt) { dydt[0] = y[0] * y[0]; }
  void project(State&) {}
  void accept(double, const State&) {}
  static State exact(double t) { return State::Constant(1.0 / (1.0 - t)); }
};

// Observer that keeps the largest error against a closed form at every step end and at
// `samples` interior points of each step (dense output).
template <class System>
struct ErrorObserver {
  const System* system = nullptr;
  int samples = 4;
  double max_end_error = 0.0;
  double max_dense_error = 0.0;
  typename System::State buffer;
  template <class View>
  bool on_step(const View& v) {
    max_end_error = std::max(max_end_error, (v.y() - system->exact(v.t())).template lpNorm<Eigen::Infinity>());
    for (int k = 1; k <= samples; ++k) {
      const double t = v.t_prev() + v.h() * k / (samples + 1.0);
      v.interpolate(t, buffer);
      max_dense_error = std::max(max_dense_error, (buffer - system->exact(t)).template lpNorm<Eigen::Infinity>());
    }
    return true;
  }
};

}  // namespace seatsim::test
