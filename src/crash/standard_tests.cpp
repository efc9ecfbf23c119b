#include "crash/standard_tests.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace seatsim {
namespace {

constexpr double kFt = 0.3048;             // m, exact
constexpr double kG = kStandardGravity;    // 9.80665 m/s^2
constexpr double kDeg = kPi / 180.0;

// Test 1 geometry, the same in all four parts: the impact velocity change is downward and the
// longitudinal axis is canted 30 deg nose down to the horizontal, i.e. 60 deg above the impact
// vector, wings level (25.562(b)(1) [V]; 23.562(b)(1) "horizontal plane of the airplane pitched
// up 60 degrees ... relative to the impact vector" [V]; 27.562(b)(1) "longitudinal axis is canted
// upward 60 deg with respect to the impact velocity vector" [V]; 29.562 as 27 [R]). In aircraft
// axes the impact vector is therefore 60 deg below x (components 30.3 ft/s vertical, 17.5 ft/s
// longitudinal for 25.562, criteria.md 5.1 [V]).
constexpr double kTest1Elevation = -60.0 * kDeg;
constexpr double kTest1Pitch = 30.0 * kDeg;  // nose down: the impact vector is then vertical
// Test 2: longitudinal axis horizontal, yawed 10 deg left or right (criteria.md 5.1 [V] for 23,
// 25 and 27; 29 as 27 [R]).
constexpr double kTest2Yaw = 10.0 * kDeg;

// All numbers: /work/shared/reference/criteria.md section 5.1, table "Table of test conditions"
// (copied here with the paragraph of the regulation and the reference's verification tag).
constexpr std::array<StandardTest, 8> kTests{{
    {"14cfr23.562-test1-first-row", "14 CFR 23.562(b)(1), test 1 (downward, 60 deg pitch), first-row seats",
     31 * kFt, 19 * kG, 0.05, kTest1Elevation, kTest1Pitch, 0.0,
     "14 CFR 23.562(b)(1): dV >= 31 ft/s, >= 19 g in <= 0.05 s (first row), pitched up 60 deg to the impact "
     "vector, no yaw [V] (criteria.md 5.1)",
     false},
    {"14cfr23.562-test1-other-rows", "14 CFR 23.562(b)(1), test 1 (downward, 60 deg pitch), other seats",
     31 * kFt, 15 * kG, 0.06, kTest1Elevation, kTest1Pitch, 0.0,
     "14 CFR 23.562(b)(1): dV >= 31 ft/s, >= 15 g in <= 0.06 s (seats other than the first row) [V] "
     "(criteria.md 5.1)",
     false},
    {"14cfr23.562-test2-first-row", "14 CFR 23.562(b)(2), test 2 (longitudinal, 10 deg yaw), first-row seats",
     42 * kFt, 26 * kG, 0.05, 0.0, 0.0, kTest2Yaw,
     "14 CFR 23.562(b)(2): dV >= 42 ft/s [V], yaw 10 deg [V]; 26 g in <= 0.05 s (first row) [P] (quoted by "
     "EASA MOC VTOL.2270(b)(1); the 23.562 text read was cut before them; criteria.md 5.1)",
     true},
    {"14cfr23.562-test2-other-rows", "14 CFR 23.562(b)(2), test 2 (longitudinal, 10 deg yaw), other seats",
     42 * kFt, 21 * kG, 0.06, 0.0, 0.0, kTest2Yaw,
     "14 CFR 23.562(b)(2): dV >= 42 ft/s [V], yaw 10 deg [V]; 21 g in <= 0.06 s (other seats) [P] "
     "(criteria.md 5.1)",
     true},
    {"14cfr25.562-test1", "14 CFR 25.562(b)(1), test 1 (downward, longitudinal axis 30 deg nose down)",
     35 * kFt, 14 * kG, 0.08, kTest1Elevation, kTest1Pitch, 0.0,
     "14 CFR 25.562(b)(1): downward dV >= 35 ft/s, >= 14 g in <= 0.08 s, longitudinal axis canted down "
     "30 deg, wings level [V] (criteria.md 5.1)",
     false},
    {"14cfr25.562-test2", "14 CFR 25.562(b)(2), test 2 (forward, 10 deg yaw)",
     44 * kFt, 16 * kG, 0.09, 0.0, 0.0, kTest2Yaw,
     "14 CFR 25.562(b)(2): forward dV >= 44 ft/s, >= 16 g in <= 0.09 s, yawed 10 deg, wings level [V] "
     "(criteria.md 5.1)",
     false},
    {"14cfr27.562-test1", "14 CFR 27.562(b)(1), test 1 (downward, longitudinal axis 60 deg up from the impact vector)",
     30 * kFt, 30 * kG, 0.031, kTest1Elevation, kTest1Pitch, 0.0,
     "14 CFR 27.562(b)(1): downward dV >= 30 ft/s, 30 g within 0.031 s, longitudinal axis canted up 60 deg "
     "to the impact vector [V] (criteria.md 5.1, faraim.org 2014 ed.)",
     false},
    {"14cfr27.562-test2", "14 CFR 27.562(b)(2), test 2 (forward, 10 deg yaw)",
     42 * kFt, 18.4 * kG, 0.071, 0.0, 0.0, kTest2Yaw,
     "14 CFR 27.562(b)(2): dV >= 42 ft/s and 10 deg yaw [V]; 18.4 g in <= 0.071 s [R] (consistent with the "
     "isosceles triangle, criteria.md 5.1/5.2)",
     true},
}};

// Part 29 repeats Part 27's conditions (criteria.md 5.1: "29 tests 1, 2: as Part 27", all [R]).
constexpr std::array<StandardTest, 2> kPart29{{
    {"14cfr29.562-test1", "14 CFR 29.562(b)(1), test 1 (as 27.562(b)(1))", 30 * kFt, 30 * kG, 0.031,
     kTest1Elevation, kTest1Pitch, 0.0,
     "14 CFR 29.562(b)(1): as 27.562(b)(1), 30 ft/s, 30 g within 0.031 s [R] (criteria.md 5.1)", true},
    {"14cfr29.562-test2", "14 CFR 29.562(b)(2), test 2 (as 27.562(b)(2))", 42 * kFt, 18.4 * kG, 0.071, 0.0, 0.0,
     kTest2Yaw, "14 CFR 29.562(b)(2): as 27.562(b)(2), 42 ft/s, 18.4 g in <= 0.071 s, 10 deg yaw [R] (criteria.md 5.1)",
     true},
}};

const std::array<StandardTest, 10>& all_tests() {
  static const std::array<StandardTest, 10> all = [] {
    std::array<StandardTest, 10> a{};
    std::copy(kTests.begin(), kTests.end(), a.begin());
    std::copy(kPart29.begin(), kPart29.end(), a.begin() + kTests.size());
    return a;
  }();
  return all;
}

}  // namespace

