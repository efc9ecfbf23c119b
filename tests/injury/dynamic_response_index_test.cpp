// DRI against the criteria.md §3.1 / §9 oracles; Brinkley consistency with DRI.
#include "injury/dynamic_response_index.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "math/types.hpp"
#include "pulses.hpp"

namespace seatsim {
namespace dynamic_response_index_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace dynamic_response_index_test;
namespace dynamic_response_index_test {

constexpr double kDt = 5e-5;
constexpr double kG = kStandardGravity;

std::vector<double> in_m_s2(std::vector<double> g) {
  for (double& v : g) v *= kG;
  return g;
}

// Sustained step G0: x_max = (G0 g / wn^2)(1 + exp(-zeta pi / sqrt(1 - zeta^2))), so
// DRI = 1.485748 G0 (criteria.md §3.1, closed form).
TEST(Dri, StepGivesOvershootFactor) {
  const std::vector<double> a(10000, 10.0 * kG);  // 0.5 s sustained 10 g from t = 0
  const DriResult r = compute_dri(a, kDt, 0.0, kDriSpine, SdofStart::kRest);
  const double zeta = kDriSpine.zeta;
  const double factor = 1.0 + std::exp(-zeta * kPi / std::sqrt(1.0 - zeta * zeta));
  EXPECT_NEAR(factor, 1.485748, 1e-6);
  EXPECT_NEAR(r.dri, 10.0 * factor, 1e-4);
  // Time of the first overshoot peak: pi / omega_d.
  const double wd = kDriSpine.omega_rad_s * std::sqrt(1.0 - zeta * zeta);
  EXPECT_NEAR(r.t_s, kPi / wd, kDt);
}

// Impulse dV: DRI = (wn/g) exp(-zeta/sqrt(1-zeta^2) atan(sqrt(1-zeta^2)/zeta)) dV =
// 3.95996 dV (criteria.md §3.1 [C], "3.96 dV" rule [V]). A 0.1 ms triangle is an impulse to
// 1e-4 here; the 1000 g x 1 ms rectangle oracle is 38.82.
TEST(Dri, ShortPulseApproachesImpulseLimit) {
  const double dv = 9.80665;
  std::vector<double> a(8000, 0.0);
  a[1] = dv / kDt;  // triangle over samples 0..2, area dv
  EXPECT_NEAR(compute_dri(a, kDt, 0.0).dri, 3.95996 * dv, 3.95996 * dv * 2e-4);
  // Rectangle: the jump at t = 0 is exact (the model starts at rest under a[0]); the fall at
  // 1 ms is a one-sample ramp centred on 1 ms (a[20] = A/2), so the area is exactly A x 1 ms.
  std::vector<double> rect(8000, 0.0);
  for (int k = 0; k < 20; ++k) rect[k] = 1000.0 * kG;
  rect[20] = 500.0 * kG;
  EXPECT_NEAR(compute_dri(rect, kDt, 0.0, kDriSpine, SdofStart::kRest).dri, 38.82, 0.01);
}

// criteria.md §3.1 oracles (RK4 at 2 us, independent method): half-sines and the ideal
// 14 CFR xx.562 isosceles triangles.
TEST(Dri, MatchesRk4OraclesForStandardPulses) {
  struct Row { const char* name; std::vector<double> g; double dri; };
  const double pad = 0.3;
  const Row rows[] = {
      {"half-sine 10 g 100 ms", test::half_sine(10.0, 0.100, kDt, pad), 13.37},
      {"half-sine 20 g 50 ms", test::half_sine(20.0, 0.050, kDt, pad), 20.89},
      // Ideal pulses, duration 2 dV / (G g): 35 ft/s at 14 g, 44 ft/s at 16 g, 30 ft/s at 30 g.
      {"triangle 14 g 155.4 ms", test::triangle(14.0, 2 * 10.668 / (14 * kG), kDt, pad), 16.04},
      {"triangle 16 g 170.9 ms", test::triangle(16.0, 2 * 13.4112 / (16 * kG), kDt, pad), 17.98},
      {"triangle 30 g 62.2 ms", test::triangle(30.0, 2 * 9.144 / (30 * kG), kDt, pad), 28.80},
  };
  for (const Row& r : rows) {
    const DriResult d = compute_dri(in_m_s2(r.g), kDt, -pad);
    EXPECT_NEAR(d.dri, r.dri, 0.006) << r.name;
  }
}

// Exactness: for a constant input the sampled response must equal the closed-form step response
// x(t) = (A/wn^2)(1 - e^{-zeta wn t}(cos wd t + zeta/sqrt(1-zeta^2) sin wd t)) to rounding even at
// a 2 ms step (an RK4 at that step would be off by ~1e-5).
TEST(Dri, SdofResponseIsExactAtLargeSteps) {
  const double dt = 2e-3, A = 50.0, wn = kDriSpine.omega_rad_s, z = kDriSpine.zeta;
  const double wd = wn * std::sqrt(1.0 - z * z);
  const std::vector<double> x =
      compute_sdof_response(std::vector<double>(200, A), dt, kDriSpine, SdofStart::kRest);
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double t = static_cast<double>(k) * dt;
    const double exact = A / (wn * wn) *
                         (1.0 - std::exp(-z * wn * t) *
                                    (std::cos(wd * t) + z / std::sqrt(1.0 - z * z) * std::sin(wd * t)));
    EXPECT_NEAR(x[k], exact, 1e-12 * A / (wn * wn)) << k;
  }
}

// Starting in static equilibrium: a record that carries a constant 1 g (gravity in an
// accelerometer reading) gives DRI = 1 exactly, not the 1.4857 of a step applied at t0; a 1 g
// step that starts after the record begins still overshoots (check of the same closed form).
TEST(Dri, EquilibriumStartRemovesSpuriousPreloadStep) {
  std::vector<double> a(6000, kG);
  EXPECT_NEAR(compute_dri(a, kDt, 0.0).dri, 1.0, 1e-9);
  for (std::size_t k = 0; k < 100; ++k) a[k] = 0.0;
  EXPECT_NEAR(compute_dri(a, kDt, 0.0).dri, 1.485748, 1e-5);
}

// Brinkley z axis with the DRI parameters is the DRI model: for a pure +z input, beta_low equals
// DR_z / 15.2 and DR_z,max equals DRI (second method: compute_dri).
TEST(Brinkley, PureSpinalInputReducesToDri) {
  const auto az = in_m_s2(test::half_sine(10.0, 0.100, kDt, 0.3));
  const std::vector<double> zero(az.size(), 0.0);
  const BrinkleyResult b = compute_brinkley(zero, zero, az, kDt, 0.0);
  const DriResult d = compute_dri(az, kDt, 0.0);
  EXPECT_NEAR(b.dr_max[2], d.dri, 1e-9);
  EXPECT_NEAR(b.beta[0], d.dri / 15.2, 1e-9);
  EXPECT_NEAR(b.beta[1], d.dri / 18.0, 1e-9);
  EXPECT_FALSE(b.verified);
  EXPECT_NE(b.source.find("UNVERIFIED"), std::string_view::npos);
}

// Eyeballs-up input (-z) is scored by the -z model (47.1 rad/s, 0.24) against 13.4.
TEST(Brinkley, NegativeInputUsesNegativeDirectionModel) {
  auto az = in_m_s2(test::half_sine(-8.0, 0.080, kDt, 0.3));
  const std::vector<double> zero(az.size(), 0.0);
  const BrinkleyResult b = compute_brinkley(zero, zero, az, kDt, 0.0);
  std::vector<double> flipped(az);
  for (double& v : flipped) v = -v;
  const DriResult d = compute_dri(flipped, kDt, 0.0, {47.1, 0.24});
  EXPECT_NEAR(b.dr_min[2], -d.max_compression_m * 47.1 * 47.1 / kG, 1e-9);
  EXPECT_NEAR(b.beta[0], std::max(d.max_compression_m * 47.1 * 47.1 / kG / 13.4,
                                  b.dr_max[2] / 15.2),
              1e-9);
}

}  // namespace
}  // namespace seatsim
