#pragma once
// The dynamic seat tests of 14 CFR 23.562, 25.562, 27.562 and 29.562 as named, built-in crash
// conditions: the regulation's minimum velocity change, minimum peak floor deceleration and
// maximum time to peak, the orientation of the impact vector, the ideal triangular pulse that
// meets the three minima exactly, and the minimum envelope a test (or simulated) pulse must stay
// above. Numbers and their paragraphs: src/crash/standard_tests.cpp and docs/crash.md.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "crash/pulse.hpp"

namespace seatsim {

enum class StandardYaw { none, left, right };

struct StandardTest {
  std::string_view key;          // case-file name, e.g. "14cfr25.562-test2"
  std::string_view title;        // "14 CFR 25.562(b)(2), test 2 (longitudinal)"
  double velocity_change = 0.0;  // m/s, minimum (the ideal pulse's area)
  double peak = 0.0;             // m/s^2, minimum peak floor deceleration
  double rise_time = 0.0;        // s, maximum time from impact to the peak
  // Orientation as the regulation states it: test 1 loads downward with the aircraft's
  // longitudinal axis canted 30 deg nose down (impact vector 60 deg below the longitudinal
  // axis); test 2 is horizontal with the aircraft yawed 10 deg.
  double impact_elevation = 0.0;  // rad, impact vector in aircraft axes (-60 deg for test 1)
  double attitude_pitch = 0.0;    // rad, aircraft pitch (positive nose down) so the vector is vertical
  double yaw = 0.0;               // rad, magnitude of the yaw (side chosen by the user)
  std::string_view source;        // paragraph and verification tag of every number above
  bool recalled = false;          // some number is [R] in the reference: listed in assumptions
};

// Every built-in test, in a fixed order.
std::span<const StandardTest> standard_tests();
// The test named `key`, or nullptr.
const StandardTest* find_standard_test(std::string_view key);
std::vector<std::string> standard_test_keys();

// Duration of the ideal triangle, 2 dV / G (criteria.md 5.2).
double ideal_pulse_duration(const StandardTest& t);
// The ideal triangular pulse: 0 to the minimum peak at the maximum rise time, then linearly to 0
// at 2 dV / G, so its area is exactly the minimum velocity change; impact vector of the test,
// yawed to `yaw` (left: towards +y, aircraft axes; right: towards -y).
Pulse ideal_pulse(const StandardTest& t, StandardYaw yaw);

// Minimum envelope (criteria.md 5.2, [R]): the ideal triangle lowered by kEnvelopeMargin, not
// below zero. A pulse "stays above the envelope" when it is at or above it at every sample.
inline constexpr double kEnvelopeMarginG = 2.0;  // g; [R] "a parallel line ~2 g below the ideal"
double minimum_envelope(const StandardTest& t, double time);

// What a pulse (sampled at uniform interval dt from the impact) delivers, against the rule.
struct PulseCheck {
  double velocity_change = 0.0;  // m/s, trapezoidal integral of the samples
  double peak = 0.0;             // m/s^2
  double time_of_peak = 0.0;     // s, first sample at the peak
  bool meets_velocity_change = false, meets_peak = false, meets_rise_time = false;
  bool above_envelope = false;   // every sample >= minimum_envelope
  double worst_envelope_margin = 0.0;  // m/s^2, min over samples of (sample - envelope)
};
PulseCheck check_pulse(const StandardTest& t, std::span<const double> samples, double dt);

}  // namespace seatsim
