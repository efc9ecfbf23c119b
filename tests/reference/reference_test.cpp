// Regression references (issue 8): the key figures of every example case in cases/ are stored in
// tests/reference/<case>.json; a physics change that moves one beyond its tolerance fails here,
// so moving a figure is always a deliberate update of its reference (with the reason in the
// commit). Regenerate after a deliberate change with
//   SEATSIM_UPDATE_REFERENCES=1 build/tests/test_reference
// These are not validation (docs/validation.md is): they only pin what the code computes now.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/case.hpp"
#include "sim/compile_case.hpp"
#include "sim/run.hpp"

namespace seatsim {
namespace reference_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace reference_test;
namespace reference_test {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kSource = SEATSIM_SOURCE_DIR;

// The figures a seat engineer compares designs by (summary.json key paths, JSON pointers).
const std::vector<std::string> kFigures = {
    "/peaks/head/resultant_g",       "/peaks/chest/resultant_g",     "/peaks/pelvis/resultant_g",
    "/injury/hic",                   "/injury/hic15",                "/injury/si_head",
    "/injury/si_chest",              "/injury/dri",                  "/injury/lumbar_compression_N",
    "/restraint/peak_tension_N/lap_left", "/restraint/peak_tension_N/lap_right",
    "/restraint/peak_tension_N/shoulder", "/restraint/peak_tension_N/shoulder_left",
    "/restraint/peak_tension_N/shoulder_right", "/seat/energy_absorber/max_stroke_m",
    // The test-2 floor-deformation preload (cases/part25-test2-fe-seat.yaml only).
    "/seat/floor_deformation/plastic_work_J", "/seat/floor_deformation/largest_deflection_m",
};

// Relative tolerance: 2 %, well above the run-to-run spread of a deterministic code (zero) and
// of compiler or library changes at the last-bit level, well below a physics change that matters.
constexpr double kTolerance = 0.02;

std::vector<fs::path> example_cases() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kSource / "cases"))
    if (e.path().extension() == ".yaml" && e.path().filename().string().find("sweep") == std::string::npos)
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

json key_figures(const json& summary) {
  json f = json::object();
  f["status"] = summary.value("status", "");
  for (const std::string& p : kFigures) {
    const json::json_pointer ptr(p);
    if (summary.contains(ptr) && summary.at(ptr).is_number()) f[p] = summary.at(ptr).get<double>();
  }
  return f;
}

TEST(Reference, EveryExampleCaseHasAReference) {
  for (const fs::path& c : example_cases())
    EXPECT_TRUE(fs::exists(kSource / "tests/reference" / (c.stem().string() + ".json")))
        << c.filename() << ": no tests/reference/" << c.stem().string() << ".json";
}

class ReferenceCase : public testing::TestWithParam<std::string> {};

TEST_P(ReferenceCase, KeyFiguresMatchTheStoredReference) {
  const fs::path case_file = kSource / "cases" / (GetParam() + ".yaml");
  const fs::path ref_file = kSource / "tests/reference" / (GetParam() + ".json");
  const RunOutput out = run_simulation(compile_model(load_case(case_file)));
  const json now = key_figures(out.summary);
  if (std::getenv("SEATSIM_UPDATE_REFERENCES") != nullptr) {
    std::ofstream(ref_file) << json{{"case", "cases/" + GetParam() + ".yaml"}, {"tolerance_relative", kTolerance},
                                    {"figures", now}}.dump(2)
                            << "\n";
    GTEST_SKIP() << "reference rewritten: " << ref_file;
  }
  std::ifstream in(ref_file);
  ASSERT_TRUE(in) << ref_file << " missing: run with SEATSIM_UPDATE_REFERENCES=1 to create it";
  const json ref = json::parse(in)["figures"];
  EXPECT_EQ(now["status"], ref["status"]);
  for (const auto& [key, value] : ref.items()) {
    if (key == "status") continue;
    ASSERT_TRUE(now.contains(key)) << key << " no longer computed";
    const double r = value.get<double>(), n = now[key].get<double>();
    EXPECT_NEAR(n, r, kTolerance * std::abs(r) + 1e-9) << GetParam() << " " << key << ": reference " << r << ", now " << n;
  }
  for (const auto& [key, value] : now.items())
    EXPECT_TRUE(ref.contains(key)) << key << " is new: update the reference";
}

std::vector<std::string> case_names() {
  std::vector<std::string> n;
  for (const fs::path& c : example_cases()) n.push_back(c.stem().string());
  return n;
}

INSTANTIATE_TEST_SUITE_P(Examples, ReferenceCase, testing::ValuesIn(case_names()),
                         [](const testing::TestParamInfo<std::string>& i) {
                           std::string s = i.param;
                           for (char& ch : s)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return s;
                         });

}  // namespace
}  // namespace seatsim
