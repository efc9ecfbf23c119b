// The seatsim command as a user runs it: exit codes, messages, and outputs on disk.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "cli_helpers.hpp"

namespace cli_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace cli_test;
namespace cli_test {

using namespace cli_helpers;

TEST(Cli, Version) {
  const Result r = run("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("seatsim 0."), std::string::npos) << r.out;
  // The instruction set of the build (SEATSIM_AVX), as summary.json's solver.instruction_set.
  EXPECT_TRUE(r.out.find("(avx build)") != std::string::npos || r.out.find("(baseline build)") != std::string::npos) << r.out;
}

TEST(Cli, EveryBrokenCaseExitsTwoWithItsMessageAndWritesNothing) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kSource / "tests/cli/bad_cases")) {
    std::ifstream in(e.path());
    std::string first;
    std::getline(in, first);
    ASSERT_EQ(first.rfind("# expect: ", 0), 0u) << e.path();
    const std::string expect = first.substr(10);
    const auto out = tmpdir("bad");
    const Result r = run("run " + e.path().string() + " -o " + out.string());
    EXPECT_EQ(r.code, 2) << e.path() << "\n" << r.out;
    EXPECT_NE(r.out.find(expect), std::string::npos) << e.path() << "\nexpected: " << expect << "\ngot: " << r.out;
    EXPECT_NE(r.out.find(e.path().string()), std::string::npos) << "message must name the file: " << r.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << "bad input must not create " << out;
    ++n;
  }
  EXPECT_GE(n, 40);  // issue 11: at least 40 broken files (the 10 MB one is made by hardening_test.cpp)
}

TEST(Cli, MissingCaseFileExitsTwo) {
  const Result r = run("run /nonexistent/x.yaml -o " + tmpdir("missing").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("/nonexistent/x.yaml: no such file"), std::string::npos) << r.out;
}

TEST(Cli, RunWritesTheFourFilesAndQuietPrintsOnlyTheSummary) {
  const auto out = tmpdir("run");
  const Result r = run("run " + (kSource / "cases/cami-sled.yaml").string() + " -o " + out.string() + " --quiet");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"channels.csv", "summary.json", "model.json", "timing.json"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  EXPECT_EQ(r.out.find('\r'), std::string::npos) << "no progress bar when not on a terminal";
  std::ifstream in(out / "summary.json");
  const auto s = nlohmann::json::parse(in);
  EXPECT_EQ(s["status"], "completed");
  EXPECT_EQ(s["case"]["name"], "cami-sled");
  const std::string text = s.dump();
  for (const char* banned : {"wall_s", "\"host", "\"date", "/tmp"})
    EXPECT_EQ(text.find(banned), std::string::npos) << "summary.json must not hold " << banned;
  EXPECT_FALSE(std::regex_search(text, std::regex("[0-9]{4}-[0-9]{2}-[0-9]{2}"))) << "no calendar date";
  std::filesystem::remove_all(out);
}

TEST(Cli, SameCaseGivesByteIdenticalOutputs) {
  const auto a = tmpdir("det_a"), b = tmpdir("det_b");
  const std::string c = (kSource / "cases/cami-sled.yaml").string();
  ASSERT_EQ(run("run " + c + " -q -o " + a.string()).code, 0);
  ASSERT_EQ(run("run " + c + " -q -o " + b.string()).code, 0);
  for (const char* f : {"channels.csv", "summary.json", "model.json"}) {
    std::ifstream fa(a / f, std::ios::binary), fb(b / f, std::ios::binary);
    const std::string sa((std::istreambuf_iterator<char>(fa)), {}), sb((std::istreambuf_iterator<char>(fb)), {});
    EXPECT_EQ(sa, sb) << f;
  }
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}

TEST(Cli, ShowPrintsTheExpandedCaseThatParsesBack) {
  const Result r = run("show " + (kSource / "cases/cami-sled.yaml").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("peak: 205.93965 m/s^2"), std::string::npos) << r.out;
  const auto d = tmpdir("show");
  std::filesystem::create_directories(d);
  { std::ofstream(d / "expanded.yaml") << r.out; }
  const Result again = run("show " + (d / "expanded.yaml").string());
  EXPECT_EQ(again.code, 0) << again.out;
  std::filesystem::remove_all(d);
}

