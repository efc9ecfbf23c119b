// Numerical convergence of the default case (issue 8, item 5): for cami-sled, tightening the
// error tolerance tenfold changes every peak of summary.json by less than 1 %, and both
// integrators agree to 1 %. Independent answers: the same model solved at a tenfold tighter
// tolerance, and by a second method (Dormand-Prince, one-step, against Adams-Moulton, multistep;
// docs/integrators.md). The one documented exception (docs/validation.md "Numerical
// convergence"): femur compression left, a 225 N peak of a near-zero force in the rebound, held
// here to 5 %. It is chaotic at round-off: with the absolute tolerance moved by 1e-12 relative
// (20 runs, k * 1e-12, k = 1..20) Dormand-Prince at 1e-6 gives 216.0-229.9 N before the FSAL
// reuse of accept5 and 216.3-229.1 N after it (2-3 of 20 beyond 2 % of the 1e-7 value); the
// case's own 1e-6 then gave 226.5 N before and 215.9 N after (4.3 % from 1e-7's 225.5 N).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <string>

#include "io/case.hpp"
#include "sim/compile_case.hpp"
#include "sim/run.hpp"

namespace seatsim {
namespace convergence_test {

// Every number of summary.json's peaks, restraint.peak_tension_N and injury, by key path; times
// (keys ending in _s: where a peak is, not how large) and the filter classes are left out.
void collect(const nlohmann::ordered_json& j, const std::string& path, std::map<std::string, double>& out) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items())
      if (k != "cfc" && k != "dri_cfc" && !(k.size() > 2 && k.compare(k.size() - 2, 2, "_s") == 0))
        collect(v, path + "/" + k, out);
  } else if (j.is_number()) {
    out[path] = j.get<double>();
  }
}

std::map<std::string, double> peaks(const Model& base, const std::string& integrator, double rtol,
                                    const RunOptions& options = {}, RunOutput* kept = nullptr) {
  Model m = base;
  m.sim.integrator = integrator;
  m.sim.rtol = rtol;
  m.sim.atol = rtol / 100.0;  // the case's ratio (docs/validation.md)
  RunOutput out = run_simulation(m, options);
  EXPECT_EQ(out.status, RunStatus::completed) << integrator << " " << rtol << ": " << out.failure;
  std::map<std::string, double> p;
  collect(out.summary["peaks"], "/peaks", p);
  collect(out.summary["restraint"]["peak_tension_N"], "/restraint/peak_tension_N", p);
  collect(out.summary["injury"], "/injury", p);
  if (kept) *kept = std::move(out);
  return p;
}

void expect_within(const std::map<std::string, double>& a, const std::map<std::string, double>& b,
                   const std::string& what, double tolerance = 0.01, double femur_left_tolerance = 0.05) {
  ASSERT_EQ(a.size(), b.size()) << what;
  ASSERT_GT(a.size(), 30u) << "every peak of summary.json";
  for (const auto& [key, x] : a) {
    const double y = b.at(key);
    const double scale = std::max(std::abs(x), std::abs(y));
    if (scale == 0.0) continue;
    const double limit = key == "/injury/femur_compression_l_N" ? femur_left_tolerance : tolerance;
    EXPECT_LE(std::abs(x - y) / scale, limit) << what << " " << key << ": " << x << " vs " << y;
  }
}

// The case runs Adams-Moulton (the paper's method and the program's default,
// cases/cami-sled.yaml); Dormand-Prince, which the certification cases run, is held to the same
// check.
TEST(Convergence, CamiSledPeaksWithinOnePercentOnTighteningAndBetweenIntegrators) {
  const Model m = compile_model(load_case(std::string(SEATSIM_SOURCE_DIR) + "/cases/cami-sled.yaml"));
  ASSERT_EQ(m.sim.integrator, "adams_moulton");
  ASSERT_EQ(m.sim.rtol, 1e-6);
  const auto am6 = peaks(m, "adams_moulton", 1e-6);
  const auto am7 = peaks(m, "adams_moulton", 1e-7);
  const auto dp6 = peaks(m, "dormand_prince", 1e-6);
  const auto dp7 = peaks(m, "dormand_prince", 1e-7);
  expect_within(am6, am7, "Adams-Moulton 1e-6 -> 1e-7");
  expect_within(dp6, dp7, "Dormand-Prince 1e-6 -> 1e-7");
  expect_within(am7, dp7, "Adams-Moulton vs Dormand-Prince at 1e-7");
}

// The 20 kHz injury record from the interpolated stage outputs (run.cpp CrashSystem; Dormand-
// Prince: its continuous extension, Adams-Moulton: the cubic through its accepted points,
// integrate/adams_moulton.hpp) against a second method: the whole system evaluated at every
// sample's interpolated state, each method against its own. The interpolants' error is O(h^4)
// (stage_outputs_test.cpp): every figure agrees far inside the 1 % the tolerance study allows.
// The steps are the same (the outputs do not feed back), so channels.csv, whose rows are
// evaluated either way, is the same bit for bit.
class InjuryRecord : public ::testing::TestWithParam<std::string> {};

TEST_P(InjuryRecord, StageInterpolatedAgreesWithEvaluatedSamples) {
  const Model m = compile_model(load_case(std::string(SEATSIM_SOURCE_DIR) + "/cases/cami-sled.yaml"));
  RunOptions evaluated;
  evaluated.evaluate_injury_samples = true;
  RunOutput a, b;
  const auto interpolated_peaks = peaks(m, GetParam(), m.sim.rtol, {}, &a);
  const auto evaluated_peaks = peaks(m, GetParam(), m.sim.rtol, evaluated, &b);
  EXPECT_EQ(a.summary["solver"]["injury_samples"], "stage_interpolated");
  EXPECT_EQ(b.summary["solver"]["injury_samples"], "evaluated");
  // Adams-Moulton's cubic spans its last three steps (~0.4 ms on cami-sled) where DP's extension
  // spans one: its largest difference is 0.14 % (femur right, a peak of ~0.6 ms), DP's 0.07 %.
  const double limit = GetParam() == "adams_moulton" ? 0.0025 : 0.001;
  expect_within(interpolated_peaks, evaluated_peaks, "interpolated vs evaluated samples", limit, limit);
  EXPECT_EQ(a.summary["solver"]["rhs_evaluations"], b.summary["solver"]["rhs_evaluations"]);
  // Bit for bit (memcmp: a column without a value holds NaN, which == would call different).
  ASSERT_EQ(a.channels.values.size(), b.channels.values.size());
  EXPECT_EQ(std::memcmp(a.channels.values.data(), b.channels.values.data(), a.channels.values.size() * sizeof(double)), 0)
      << "the evaluated rows of channels.csv";
}

INSTANTIATE_TEST_SUITE_P(Convergence, InjuryRecord, ::testing::Values("dormand_prince", "adams_moulton"));

}  // namespace convergence_test
}  // namespace seatsim
