// The built-in 14 CFR xx.562 test pulses against the regulation's table (criteria.md 5.1, copied
// below with its paragraphs, independently of src/crash/standard_tests.cpp): the ideal triangle
// delivers the minimum velocity change (trapezoidal integral of 10 us samples), reaches the
// minimum peak no later than the maximum rise time, stays above the minimum envelope, and points
// along the regulation's impact vector. Durations checked against criteria.md 5.2's column
// 2 dV / (G g).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "crash/aircraft_motion.hpp"
#include "crash/standard_tests.hpp"
#include "math/rotation.hpp"

namespace seatsim {
namespace standard_tests_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace standard_tests_test;
namespace standard_tests_test {

constexpr double g = 9.80665, ft = 0.3048, deg = kPi / 180;

struct Row {
  const char* key;
  double dv_ft_s, peak_g, rise_s, duration_s;  // duration: criteria.md 5.2 table, 4 digits
  bool test1;
};
// criteria.md 5.1 (23.562(b)(1)-(2), 25.562(b)(1)-(2), 27.562(b)(1)-(2), 29 as 27) and 5.2.
const Row kTable[] = {
    {"14cfr23.562-test1-first-row", 31, 19, 0.05, 0.1014, true},
    {"14cfr23.562-test1-other-rows", 31, 15, 0.06, 0.1285, true},
    {"14cfr23.562-test2-first-row", 42, 26, 0.05, 0.1004, false},
    {"14cfr23.562-test2-other-rows", 42, 21, 0.06, 0.1243, false},
    {"14cfr25.562-test1", 35, 14, 0.08, 0.1554, true},
    {"14cfr25.562-test2", 44, 16, 0.09, 0.1709, false},
    {"14cfr27.562-test1", 30, 30, 0.031, 0.0622, true},
    {"14cfr27.562-test2", 42, 18.4, 0.071, 0.1419, false},
    {"14cfr29.562-test1", 30, 30, 0.031, 0.0622, true},
    {"14cfr29.562-test2", 42, 18.4, 0.071, 0.1419, false},
};

std::vector<double> sample(const Pulse& p, double dt, double t_end) {
  std::vector<double> a;
  for (int i = 0; i * dt <= t_end; ++i) a.push_back(pulse_magnitude(p, i * dt));
  return a;
}

TEST(StandardTests, EveryRowOfTheRegulationTableIsBuiltIn) {
  EXPECT_EQ(standard_tests().size(), std::size(kTable));
  for (const Row& r : kTable) {
    SCOPED_TRACE(r.key);
    const StandardTest* t = find_standard_test(r.key);
    ASSERT_NE(t, nullptr);
    EXPECT_NEAR(t->velocity_change, r.dv_ft_s * ft, 1e-12);
    EXPECT_NEAR(t->peak, r.peak_g * g, 1e-12);
    EXPECT_NEAR(t->rise_time, r.rise_s, 1e-15);
    EXPECT_NEAR(ideal_pulse_duration(*t), r.duration_s, 0.6e-4);
  }
  EXPECT_EQ(find_standard_test("14cfr25.562-test3"), nullptr);
}

TEST(StandardTests, IdealPulseMeetsVelocityChangePeakAndRiseTime) {
  const double dt = 1e-5;
  for (const Row& r : kTable) {
    SCOPED_TRACE(r.key);
    const StandardTest& t = *find_standard_test(r.key);
    const Pulse p = ideal_pulse(t, StandardYaw::none);
    const std::vector<double> a = sample(p, dt, 0.3);
    const PulseCheck c = check_pulse(t, a, dt);
    EXPECT_NEAR(c.velocity_change, r.dv_ft_s * ft, 1e-6);  // area of the sampled triangle
    EXPECT_NEAR(c.peak, r.peak_g * g, 1e-9);
    EXPECT_NEAR(c.time_of_peak, r.rise_s, dt);
    EXPECT_TRUE(c.meets_velocity_change);
    EXPECT_TRUE(c.meets_peak);
    EXPECT_TRUE(c.meets_rise_time);
    EXPECT_TRUE(c.above_envelope);
    EXPECT_NEAR(c.worst_envelope_margin, 0.0, 1e-9);  // zero before the pulse and after it
  }
}

TEST(StandardTests, EnvelopeIsTheIdealLoweredByTwoG) {
  const StandardTest& t = *find_standard_test("14cfr25.562-test2");
  // On the onset at t = 0.045 s the ideal is 16 g * 0.045 / 0.09 = 8 g; the envelope 6 g.
  EXPECT_NEAR(minimum_envelope(t, 0.045), 6 * g, 1e-9);
  EXPECT_NEAR(minimum_envelope(t, 0.09), 14 * g, 1e-9);
  EXPECT_EQ(minimum_envelope(t, 0.005), 0.0);  // ideal 0.89 g < 2 g
}

TEST(StandardTests, WeakOrLatePulsesFailTheCheck) {
  const StandardTest& t = *find_standard_test("14cfr25.562-test2");
  const double dt = 1e-5;
  // 5 % low everywhere: misses the peak and the velocity change, and dips under the envelope at
  // the peak (0.95 * 16 g = 15.2 g > 14 g, so only the minima fail, not the envelope).
  std::vector<double> low = sample(ideal_pulse(t, StandardYaw::none), dt, 0.3);
  for (double& x : low) x *= 0.95;
  const PulseCheck c1 = check_pulse(t, low, dt);
  EXPECT_FALSE(c1.meets_peak);
  EXPECT_FALSE(c1.meets_velocity_change);
  EXPECT_TRUE(c1.above_envelope);
  // The same triangle delayed by 20 ms: late peak and below the envelope during the onset.
  Pulse late = ideal_pulse(t, StandardYaw::none);
  late.start_time = 0.02;
  const PulseCheck c2 = check_pulse(t, sample(late, dt, 0.3), dt);
  EXPECT_FALSE(c2.meets_rise_time);
  EXPECT_FALSE(c2.above_envelope);
  EXPECT_TRUE(c2.meets_velocity_change);
}

TEST(StandardTests, ImpactVectorAsTheRegulationStates) {
  for (const Row& r : kTable) {
    SCOPED_TRACE(r.key);
    const StandardTest& t = *find_standard_test(r.key);
    if (r.test1) {
      // 60 deg below the longitudinal axis (25.562(b)(1): 30.3 ft/s vertical, 17.5 ft/s longitudinal
      // of 35 ft/s), no yaw; the aircraft pitched 30 deg nose down makes it vertical.
      const Pulse p = ideal_pulse(t, StandardYaw::none);
      EXPECT_NEAR(p.impact_direction.x(), std::cos(60 * deg), 1e-12);
      EXPECT_NEAR(p.impact_direction.y(), 0.0, 1e-12);
      EXPECT_NEAR(p.impact_direction.z(), -std::sin(60 * deg), 1e-12);
      const Vec3 inertial = matrix_from_euler({0.0, t.attitude_pitch, 0.0}) * p.impact_direction;
      EXPECT_NEAR(inertial.z(), -1.0, 1e-12);  // straight down: "downward vertical velocity"
      if (std::string(r.key) == "14cfr25.562-test1") {
        EXPECT_NEAR(35 * p.impact_direction.x(), 17.5, 0.05);
        EXPECT_NEAR(-35 * p.impact_direction.z(), 30.3, 0.05);
      }
    } else {
      // Horizontal, yawed 10 deg to the chosen side.
      const Pulse l = ideal_pulse(t, StandardYaw::left), rt = ideal_pulse(t, StandardYaw::right);
      EXPECT_NEAR(l.impact_direction.y(), std::sin(10 * deg), 1e-12);
      EXPECT_NEAR(rt.impact_direction.y(), -std::sin(10 * deg), 1e-12);
      EXPECT_NEAR(l.impact_direction.z(), 0.0, 1e-12);
      EXPECT_EQ(t.attitude_pitch, 0.0);
    }
  }
}

TEST(StandardTests, AircraftComesToRestWithTheIdealPulse) {
  // The integrated motion of 25.562 test 1 starting at the pulse's velocity change along the
  // impact vector: at rest at the end, having moved straight down (inertial).
  const StandardTest& t = *find_standard_test("14cfr25.562-test1");
  CrashModel m;
  m.pulse = ideal_pulse(t, StandardYaw::none);
  m.initial_attitude = matrix_from_euler({0.0, t.attitude_pitch, 0.0});
  m.initial_velocity = t.velocity_change * m.pulse.impact_direction;
  const AircraftTrajectory tr = integrate_aircraft_motion(m, 0.2);
  AircraftState s;
  evaluate_aircraft(m, tr, 0.0, s);
  EXPECT_NEAR(s.velocity.z(), -35 * ft, 1e-9);
  EXPECT_NEAR(s.velocity.x(), 0.0, 1e-9);
  evaluate_aircraft(m, tr, 0.2, s);
  EXPECT_NEAR(s.velocity.norm(), 0.0, 1e-6);
}

}  // namespace
}  // namespace seatsim
