#include "injury/dynamic_response_index.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include <Eigen/Core>

#include "math/pack4.hpp"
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

// compute_sdof_response (kEquilibrium start) of four inputs of equal length n with their own
// parameters, one per lane of a pack: each lane does that function's operations in its order,
// so the same doubles come out, for about the instructions of one response.
std::array<std::vector<double>, 4> sdof_responses_x4(const std::array<std::span<const double>, 4>& in,
                                                     std::size_t n, double dt_s,
                                                     const std::array<SdofParameters, 4>& p) {
  using pack4::Pack4;
  std::array<std::vector<double>, 4> out;
  if (n == 0) return out;
  Pack4 e[2][4];
  Pack4 pos, vel = pack4::broadcast(0.0);
  for (std::size_t l = 0; l < 4; ++l) {
    Mat4 m = Mat4::Zero();
    m(0, 1) = 1.0;
    m(1, 0) = -p[l].omega_rad_s * p[l].omega_rad_s;
    m(1, 1) = -2.0 * p[l].zeta * p[l].omega_rad_s;
    m(1, 2) = 1.0;
    m(2, 3) = 1.0;
    const Mat4 el = matrix_exponential(m * dt_s);
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 4; ++c) e[r][c][l] = el(r, c);
    pos[l] = in[l][0] / (p[l].omega_rad_s * p[l].omega_rad_s);
  }
  const auto rows = std::make_unique_for_overwrite<double[]>(4 * n);
  for (std::size_t l = 0; l < 4; ++l) rows[l * n] = pos[l];
  const Pack4 dt = pack4::broadcast(dt_s);
  Pack4 u = Pack4{in[0][0], in[1][0], in[2][0], in[3][0]};
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const Pack4 u1 = Pack4{in[0][k + 1], in[1][k + 1], in[2][k + 1], in[3][k + 1]};
    const Pack4 slope = (u1 - u) / dt;
    const Pack4 pos1 = e[0][0] * pos + e[0][1] * vel + e[0][2] * u + e[0][3] * slope;
    const Pack4 vel1 = e[1][0] * pos + e[1][1] * vel + e[1][2] * u + e[1][3] * slope;
    pos = pos1;
    vel = vel1;
    u = u1;
    for (std::size_t l = 0; l < 4; ++l) rows[l * n + k + 1] = pos[l];
  }
  for (std::size_t l = 0; l < 4; ++l) out[l].assign(rows.get() + l * n, rows.get() + (l + 1) * n);
  return out;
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
  const std::array<std::span<const double>, 3> in{ax_m_s2, ay_m_s2, az_m_s2};
  const std::size_t n = std::min({ax_m_s2.size(), ay_m_s2.size(), az_m_s2.size()});
  std::array<std::vector<double>, 3> dr_pos, dr_neg;
  // The six responses in two four-lane passes: (x+, x-, y+, y-) and (z+, z-, z+, z-).
  {
    const auto pos = [&](int a) { return model.positive[a].sdof; };
    const auto neg = [&](int a) { return model.negative[a].sdof; };
    auto xy = sdof_responses_x4({in[0], in[0], in[1], in[1]}, n, dt_s, {pos(0), neg(0), pos(1), neg(1)});
    auto zz = sdof_responses_x4({in[2], in[2], in[2], in[2]}, n, dt_s, {pos(2), neg(2), pos(2), neg(2)});
    dr_pos = {std::move(xy[0]), std::move(xy[2]), std::move(zz[0])};
    dr_neg = {std::move(xy[1]), std::move(xy[3]), std::move(zz[1])};
  }
  return brinkley_from_responses(dr_pos, dr_neg, n, dt_s, t0_s, model);
}

BrinkleyResult brinkley_from_responses(std::array<std::vector<double>, 3>& dr_pos,
                                       std::array<std::vector<double>, 3>& dr_neg, std::size_t n, double dt_s,
                                       double t0_s, const BrinkleyModel& model) {
  BrinkleyResult r;
  for (int axis = 0; axis < 3; ++axis) {
    const SdofParameters pp = model.positive[axis].sdof, pn = model.negative[axis].sdof;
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
