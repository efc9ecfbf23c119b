// Issue 3: both integrators agree on the occupant problem. Second method: the same case solved by
// Adams-Moulton (the paper's) and by Dormand-Prince 5(4) at tight tolerances must give the same
// motion, to far less than the occupant's excursion.
#include <gtest/gtest.h>

#include <string>

#include "io/case.hpp"
#include "sim/compile_case.hpp"
#include "sim/run.hpp"

namespace seatsim {
namespace integrator_agreement_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace integrator_agreement_test;
namespace integrator_agreement_test {

std::string case_text(const char* integrator) {
  return std::string(R"(
name: agree
simulation: {duration: 0.12 s, output_interval: 1 ms, integrator: )") + integrator + R"(,
             tolerance: {relative: 1e-7, absolute: 1e-9}}
crash: {pulse: {shape: half_sine, peak: 6 g, duration: 0.1 s}}
occupant: {type: hybrid2_50th, settle_time: 0.2 s}
seat: {back_angle: 10 deg}
)";
}

double at_end(const ChannelTable& t, const char* name) {
  const int c = t.column(name);
  EXPECT_GE(c, 0) << name;
  return t.at(t.rows() - 1, static_cast<std::size_t>(c));
}

TEST(Integrators, AdamsMoultonAndDormandPrinceAgreeOnTheSeatedOccupant) {
  const RunOutput am = run_simulation(compile_model(parse_case(case_text("adams_moulton"), "am.yaml")));
  const RunOutput dp = run_simulation(compile_model(parse_case(case_text("dormand_prince"), "dp.yaml")));
  ASSERT_EQ(am.status, RunStatus::completed) << am.failure;
  ASSERT_EQ(dp.status, RunStatus::completed) << dp.failure;
  ASSERT_EQ(am.channels.rows(), dp.channels.rows());
  // The unbelted occupant slides forward tens of centimetres; the methods agree to 1 mm.
  for (const char* c : {"pelvis_x_m", "pelvis_z_m", "chest_x_m", "head_x_m", "head_z_m"})
    EXPECT_NEAR(at_end(am.channels, c), at_end(dp.channels, c), 1e-3) << c;
  EXPECT_GT(at_end(dp.channels, "head_x_m") - dp.channels.at(0, static_cast<std::size_t>(dp.channels.column("head_x_m"))), 0.05)
      << "the test must exercise real motion";
}

}  // namespace
}  // namespace seatsim
