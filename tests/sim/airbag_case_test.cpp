// cabin.airbags in a run: an unbelted occupant thrown forward by a 16 g sled pulse meets an
// inflatable restraint deployed at 40 ms in front of the head. Checks: the bag's channel is zero
// before the trigger and the head's bag contact begins after it; the bag force stays within the
// sum of the recorded pair peaks; the bag stops the head short of the bulkhead it would otherwise
// strike (the head never reaches it, HIC below the bare strike's). A bag triggered after the head
// has passed its face gives the head no force and the run says so (warning).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "io/case.hpp"
#include "sim/compile_case.hpp"
#include "sim/run.hpp"

namespace seatsim {
namespace airbag_case_test {

const char* kStrike = R"(
name: airbag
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
)";

const char* kBag = R"(
  airbags:
    - name: bag
      point: [0.40 m, 0, 0.75 m]
      normal: [-1, 0, 0]
      u_axis: [0, 1, 0]
      size: {u: 0.5 m, v: 0.5 m}
      trigger_time: TRIGGER
      force_deflection: {units: [mm, N], points: [[20, 1000], [60, 4000], [100, 20000]]}
)";

RunOutput run_case(const std::string& trigger) {
  std::string text = kStrike;
  if (!trigger.empty()) {
    std::string bag = kBag;
    bag.replace(bag.find("TRIGGER"), 7, trigger);
    text += bag;
  }
  return run_simulation(compile_model(parse_case(text, "airbag.yaml")));
}

std::size_t column(const ChannelTable& t, const std::string& name) {
  const auto it = std::find(t.names.begin(), t.names.end(), name);
  EXPECT_NE(it, t.names.end()) << name;
  return static_cast<std::size_t>(it - t.names.begin());
}

double column_max(const ChannelTable& t, const std::string& name) {
  const std::size_t c = column(t, name), w = t.names.size();
  double m = 0.0;
  for (std::size_t r = 0; r * w < t.values.size(); ++r) m = std::max(m, t.values[r * w + c]);
  return m;
}

TEST(AirbagCase, HeadMeetsTheDeployedBagAfterItsTrigger) {
  const double trigger = 0.04;
  const RunOutput bare = run_case("");
  const RunOutput bag = run_case("40 ms");
  ASSERT_EQ(bare.status, RunStatus::completed) << bare.failure;
  ASSERT_EQ(bag.status, RunStatus::completed) << bag.failure;
  const ChannelTable& t = bag.channels;
  const std::size_t w = t.names.size(), time = column(t, "time_s"), force = column(t, "airbag_bag_normal_N");
  column(t, "airbag_bag_friction_N");
  double peak = 0.0;
  for (std::size_t r = 0; r * w < t.values.size(); ++r) {
    const double f = t.values[r * w + force];
    if (t.values[r * w + time] < trigger) {
      EXPECT_EQ(f, 0.0) << "bag force before its trigger at t = " << t.values[r * w + time];
    }
    peak = std::max(peak, f);
  }
  double head_start = -1.0, sum_of_peaks = 0.0;
  for (const auto& c : bag.summary["contacts"]) {
    if (c["plane"] != "bag") continue;
    EXPECT_GE(c["t_first_s"].get<double>(), trigger);
    sum_of_peaks += c["peak_force_N"].get<double>();
    if (c["surface"] == "head" && head_start < 0.0) head_start = c["t_first_s"].get<double>();
    EXPECT_NE(c["surface"], "pelvis") << "the bag acts on head, neck, chest and arms only";
  }
  ASSERT_GT(head_start, trigger) << bag.summary["contacts"].dump();
  EXPECT_GT(peak, 1000.0);
  EXPECT_LE(peak, sum_of_peaks * (1 + 1e-12));
  // Without the bag the head strikes the bulkhead; with it, it never reaches it.
  bool bare_strike = false, bag_strike = false;
  for (const auto& c : bare.summary["contacts"]) bare_strike |= c["surface"] == "head" && c["plane"] == "bulkhead";
  for (const auto& c : bag.summary["contacts"]) bag_strike |= c["surface"] == "head" && c["plane"] == "bulkhead";
  EXPECT_TRUE(bare_strike);
  EXPECT_FALSE(bag_strike);
  EXPECT_LT(column_max(bag.channels, "head_x_m"), column_max(bare.channels, "head_x_m") - 0.1);
  EXPECT_LT(bag.summary["injury"]["hic"].get<double>(), bare.summary["injury"]["hic"].get<double>());
  EXPECT_TRUE(bag.summary["warnings"].empty()) << bag.summary["warnings"].dump();
  EXPECT_EQ(bag.model["airbags"][0]["trigger_time_s"].get<double>(), trigger);
}

TEST(AirbagCase, TriggeredAfterTheHeadPassedItsFaceGivesTheHeadNoForce) {
  const RunOutput late = run_case("0.1 s");
  ASSERT_EQ(late.status, RunStatus::completed) << late.failure;
  for (const auto& c : late.summary["contacts"]) EXPECT_FALSE(c["surface"] == "head" && c["plane"] == "bag");
  bool warned = false;
  for (const auto& wn : late.summary["warnings"])
    warned |= wn.get<std::string>().find("the head was past the face of airbag 'bag'") != std::string::npos;
  EXPECT_TRUE(warned) << late.summary["warnings"].dump();
}

}  // namespace airbag_case_test
}  // namespace seatsim
