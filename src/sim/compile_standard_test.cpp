// crash.standard: a 14 CFR xx.562 dynamic test (src/crash/standard_tests.cpp) in place of the
// pulse and the initial attitude of the case.
#include "crash/standard_tests.hpp"
#include "math/rotation.hpp"
#include "sim/compile_case.hpp"

namespace seatsim {

namespace {

// The keys a standard test sets.
constexpr const char* kStandardTestKeys[] = {
    "crash.pulse.shape",           "crash.pulse.peak",
    "crash.pulse.duration",        "crash.pulse.velocity_change",
    "crash.pulse.rise_time",       "crash.pulse.fall_time",
    "crash.pulse.direction.azimuth", "crash.pulse.direction.elevation",
    "crash.initial_attitude.yaw",  "crash.initial_attitude.pitch",
    "crash.initial_attitude.roll"};

}  // namespace

// (Checked before the pulse is compiled, so the message names the conflict.)
void check_standard_test_keys(const Case& c) {
  if (!c.present("crash.standard")) {
    if (c.present("crash.standard_yaw")) c.fail("crash.standard_yaw", "needs crash.standard");
    return;
  }
  for (const char* k : kStandardTestKeys)
    if (c.node(k).given) c.fail(k, "is set by crash.standard; remove one of the two");
}

void omit_standard_test_keys(Case& c) {
  if (!c.present("crash.standard")) return;
  for (const char* k : kStandardTestKeys) c.node(k).present = false;
}

void compile_standard_test(const Case& c, CrashModel& m) {
  if (!c.present("crash.standard")) return;
  const StandardTest* t = find_standard_test(c.text("crash.standard"));
  if (t == nullptr) c.fail("crash.standard", "unknown standard test");  // the schema's choices prevent it
  StandardYaw yaw = StandardYaw::none;
  if (t->yaw != 0.0) {
    if (!c.present("crash.standard_yaw"))
      c.fail("crash.standard", "test 2 needs crash.standard_yaw: left or right (the regulation takes the worse side)");
    yaw = c.text("crash.standard_yaw") == "left" ? StandardYaw::left : StandardYaw::right;
  } else if (c.present("crash.standard_yaw")) {
    c.fail("crash.standard_yaw", "applies to test 2 only (test 1 has no yaw)");
  }
  m.pulse = ideal_pulse(*t, yaw);
  m.pulse.start_time = c.number("crash.pulse.start_time");
  m.initial_attitude = matrix_from_euler({0.0, t->attitude_pitch, 0.0});
}

void add_standard_test_assumptions(const Case& c, Model& m) {
  if (!c.present("crash.standard")) return;
  const StandardTest* t = find_standard_test(c.text("crash.standard"));
  if (t != nullptr && t->recalled) m.assumptions.push_back({"crash.standard", std::string(t->key), std::string(t->source)});
}

}  // namespace seatsim
