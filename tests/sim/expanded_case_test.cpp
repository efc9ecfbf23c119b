// `seatsim show` prints the expanded case (every key with its value, in SI): it must parse back to
// the same model for every example case, crash.standard ones included (their pulse and attitude
// keys are the standard's, so the expansion leaves them out: omit_standard_test_keys).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "io/case.hpp"
#include "sim/compile_case.hpp"

namespace seatsim {
namespace expanded_case_test {

std::vector<std::filesystem::path> example_cases() {
  std::vector<std::filesystem::path> cases;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SEATSIM_SOURCE_DIR) + "/cases"))
    if (e.path().extension() == ".yaml" && e.path().stem().string().find("-sweep") == std::string::npos)
      cases.push_back(e.path());
  std::sort(cases.begin(), cases.end());
  return cases;
}

std::string shown(const std::filesystem::path& file) {
  Case c = load_case(file);
  omit_standard_test_keys(c);
  return expanded_yaml(c);
}

TEST(ExpandedCase, EveryExampleParsesBackToTheSamePulseAndAttitude) {
  const auto cases = example_cases();
  ASSERT_GE(cases.size(), 12u);
  int standard = 0;
  for (const auto& file : cases) {
    SCOPED_TRACE(file.filename().string());
    const Case original = load_case(file);
    standard += original.present("crash.standard") ? 1 : 0;
    const std::string text = shown(file);
    Case back;
    ASSERT_NO_THROW(back = parse_case(text, "expanded.yaml"));
    const Model a = compile_model(original);
    Model b;
    ASSERT_NO_THROW(b = compile_model(back));
    const Pulse &p = a.crash.pulse, &q = b.crash.pulse;
    EXPECT_EQ(p.shape, q.shape);
    EXPECT_EQ(p.peak, q.peak);
    EXPECT_EQ(p.duration, q.duration);
    EXPECT_EQ(p.rise_time, q.rise_time);
    EXPECT_EQ(p.fall_time, q.fall_time);
    EXPECT_EQ(p.start_time, q.start_time);
    EXPECT_EQ(p.impact_direction, q.impact_direction);
    EXPECT_EQ(a.crash.initial_attitude, b.crash.initial_attitude);
    EXPECT_EQ(a.crash.initial_velocity, b.crash.initial_velocity);
    EXPECT_EQ(a.sim.duration, b.sim.duration);
    // Expanding the expanded case changes nothing but the file name in its first line.
    omit_standard_test_keys(back);
    std::string again = expanded_yaml(back);
    EXPECT_EQ(text.substr(text.find('\n')), again.substr(again.find('\n')));
  }
  EXPECT_GE(standard, 7);  // the part2x cases
}

}  // namespace expanded_case_test
}  // namespace seatsim
