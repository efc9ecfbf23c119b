#pragma once
// Weighted root-mean-square norm of a local error estimate (Hairer, Norsett & Wanner, Solving
// Ordinary Differential Equations I, 2nd ed., Sec. II.4, Eq. (4.11)): a step passes when
//   sqrt( (1/n) sum_i ( e_i / (atol_i + rtol_i max(|y0_i|, |y1_i|)) )^2 ) <= 1.
#include <cmath>

#include <Eigen/Core>

#include "integrate/integrator_settings.hpp"

namespace seatsim {

template <class State>
class ErrorNorm {
 public:
  ErrorNorm(const IntegratorSettings& s, Eigen::Index n)
      : atol_(State::Constant(n, s.atol)), rtol_(State::Constant(n, s.rtol)), weight_(State::Constant(n, 1.0)) {
    for (Eigen::Index i = 0; i < n && !s.atol_components.empty(); ++i) atol_[i] = s.atol_components[i];
    for (Eigen::Index i = 0; i < n && !s.rtol_components.empty(); ++i) rtol_[i] = s.rtol_components[i];
    for (Eigen::Index i = 0; i < n && !s.counted_components.empty(); ++i)
      weight_[i] = s.counted_components[static_cast<std::size_t>(i)] ? 1.0 : 0.0;
    counted_ = weight_.sum();
  }

  // e: error estimate; y0, y1: states at both ends of the step. Dimensionless; NaN stays NaN.
  double operator()(const State& e, const State& y0, const State& y1) const {
    // The mean over the counted components n (n = all but those not part of the problem).
    const double mean_square =
        (weight_.array() *
         (e.array() / (atol_.array() + rtol_.array() * y0.array().abs().max(y1.array().abs()))).square())
            .sum() /
        counted_;
    return std::sqrt(mean_square);
  }

 private:
  State atol_;  // per-component absolute tolerance, state units
  State rtol_;  // per-component relative tolerance, 1
  State weight_;  // 1 for a counted component, 0 otherwise
  double counted_ = 1.0;
};

}  // namespace seatsim
