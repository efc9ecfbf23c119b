#include "injury/dynamic_response_index.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "math/types.hpp"

namespace seatsim {

namespace {

using Mat4 = Eigen::Matrix4d;

// exp(M) by scaling and squaring with a 20-term Taylor series (||M / 2^s||_inf <= 0.5, so the
// truncation error is below 0.5^21/21! ~ 1e-26: exact to rounding).
Mat4 matrix_exponential(const Mat4& m) {
  const double norm = m.cwiseAbs().rowwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > 0.5) squarings = static_cast<int>(std::ceil(std::log2(norm / 0.5)));
  const Mat4 a = m / std::ldexp(1.0, squarings);
  Mat4 term = Mat4::Identity(), sum = Mat4::Identity();
  for (int k = 1; k <= 20; ++k) {
    term = term * a / static_cast<double>(k);
    sum += term;
  }
  for (int k = 0; k < squarings; ++k) sum = sum * sum;
  return sum;
}

}  // namespace

std::vector<double> compute_sdof_response(std::span<const double> input_m_s2, double dt_s,
                                          SdofParameters p, SdofStart start) {
  const std::size_t n = input_m_s2.size();
  std::vector<double> x(n, 0.0);
  if (n == 0) return x;
  // Augmented state (x, x', u, u'): u piecewise linear means u' is constant over a step.
  Mat4 m = Mat4::Zero();
  m(0, 1) = 1.0;
  m(1, 0) = -p.omega_rad_s * p.omega_rad_s;
  m(1, 1) = -2.0 * p.zeta * p.omega_rad_s;
  m(1, 2) = 1.0;
  m(2, 3) = 1.0;
  const Mat4 e = matrix_exponential(m * dt_s);
  double pos = 0.0, vel = 0.0;
  if (start == SdofStart::kEquilibrium) pos = input_m_s2[0] / (p.omega_rad_s * p.omega_rad_s);
  x[0] = pos;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double u = input_m_s2[k];
    const double slope = (input_m_s2[k + 1] - u) / dt_s;
    const double pos1 = e(0, 0) * pos + e(0, 1) * vel + e(0, 2) * u + e(0, 3) * slope;
    const double vel1 = e(1, 0) * pos + e(1, 1) * vel + e(1, 2) * u + e(1, 3) * slope;
    pos = pos1;
    vel = vel1;
    x[k + 1] = pos;
  }
  return x;
}

DriResult compute_dri(std::span<const double> spinal_accel_m_s2, double dt_s, double t0_s,
                      SdofParameters p, SdofStart start) {
  DriResult r;
  r.t_s = t0_s;
  const std::vector<double> x = compute_sdof_response(spinal_accel_m_s2, dt_s, p, start);
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (x[k] > r.max_compression_m) {
      r.max_compression_m = x[k];
      r.t_s = t0_s + static_cast<double>(k) * dt_s;
    }
  }
  r.dri = p.omega_rad_s * p.omega_rad_s * r.max_compression_m / kStandardGravity;
  return r;
}

BrinkleyResult compute_brinkley(std::span<const double> ax_m_s2, std::span<const double> ay_m_s2,
                                std::span<const double> az_m_s2, double dt_s, double t0_s,
                                const BrinkleyModel& model) {
  BrinkleyResult r;
  const std::array<std::span<const double>, 3> in{ax_m_s2, ay_m_s2, az_m_s2};
  const std::size_t n = std::min({ax_m_s2.size(), ay_m_s2.size(), az_m_s2.size()});
  std::array<std::vector<double>, 3> dr_pos, dr_neg;
  for (int axis = 0; axis < 3; ++axis) {
    const SdofParameters pp = model.positive[axis].sdof, pn = model.negative[axis].sdof;
    dr_pos[axis] = compute_sdof_response(in[axis].first(n), dt_s, pp);
    dr_neg[axis] = compute_sdof_response(in[axis].first(n), dt_s, pn);
    for (std::size_t k = 0; k < n; ++k) {
      dr_pos[axis][k] *= pp.omega_rad_s * pp.omega_rad_s / kStandardGravity;
      dr_neg[axis][k] *= pn.omega_rad_s * pn.omega_rad_s / kStandardGravity;
      r.dr_max[axis] = std::max(r.dr_max[axis], dr_pos[axis][k]);
      r.dr_min[axis] = std::min(r.dr_min[axis], dr_neg[axis][k]);
    }
  }
  for (int level = 0; level < 3; ++level) {
    r.beta_t_s[level] = t0_s;
    for (std::size_t k = 0; k < n; ++k) {
      double sum = 0.0;
      for (int axis = 0; axis < 3; ++axis) {
        const double up = std::max(dr_pos[axis][k], 0.0) / model.positive[axis].limits[level];
        const double down = std::max(-dr_neg[axis][k], 0.0) / model.negative[axis].limits[level];
        const double ratio = std::max(up, down);
        sum += ratio * ratio;
      }
      const double beta = std::sqrt(sum);
      if (beta > r.beta[level]) {
        r.beta[level] = beta;
        r.beta_t_s[level] = t0_s + static_cast<double>(k) * dt_s;
      }
    }
  }
  return r;
}

}  // namespace seatsim
