// Cabin planes: an unbelted occupant thrown forward strikes a padded bulkhead; the strike is a
// contact event (head surface, bulkhead, impact speed) and the HIC over its interval is computed.
// Independent check of the impact speed: before the strike the head moves freely relative to the
// decelerating sled, so its approach speed cannot exceed the sled's velocity change (2AT/pi).
#include <gtest/gtest.h>

#include "io/case.hpp"
#include "sim/compile_case.hpp"
#include "sim/run.hpp"

namespace seatsim {
namespace cabin_strike_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace cabin_strike_test;
namespace cabin_strike_test {

const char* kCase = R"(
name: strike
simulation: {duration: 0.125 s, integrator: dormand_prince}
crash: {pulse: {shape: half_sine, peak: 16 g, duration: 0.1 s}}
occupant: {settle_time: 0.1 s}
seat: {back_angle: 10 deg}
cabin:
  planes:
    - name: bulkhead
      point: [0.75 m, 0, 0.8 m]
      normal: [-1, 0, 0]
      u_axis: [0, 1, 0]
      size: {u: 1 m, v: 0.6 m}
      force_deflection: {units: [mm, N], points: [[5, 500], [20, 3000], [30, 20000]]}
    - {name: ceiling, point: [0, 0, 1.2 m], normal: [0, 0, -1], record_only: true}
)";

TEST(CabinStrike, HeadStrikeIsRecordedAndHicComputedOverIt) {
  const RunOutput out = run_simulation(compile_model(parse_case(kCase, "strike.yaml")));
  ASSERT_EQ(out.status, RunStatus::completed) << out.failure;
  const auto& s = out.summary;
  bool head_strike = false;
  for (const auto& c : s["contacts"]) {
    if (c["surface"] != "head" || c["plane"] != "bulkhead") continue;
    head_strike = true;
    const double v = c["normal_velocity_m_s"].get<double>();
    EXPECT_GT(v, 1.0);
    EXPECT_LT(v, 2 * 16 * kStandardGravity * 0.1 / kPi * 1.5);  // bounded by the sled's velocity change (+ rotation)
    EXPECT_GT(c["peak_force_N"].get<double>(), 0.0);
  }
  EXPECT_TRUE(head_strike) << s["contacts"].dump();
  ASSERT_TRUE(s["injury"].contains("hic_contact")) << s["injury"].dump();
  EXPECT_GT(s["injury"]["hic_contact"].get<double>(), 0.0);
  EXPECT_LE(s["injury"]["hic_contact"].get<double>(), s["injury"]["hic"].get<double>() * (1 + 1e-12));
}

TEST(CabinStrike, OccupantStartingInsideAPlaneIsABadCase) {
  std::string text = kCase;
  text.replace(text.find("0.75 m, 0, 0.8 m"), 16, "0.05 m, 0, 0.8 m");  // through the head
  try {
    compile_model(parse_case(text, "strike.yaml"));
    FAIL() << "expected a CaseError";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("starts"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("inside cabin plane 'bulkhead'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace seatsim

namespace seatsim {
namespace cabin_strike_test {

// injury.si_until (the paper reported SI at 0.15 s): the Gadd integral of a non-negative signal
// can only grow with its upper limit, and stops at the given time.
TEST(InjuryOptions, SeverityIndexUntilAGivenTime) {
  std::string text = kCase;
  const RunOutput full = run_simulation(compile_model(parse_case(text, "strike.yaml")));
  text += "injury: {si_until: 0.09 s}\n";
  const RunOutput part = run_simulation(compile_model(parse_case(text, "strike.yaml")));
  ASSERT_EQ(part.status, RunStatus::completed);
  const double a = part.summary["injury"]["si_head"].get<double>(), b = full.summary["injury"]["si_head"].get<double>();
  EXPECT_GT(a, 0.0);
  EXPECT_LT(a, b);  // the strike at about 0.1 s is excluded
}

}  // namespace
}  // namespace seatsim