// `seatsim show` prints the seated initial position the run finds (issue 5): the same numbers as
// the run's summary.json initial_position (the same settling procedure, deterministic).
TEST(Cli, ShowPrintsTheSettledInitialPositionOfTheRun) {
  const Result r = run("show " + (kSource / "cases/cami-sled.yaml").string());
  ASSERT_EQ(r.code, 0) << r.out;
  const std::size_t at = r.out.find("#   pelvis ");
  ASSERT_NE(at, std::string::npos) << r.out;
  double x = 0, y = 0, z = 0, pitch = 0;
  ASSERT_EQ(std::sscanf(r.out.c_str() + at, "#   pelvis x %lf m y %lf m z %lf m pitch %lf deg", &x, &y, &z, &pitch), 4)
      << r.out.substr(at, 120);
  const auto d = tmpdir("show-run");
  ASSERT_EQ(run("run " + (kSource / "cases/cami-sled.yaml").string() + " -q -o " + d.string()).code, 0);
  std::ifstream in(d / "summary.json");
  const auto s = nlohmann::json::parse(in);
  const auto& p = s["initial_position"]["pelvis"];
  EXPECT_NEAR(x, p["position_m"][0].get<double>(), 1e-4);
  EXPECT_NEAR(z, p["position_m"][2].get<double>(), 1e-4);
  EXPECT_NEAR(pitch, p["pitch_deg"].get<double>(), 1e-2);
  EXPECT_NE(run("show --no-settle " + (kSource / "cases/cami-sled.yaml").string()).out.find("pelvis"),
            std::string::npos);  // the case itself still names its pelvis pitch
  EXPECT_EQ(run("show --no-settle " + (kSource / "cases/cami-sled.yaml").string()).out.find("# Seated initial"),
            std::string::npos);
  std::filesystem::remove_all(d);
}

// `seatsim static`: the finite-element example seat under the 25.561 forward factor; a rigid seat
// or an unknown condition is bad input.
TEST(Cli, StaticReportsCollapseFirstHingeAndReactions) {
  const auto out = tmpdir("static");
  std::filesystem::create_directories(out);
  const Result r = run("static " + (kSource / "cases/fe-seat-example.yaml").string() + " --load-factors 9g-forward,25.561 --json " +
                       (out / "static.json").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("14 CFR 25.561(b)(3) downward"), std::string::npos) << r.out;
  std::ifstream in(out / "static.json");
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j["conditions"].size(), 6u);  // 9g-forward and the five conditions of 25.561(b)(3)
  const auto& fwd = j["conditions"][0];
  EXPECT_TRUE(fwd["design_load_reached"].get<bool>());
  EXPECT_FALSE(fwd["first_hinge"].is_null());
  // Equilibrium along x at the design load: the floor takes the inertia load n g (occupant +
  // frame) backward; the frame's mass is below 10 kg, so the sum lies between these bounds.
  double fx = 0.0;
  for (const auto& rr : fwd["floor_reactions_at_design"]) fx += rr["force_N"][0].get<double>();
  const double occupant = 9.0 * 9.80665 * j["occupant_mass_kg"].get<double>();
  EXPECT_LT(fx, -occupant);
  EXPECT_GT(fx, -occupant - 9.0 * 9.80665 * 10.0);
  EXPECT_EQ(run("static " + (kSource / "cases/cami-sled.yaml").string() + " --load-factors 9g-forward").code, 2);
  EXPECT_EQ(run("static " + (kSource / "cases/fe-seat-example.yaml").string() + " --load-factors 9g-backward").code, 2);
  std::filesystem::remove_all(out);
}

TEST(Cli, CasesListsTheExamples) {
  const Result r = run("cases");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("cami-sled"), std::string::npos) << r.out;
}

}  // namespace
