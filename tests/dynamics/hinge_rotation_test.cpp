// hinge_rotation.hpp: one sincos call gives the bits of rotation_y's sin and cos (memcmp, so
// signed zeros too), over every binade a hinge angle can take and the edges of glibc's ranges.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "../same_bits.hpp"
#include "dynamics/hinge_rotation.hpp"
#include "math/rotation.hpp"

namespace seatsim {
namespace hinge_rotation_test {

using seatsim::test::same_bits;

Mat3 from_sine_cosine(double a) {
  double s, c;
  sine_cosine(a, s, c);
  Mat3 e;
  set_hinge_rotation(c, s, e);
  return e;
}

TEST(HingeRotation, EqualsRotationYBitForBit) {
  std::mt19937_64 rng(11);
  int checked = 0;
  for (int binade = -60; binade <= 30; ++binade) {
    std::uniform_real_distribution<double> u(-std::ldexp(1.0, binade), std::ldexp(1.0, binade));
    for (int i = 0; i < 4000; ++i) {
      const double a = u(rng);
      ASSERT_TRUE(same_bits(from_sine_cosine(a), rotation_y(a))) << "angle " << a;
      ++checked;
    }
  }
  // Zeros, glibc's range edges (2^-27, 0.855469, 2.426265, 105414350) and their neighbours,
  // multiples of pi/2, huge and non-finite angles.
  const double inf = std::numeric_limits<double>::infinity();
  for (const double x : {0.0, 0x1p-27, 0.855469, 2.426265, 105414350.0, 0.5 * kPi, kPi, 1.5 * kPi, 2.0 * kPi,
                         1e22, 1e300, inf, std::numeric_limits<double>::quiet_NaN()}) {
    for (const double a : {x, -x, std::nextafter(x, inf), std::nextafter(x, -inf)}) {
      const Mat3 e = from_sine_cosine(a), r = rotation_y(a);
      if (std::isnan(a) || std::isinf(a)) {
        EXPECT_TRUE(std::isnan(e(0, 0)) && std::isnan(r(0, 0)) && std::isnan(e(0, 2)) && std::isnan(r(0, 2)));
        continue;
      }
      EXPECT_TRUE(same_bits(e, r)) << "angle " << a;
      ++checked;
    }
  }
  EXPECT_GT(checked, 360000);
}

}  // namespace hinge_rotation_test
}  // namespace seatsim