std::span<const StandardTest> standard_tests() { return all_tests(); }

const StandardTest* find_standard_test(std::string_view key) {
  for (const auto& t : all_tests())
    if (t.key == key) return &t;
  return nullptr;
}

std::vector<std::string> standard_test_keys() {
  std::vector<std::string> k;
  for (const auto& t : all_tests()) k.emplace_back(t.key);
  return k;
}

double ideal_pulse_duration(const StandardTest& t) { return 2.0 * t.velocity_change / t.peak; }

Pulse ideal_pulse(const StandardTest& t, StandardYaw yaw) {
  PulseSpec s;
  s.shape = PulseShape::triangle;
  s.peak = t.peak;
  s.velocity_change = t.velocity_change;
  s.rise_time = t.rise_time;
  s.elevation = t.impact_elevation;
  s.azimuth = yaw == StandardYaw::left ? t.yaw : yaw == StandardYaw::right ? -t.yaw : 0.0;
  return make_pulse(s);
}

double minimum_envelope(const StandardTest& t, double time) {
  const Pulse ideal = ideal_pulse(t, StandardYaw::none);
  return std::max(0.0, pulse_magnitude(ideal, time) - kEnvelopeMarginG * kG);
}

PulseCheck check_pulse(const StandardTest& t, std::span<const double> a, double dt) {
  PulseCheck c;
  c.worst_envelope_margin = a.empty() ? 0.0 : a[0] - minimum_envelope(t, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double time = static_cast<double>(i) * dt;
    if (i > 0) c.velocity_change += 0.5 * (a[i - 1] + a[i]) * dt;
    if (a[i] > c.peak) {
      c.peak = a[i];
      c.time_of_peak = time;
    }
    c.worst_envelope_margin = std::min(c.worst_envelope_margin, a[i] - minimum_envelope(t, time));
  }
  // A relative 1e-9 allows for rounding in the sampled data, nothing more.
  c.meets_velocity_change = c.velocity_change >= t.velocity_change * (1 - 1e-9);
  c.meets_peak = c.peak >= t.peak * (1 - 1e-9);
  c.meets_rise_time = c.time_of_peak <= t.rise_time * (1 + 1e-9);
  c.above_envelope = c.worst_envelope_margin >= -1e-9 * t.peak;
  return c;
}

}  // namespace seatsim
