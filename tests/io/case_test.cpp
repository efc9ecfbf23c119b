// Case-file parsing: defaults, units, and the errors a user's typo must produce
// (file:line:column: key.path: message, with a suggestion for misspelt keys).
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <random>

#include <yaml-cpp/yaml.h>

#include "io/case.hpp"
#include "io/schema.hpp"

namespace seatsim {
namespace case_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace case_test;
namespace case_test {

std::string error_of(const std::string& yaml) {
  try {
    parse_case(yaml, "t.yaml");
  } catch (const CaseError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Case, DefaultsFillEveryKey) {
  const Case c = parse_case("crash: {pulse: {shape: half_sine, peak: 21 g, duration: 100 ms}}\n", "t.yaml");
  EXPECT_DOUBLE_EQ(c.number("simulation.duration"), 0.2);
  EXPECT_EQ(c.text("simulation.integrator"), "adams_moulton");
  EXPECT_DOUBLE_EQ(c.number("crash.pulse.peak"), 21 * 9.80665);
  EXPECT_DOUBLE_EQ(c.number("crash.pulse.duration"), 0.1);
  EXPECT_TRUE(c.node("crash.pulse.peak").given);
  EXPECT_FALSE(c.node("simulation.duration").given);
  EXPECT_FALSE(c.present("crash.pulse.velocity_change"));
  EXPECT_TRUE(c.flag("simulation.outputs.aircraft"));
}


// The defaults taken without the YAML reader (is_plain_yaml_scalar) against the reader itself:
// every schema default it accepts, and random strings over an alphabet of YAML indicators, must
// read back with YAML::Load as a scalar node holding exactly the text.
::testing::AssertionResult yaml_reads_as_itself(const std::string& t) {
  try {
    const YAML::Node n = YAML::Load(t);
    if (n.IsScalar() && n.Scalar() == t) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "'" << t << "' reads back otherwise";
  } catch (const YAML::Exception& e) {
    return ::testing::AssertionFailure() << "'" << t << "': " << e.what();
  }
}

TEST(Case, PlainDefaultsAreWhatTheYamlReaderGives) {
  int plain = 0, loaded = 0;
  std::function<void(const Field&)> walk = [&](const Field& f) {
    if (f.default_text && f.kind != FieldKind::text) {
      if (is_plain_yaml_scalar(*f.default_text)) {
        ++plain;
        EXPECT_TRUE(yaml_reads_as_itself(*f.default_text)) << f.key;
      } else {
        ++loaded;
      }
    }
    for (const Field& c : f.children) walk(c);
  };
  walk(case_schema());
  EXPECT_GT(plain, 50);  // numbers with units, flags, choices
  EXPECT_GT(loaded, 0);   // tables and vectors still go through the reader
  for (const char* t : {"null", "~", "Null", "NULL", "", " 1", "1 ", "- 1", "-", "a: b", "a #b", "'1'", "[1]", "{x: 1}", "*a",
                        "&a", "!t", "%x", "@", "1,2", "?", "|", ">"})
    EXPECT_FALSE(is_plain_yaml_scalar(t)) << t;
  std::mt19937 rng(1212);
  const std::string alphabet = "0123456789abcXYZ .-+_/^*:#,'\"[]{}&!%@|>?~\t";
  int accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string t;
    for (std::size_t k = 1 + rng() % 8; k-- > 0;) t += alphabet[rng() % alphabet.size()];
    if (!is_plain_yaml_scalar(t)) continue;
    ++accepted;
    ASSERT_TRUE(yaml_reads_as_itself(t));
  }
  EXPECT_GT(accepted, 500);
}

TEST(Case, VectorsAsMapOrList) {
  const Case a = parse_case("crash: {initial_velocity: {x: 44 ft/s, y: 0, z: -1 m/s}}", "t.yaml");
  EXPECT_DOUBLE_EQ(a.vector("crash.initial_velocity")[0], 44 * 0.3048);
  EXPECT_DOUBLE_EQ(a.vector("crash.initial_velocity")[2], -1);
  const Case b = parse_case("crash: {initial_velocity: [13.4 m/s, 0, 0]}", "t.yaml");
  EXPECT_DOUBLE_EQ(b.vector("crash.initial_velocity")[0], 13.4);
}

TEST(Case, TablesWithColumnUnitsOrInlineUnits) {
  const Case a = parse_case("crash: {acceleration: {x: {units: [ms, g], points: [[0, 0], [50, 10], [100, 0]]}}}", "t.yaml");
  const Table& t = a.table("crash.acceleration.x");
  ASSERT_EQ(t.x.size(), 3u);
  EXPECT_DOUBLE_EQ(t.x[1], 0.05);
  EXPECT_DOUBLE_EQ(t.y[1], 10 * 9.80665);
  const Case b = parse_case("crash: {acceleration: {x: [[0 s, 0 g], [0.05 s, 10 g], [100 ms, 0]]}}", "t.yaml");
  EXPECT_DOUBLE_EQ(b.table("crash.acceleration.x").x[2], 0.1);
  EXPECT_DOUBLE_EQ(b.table("crash.acceleration.x").y[1], 10 * 9.80665);
}

TEST(CaseErrors, UnknownKeySuggestsTheNearest) {
  const std::string e = error_of("simulation:\n  duraton: 0.1 s\n");
  EXPECT_NE(e.find("t.yaml:2:3: simulation.duraton: unknown key (did you mean 'duration'?)"), std::string::npos) << e;
}

TEST(CaseErrors, WrongUnitNamesLineKeyAndExpectation) {
  const std::string e = error_of("simulation:\n  duration: 21 g\n");
  EXPECT_NE(e.find("t.yaml:2:13: simulation.duration:"), std::string::npos) << e;
  EXPECT_NE(e.find("expected time"), std::string::npos) << e;
}

TEST(CaseErrors, StringWhereNumberBelongs) {
  const std::string e = error_of("crash:\n  pulse:\n    peak: lots\n");
  EXPECT_NE(e.find("t.yaml:3:11: crash.pulse.peak:"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
}

TEST(CaseErrors, NegativeDuration) {
  const std::string e = error_of("simulation:\n  duration: -0.2 s\n");
  EXPECT_NE(e.find("t.yaml:2:13: simulation.duration: must be greater than zero"), std::string::npos) << e;
}

TEST(CaseErrors, TruncatedYaml) {
  const std::string e = error_of("simulation:\n  duration: [0.1,\n");
  EXPECT_NE(e.find("t.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

TEST(CaseErrors, DuplicateKey) {
  const std::string e = error_of("simulation:\n  duration: 0.1 s\n  duration: 0.2 s\n");
  EXPECT_NE(e.find("t.yaml:3:3: simulation.duration: duplicate key"), std::string::npos) << e;
}

TEST(CaseErrors, BadChoiceSuggests) {
  const std::string e = error_of("simulation: {integrator: dormand_prinse}\n");
  EXPECT_NE(e.find("did you mean 'dormand_prince'?"), std::string::npos) << e;
}

TEST(CaseErrors, TableMustIncrease) {
  const std::string e = error_of("crash: {acceleration: {x: [[0, 0], [0.05, 1], [0.04, 0]]}}");
  EXPECT_NE(e.find("crash.acceleration.x[2]: 'time' must increase strictly"), std::string::npos) << e;
}

TEST(CaseErrors, TableColumnUnitOfWrongDimension) {
  const std::string e = error_of("crash: {acceleration: {x: {units: [s, N], points: [[0, 0], [1, 1]]}}}");
  EXPECT_NE(e.find("crash.acceleration.x.units"), std::string::npos) << e;
  EXPECT_NE(e.find("expected acceleration"), std::string::npos) << e;
}

TEST(CaseErrors, EmptyFileAndNonMap) {
  EXPECT_NE(error_of("").find("empty"), std::string::npos);
  EXPECT_NE(error_of("- 1\n- 2\n").find("must be a map"), std::string::npos);
}

TEST(CaseErrors, MissingFile) {
  try {
    load_case("/nonexistent/case.yaml");
    FAIL();
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/case.yaml: no such file"), std::string::npos);
  }
}

TEST(Case, ExpandedYamlParsesBackToTheSameCase) {
  const Case a = parse_case(
      "name: x\ncrash: {pulse: {shape: triangle, peak: 16 g, velocity_change: 44 ft/s},"
      " acceleration: {z: {units: [ms, g], points: [[0, 0], [10, 2]]}}}\nsimulation: {duration: 150 ms}\n",
      "t.yaml");
  const std::string y = expanded_yaml(a);
  const Case b = parse_case(y, "expanded.yaml");
  const std::string y2 = expanded_yaml(b);
  EXPECT_EQ(y2.substr(y2.find('\n')), y.substr(y.find('\n')));
  EXPECT_DOUBLE_EQ(b.number("crash.pulse.peak"), 16 * 9.80665);
  EXPECT_DOUBLE_EQ(b.table("crash.acceleration.z").y[1], 2 * 9.80665);
}

TEST(Case, FormatReferenceIsUpToDate) {
  // docs/case-format.md holds the schema table between markers; it must equal the parser's table.
  std::ifstream in(std::string(SEATSIM_SOURCE_DIR) + "/docs/case-format.md");
  ASSERT_TRUE(in) << "docs/case-format.md missing";
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string begin = "<!-- schema:begin -->\n", end = "<!-- schema:end -->";
  const auto b = doc.find(begin), e = doc.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(doc.substr(b + begin.size(), e - b - begin.size()), schema_markdown())
      << "regenerate with: seatsim schema > table, then paste between the markers";
}

}  // namespace
}  // namespace seatsim
