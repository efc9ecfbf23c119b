// The weighted RMS error norm (Hairer, Norsett & Wanner, Solving ODEs I, Sec. II.4, Eq. (4.11)),
// checked against the formula evaluated by hand, with and without components left out of the mean.
#include <gtest/gtest.h>

#include <cmath>

#include "integrate/error_norm.hpp"

namespace error_norm_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace error_norm_test;
namespace error_norm_test {

using State = Eigen::Matrix<double, 4, 1>;

TEST(ErrorNorm, IsTheRmsOfTheScaledErrors) {
  seatsim::IntegratorSettings s;
  s.rtol = 1e-3;
  s.atol = 1e-6;
  const State e(1e-6, 2e-6, -3e-6, 4e-6), y0(1.0, 0.0, -2.0, 0.5), y1(1.5, 0.0, -1.0, 0.25);
  // scales: 1e-6 + 1e-3 * {1.5, 0, 2, 0.5} = {1.501e-3, 1e-6, 2.001e-3, 0.501e-3}
  const double r[4] = {1e-6 / 1.501e-3, 2e-6 / 1e-6, 3e-6 / 2.001e-3, 4e-6 / 0.501e-3};
  const double by_hand = std::sqrt((r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]) / 4.0);
  EXPECT_NEAR(seatsim::ErrorNorm<State>(s, 4)(e, y0, y1), by_hand, 1e-14 * by_hand);
}

TEST(ErrorNorm, ComponentsNotCountedLeaveTheMeanOfTheOthers) {
  seatsim::IntegratorSettings s;
  s.rtol = 1e-3;
  s.atol = 1e-6;
  s.counted_components = {true, false, true, true};
  const State e(1e-6, 2e-6, -3e-6, 4e-6), y0(1.0, 0.0, -2.0, 0.5), y1(1.5, 0.0, -1.0, 0.25);
  const double r[3] = {1e-6 / 1.501e-3, 3e-6 / 2.001e-3, 4e-6 / 0.501e-3};
  const double by_hand = std::sqrt((r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) / 3.0);
  EXPECT_NEAR(seatsim::ErrorNorm<State>(s, 4)(e, y0, y1), by_hand, 1e-14 * by_hand);
  // An idle component (zero error) no longer loosens the test on the others.
  const State idle(1e-6, 0.0, -3e-6, 4e-6);
  s.counted_components.clear();
  EXPECT_LT(seatsim::ErrorNorm<State>(s, 4)(idle, y0, y1), by_hand);
  s.counted_components = {true, false, true, true};
  EXPECT_NEAR(seatsim::ErrorNorm<State>(s, 4)(idle, y0, y1), by_hand, 1e-14 * by_hand);
}

TEST(ErrorNorm, SettingsRejectAMaskOfTheWrongSizeOrCountingNothing) {
  seatsim::IntegratorSettings s;
  s.counted_components = {true, false};
  EXPECT_THROW(seatsim::check_settings(s, 4), std::invalid_argument);
  s.counted_components = {false, false, false, false};
  EXPECT_THROW(seatsim::check_settings(s, 4), std::invalid_argument);
  s.counted_components = {false, true, false, false};
  EXPECT_NO_THROW(seatsim::check_settings(s, 4));
}

}  // namespace error_norm_test
