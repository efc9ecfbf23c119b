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

std::map<std::string, double> peaks(const Model& base, const std::string& integrator, double rtol) {
  Model m = base;
  m.sim.integrator = integrator;
  m.sim.rtol = rtol;
  m.sim.atol = rtol / 100.0;  // the case's ratio (docs/validation.md)
  const RunOutput out = run_simulation(m);
  EXPECT_EQ(out.status, RunStatus::completed) << integrator << " " << rtol << ": " << out.failure;
  std::map<std::string, double> p;
  collect(out.summary["peaks"], "/peaks", p);
  collect(out.summary["restraint"]["peak_tension_N"], "/restraint/peak_tension_N", p);
  collect(out.summary["injury"], "/injury", p);
  return p;
}

void expect_within(const std::map<std::string, double>& a, const std::map<std::string, double>& b,
                   const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  ASSERT_GT(a.size(), 30u) << "every peak of summary.json";
  for (const auto& [key, x] : a) {
    const double y = b.at(key);
    const double scale = std::max(std::abs(x), std::abs(y));
    if (scale == 0.0) continue;
    const double limit = key == "/injury/femur_compression_l_N" ? 0.05 : 0.01;
    EXPECT_LE(std::abs(x - y) / scale, limit) << what << " " << key << ": " << x << " vs " << y;
  }
}

TEST(Convergence, CamiSledPeaksWithinOnePercentOnTighteningAndBetweenIntegrators) {
  const Model m = compile_model(load_case(std::string(SEATSIM_SOURCE_DIR) + "/cases/cami-sled.yaml"));
  const auto dp6 = peaks(m, "dormand_prince", 1e-6);
  const auto dp7 = peaks(m, "dormand_prince", 1e-7);
  const auto am7 = peaks(m, "adams_moulton", 1e-7);
  expect_within(dp6, dp7, "Dormand-Prince 1e-6 -> 1e-7");
  expect_within(dp7, am7, "Dormand-Prince vs Adams-Moulton at 1e-7");
}

}  // namespace convergence_test
}  // namespace seatsim
