#pragma once
// Cubic Hermite interpolant through (t0, y0, f0) and (t0 + h, y1, f1): dense output for the
// Adams and RK4 steps. Its error is O(h^4) (Hairer, Norsett & Wanner I, Sec. II.6, Eq. (6.7)),
// one order below those methods' local error, which is the same order as their global error.
#include <Eigen/Core>

namespace seatsim {

template <class State>
class HermiteInterpolant {
 public:
  explicit HermiteInterpolant(Eigen::Index n)
      : y0_(State::Zero(n)), f0_(State::Zero(n)), y1_(State::Zero(n)), f1_(State::Zero(n)) {}

  void set(double t0, double h, const State& y0, const State& f0, const State& y1,
           const State& f1) {
    t0_ = t0;
    h_ = h;
    y0_ = y0;
    f0_ = f0;
    y1_ = y1;
    f1_ = f1;
  }

  void evaluate(double t, State& out) const {
    const double s = (t - t0_) / h_;
    const double r = 1.0 - s;
    // Hermite basis functions on [0, 1].
    const double h00 = (1.0 + 2.0 * s) * r * r;
    const double h10 = s * r * r;
    const double h01 = s * s * (3.0 - 2.0 * s);
    const double h11 = -s * s * r;
    out = h00 * y0_ + (h10 * h_) * f0_ + h01 * y1_ + (h11 * h_) * f1_;
  }

 private:
  double t0_ = 0.0;
  double h_ = 1.0;
  State y0_, f0_, y1_, f1_;
};

}  // namespace seatsim
