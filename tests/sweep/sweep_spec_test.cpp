// SWEEP.yaml parsing, key paths against the schema, and the case text of each variant.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "sweep/sweep_spec.hpp"

namespace seatsim {
namespace sweep_spec_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace sweep_spec_test;
namespace sweep_spec_test {

const std::filesystem::path kCases = std::filesystem::path(SEATSIM_SOURCE_DIR) / "cases";

SweepSpec parse(const std::string& text) { return parse_sweep_spec(text, "s.yaml", kCases); }

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const SweepError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SweepSpec, UnknownKeyPathIsALocatedError) {
  const std::string e = error_of("base: cami-sled.yaml\nparameters:\n  - key: crash.pulse.peek\n    values: [20 g]\n");
  EXPECT_NE(e.find("s.yaml:3:10: crash.pulse.peek:"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'peak'"), std::string::npos) << e;
  // occupant.scale is not a key (the occupant is scaled by stature and mass).
  const std::string s = error_of("base: cami-sled.yaml\nparameters:\n  - key: occupant.scale\n    values: [1.1]\n");
  EXPECT_NE(s.find("s.yaml:3:10: occupant.scale: 'occupant.scale' is not a key"), std::string::npos) << s;
}

TEST(SweepSpec, ValuesNeedTheirUnitsDimension) {
  const std::string e = error_of("base: cami-sled.yaml\nparameters:\n  - key: crash.pulse.peak\n    values: [20 g, 3 m]\n");
  EXPECT_NE(e.find("s.yaml:4:20: parameters[0].values[1]:"), std::string::npos) << e;
}

TEST(SweepSpec, SamplingNeedsASampledDesignAndANumber) {
  EXPECT_NE(error_of("base: cami-sled.yaml\nparameters:\n  - key: crash.pulse.peak\n    uniform: {min: 18 g, max: 24 g}\n")
                .find("sampling needs design monte_carlo"), std::string::npos);
  EXPECT_NE(error_of("base: cami-sled.yaml\ndesign: monte_carlo\nruns: 3\nparameters:\n  - key: occupant.type\n    uniform: {min: 1, max: 2}\n")
                .find("uniform needs a number"), std::string::npos);
  EXPECT_NE(error_of("base: cami-sled.yaml\ndesign: latin_hypercube\nparameters:\n  - key: crash.pulse.peak\n    uniform: {min: 18 g, max: 24 g}\n")
                .find("runs: missing"), std::string::npos);
}

TEST(SweepSpec, GridIsTheProductWithTheLastParameterFastest) {
  const SweepSpec s = parse(
      "base: cami-sled.yaml\nparameters:\n"
      "  - key: crash.pulse.peak\n    values: [18 g, 24 g]\n"
      "  - key: restraint.anchors.A1.x\n    range: {from: -0.1 m, to: 0.1 m, steps: 3}\n");
  ASSERT_EQ(s.runs, 6u);
  const auto v = expand_design(s);
  EXPECT_DOUBLE_EQ(*v[0].values[0].si, 18 * 9.80665);
  EXPECT_DOUBLE_EQ(*v[2].values[0].si, 18 * 9.80665);
  EXPECT_DOUBLE_EQ(*v[3].values[0].si, 24 * 9.80665);
  EXPECT_EQ(*v[0].values[1].si, -0.1);
  EXPECT_EQ(*v[1].values[1].si, 0.0);
  EXPECT_EQ(*v[5].values[1].si, 0.1);  // range ends exact
  EXPECT_EQ(s.parameters[0].column, "param.crash.pulse.peak_m_s2");
  EXPECT_EQ(s.parameters[1].column, "param.restraint.anchors.A1.x_m");
}

// The variant's case, parsed by the case parser, holds exactly the sampled SI value and keeps
// the other components of a vector.
TEST(SweepSpec, VariantCaseHoldsTheValueExactly) {
  const SweepSpec s = parse(
      "base: cami-sled.yaml\ndesign: latin_hypercube\nruns: 5\nseed: 11\nset:\n  simulation.duration: 0.05 s\n"
      "parameters:\n  - key: restraint.anchors.A3.z\n    normal: {mean: 0.70 m, sd: 0.02 m}\n"
      "  - key: crash.pulse.peak\n    lognormal: {median: 21 g, sigma: 0.05}\n");
  const Case base = parse_case(s.base_text, "base");
  for (const auto& v : expand_design(s)) {
    const Case c = parse_case(variant_case_yaml(s, v), "variant");
    EXPECT_EQ(c.vector("restraint.anchors.A3")[2], *v.values[0].si);
    EXPECT_EQ(c.vector("restraint.anchors.A3")[0], base.vector("restraint.anchors.A3")[0]);
    EXPECT_EQ(c.vector("restraint.anchors.A3")[1], base.vector("restraint.anchors.A3")[1]);
    EXPECT_EQ(c.number("crash.pulse.peak"), *v.values[1].si);
    EXPECT_EQ(c.number("simulation.duration"), 0.05);
    EXPECT_EQ(v.seed, run_seed(11, v.index));
  }
}

// A vector the base case leaves at its default gets the default's other components.
TEST(SweepSpec, ComponentOfADefaultedVector) {
  const auto dir = std::filesystem::temp_directory_path() / ("seatsim_spec_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ifstream in(kCases / "cami-sled.yaml");
  std::ofstream out(dir / "base.yaml");
  for (std::string line; std::getline(in, line);)
    if (line.find("reference_point") == std::string::npos) out << line << "\n";
  out.close();
  const SweepSpec s = parse_sweep_spec("base: base.yaml\ndesign: list\nparameters:\n  - key: seat.reference_point.y\n    values: [0.01 m]\n",
                                       "s.yaml", dir);
  const Case c = parse_case(variant_case_yaml(s, expand_design(s)[0]), "variant");
  EXPECT_EQ(c.vector("seat.reference_point"), (std::array<double, 3>{0, 0.01, 0}));
  std::filesystem::remove_all(dir);
}

TEST(SweepSpec, ListDesignPairsValuesAndTextParameters) {
  const SweepSpec s = parse(
      "base: cami-sled.yaml\ndesign: list\nparameters:\n"
      "  - key: occupant.type\n    values: [hybrid2_50th, hybrid2_50th]\n"
      "  - key: seat.back_angle\n    values: [5 deg, 15 deg]\n");
  ASSERT_EQ(s.runs, 2u);
  const auto v = expand_design(s);
  EXPECT_EQ(v[1].values[0].text, "hybrid2_50th");
  EXPECT_FALSE(v[1].values[0].si);
  EXPECT_EQ(s.parameters[0].column, "param.occupant.type");
  EXPECT_NEAR(*v[1].values[1].si, 15 * std::numbers::pi / 180, 1e-15);
  EXPECT_NE(error_of("base: cami-sled.yaml\ndesign: list\nparameters:\n  - key: seat.back_angle\n    values: [5 deg]\n"
                     "  - key: seat.pan_angle\n    values: [1 deg, 2 deg]\n").find("design list pairs"), std::string::npos);
}

}  // namespace
}  // namespace seatsim
