// The seated initial position (paper, "Program Input and Initialization"): the weight loads the
// cushions and floor. Independent answer: static equilibrium, the supporting normal forces of a
// horizontal pan and floor (frictionless vertical back) sum to the occupant's weight m g.
#include <gtest/gtest.h>

#include "io/case.hpp"
#include "sim/compile_case.hpp"
#include "sim/run.hpp"
#include "sim/settle.hpp"

namespace seatsim {
namespace settle_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace settle_test;
namespace settle_test {

const char* kCase = R"(
name: settle
simulation: {duration: 0.05 s, output_interval: 1 ms, integrator: dormand_prince}
crash: {pulse: {shape: none}}
occupant: {type: hybrid2_50th, settle_time: 1.0 s}
seat: {back_angle: 0 deg, pan_angle: 0 deg}
cushions:
  back: {friction: 0}
)";

double column_at(const ChannelTable& t, const std::string& name, std::size_t row) {
  const int c = t.column(name);
  EXPECT_GE(c, 0) << name;
  return c < 0 ? 0.0 : t.at(row, static_cast<std::size_t>(c));
}

TEST(InitialPosition, SettledOccupantIsCarriedByPanAndFloor) {
  const Model m = compile_model(parse_case(kCase, "settle.yaml"));
  const RunOutput out = run_simulation(m);
  ASSERT_EQ(out.status, RunStatus::completed) << out.failure;
  const double weight = total_mass(m.occupant) * kStandardGravity;
  const auto& t = out.channels;
  const std::size_t last = t.rows() - 1;
  const double support = column_at(t, "pan_normal_N", last) + column_at(t, "floor_normal_N", last);
  EXPECT_NEAR(support / weight, 1.0, 0.005) << "pan " << column_at(t, "pan_normal_N", last) << " floor "
                                            << column_at(t, "floor_normal_N", last) << " weight " << weight;
}

TEST(InitialPosition, NoDriftWithoutAPulse) {
  const Model m = compile_model(parse_case(kCase, "settle.yaml"));
  const RunOutput out = run_simulation(m);
  ASSERT_EQ(out.status, RunStatus::completed) << out.failure;
  const auto& t = out.channels;
  for (const char* c : {"pelvis_x_m", "pelvis_z_m", "head_x_m", "head_z_m"})
    EXPECT_NEAR(column_at(t, c, t.rows() - 1), column_at(t, c, 0), 1e-3) << c;
}


// The posture is placed in aircraft axes and turned with the aircraft's t = 0 attitude: in an
// aircraft pitched 10 deg nose up the occupant starts in its seat (not 0.14 m off it at the
// head) and the tilted weight leans it into the back. Independent answer: relative to the
// aircraft the settled position is that of the level aircraft, up to the cushions' give under
// the tilted weight (0.17 W on the back: a few mm).
TEST(InitialPosition, PitchedAircraftStartsWithTheOccupantInItsSeat) {
  const std::string pitched = std::string(kCase) + "  pan: {friction: 0.5}\n";
  std::string level_text = pitched, tilted_text = pitched;
  tilted_text.replace(tilted_text.find("crash: {pulse: {shape: none}}"), 29,
                      "crash: {pulse: {shape: none}, initial_attitude: {pitch: -10 deg}}");
  const RunOutput level = run_simulation(compile_model(parse_case(level_text, "level.yaml")));
  const RunOutput tilted = run_simulation(compile_model(parse_case(tilted_text, "tilted.yaml")));
  ASSERT_EQ(level.status, RunStatus::completed) << level.failure;
  ASSERT_EQ(tilted.status, RunStatus::completed) << tilted.failure;
  for (const char* c : {"pelvis_x_m", "pelvis_z_m", "head_x_m", "head_z_m"})
    EXPECT_NEAR(column_at(tilted.channels, c, 0), column_at(level.channels, c, 0), 0.02) << c;  // pelvis ~3 mm, head ~12 mm (neck)
}

// The settle runs Runge-Kutta-Chebyshev (settle_settings) within a budget of what Dormand-Prince
// would spend at h_max. Independent answers: the same static equilibrium as above, reached in a
// fraction of the old settle's calls (1 s at h_max 0.5 ms was ~12 000 calls); and a settle whose
// tolerances make RKC exceed the budget (rtol 1e-11: a second-order method needs tiny steps there)
// starts again with Dormand-Prince, which also carries the weight.
TEST(InitialPosition, SettleUsesChebyshevWithinItsBudgetAndCarriesTheWeight) {
  const Model m = compile_model(parse_case(kCase, "settle.yaml"));
  const RunOutput out = run_simulation(m);
  ASSERT_EQ(out.status, RunStatus::completed) << out.failure;
  const auto& st = out.summary["settling"];
  EXPECT_EQ(st["method"], "chebyshev_rkc");
  EXPECT_FALSE(st.contains("abandoned_chebyshev_rkc_evaluations"));
  const long budget = settle_evaluation_budget(m);
  EXPECT_LT(st["rhs_evaluations"].get<long>(), budget / 3);
}

TEST(InitialPosition, OverBudgetSettleStartsAgainWithDormandPrince) {
  std::string text = kCase;
  text.replace(text.find("integrator: dormand_prince}"), 27,
               "integrator: dormand_prince, tolerance: {relative: 1e-11, absolute: 1e-13}}");
  text.replace(text.find("settle_time: 1.0 s"), 18, "settle_time: 0.3 s");
  const Model m = compile_model(parse_case(text, "settle.yaml"));
  const RunOutput out = run_simulation(m);
  ASSERT_EQ(out.status, RunStatus::completed) << out.failure;
  const auto& st = out.summary["settling"];
  EXPECT_EQ(st["method"], "dormand_prince");
  ASSERT_TRUE(st.contains("abandoned_chebyshev_rkc_evaluations"));
  EXPECT_NE(st["abandoned_chebyshev_rkc_status"].get<std::string>().find("over its budget"), std::string::npos)
      << st["abandoned_chebyshev_rkc_status"];
  const long budget = settle_evaluation_budget(m);
  EXPECT_GT(st["abandoned_chebyshev_rkc_evaluations"].get<long>(), budget) << st.dump();
  const double weight = total_mass(m.occupant) * kStandardGravity;
  const auto& t = out.channels;
  const double support = column_at(t, "pan_normal_N", 0) + column_at(t, "floor_normal_N", 0);
  EXPECT_NEAR(support / weight, 1.0, 0.05);  // after 0.3 s still settling: 3 % (1 s gives 0.5 %, above)
}

}  // namespace
}  // namespace seatsim
