// The seated initial position (paper, "Program Input and Initialization"): the weight loads the
// cushions and floor. Independent answer: static equilibrium, the supporting normal forces of a
// horizontal pan and floor (frictionless vertical back) sum to the occupant's weight m g.
#include <gtest/gtest.h>

#include "io/case.hpp"
#include "sim/compile_case.hpp"
#include "sim/run.hpp"

namespace seatsim {
namespace {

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

}  // namespace
}  // namespace seatsim
