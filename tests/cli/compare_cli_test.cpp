// `seatsim compare` as a user runs it: compare.json in SIM_DIR, the table, exit code 2 on bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_helpers.hpp"

namespace compare_cli_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace compare_cli_test;
namespace compare_cli_test {

using namespace cli_helpers;

TEST(CliCompare, WritesCompareJsonAndPrintsTheTable) {
  const auto d = std::filesystem::temp_directory_path() / ("seatsim_cli_compare" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d / "run");
  // A run's channels.csv (0.5 ms) and a test CSV with the same belt load in kN, 10 % higher.
  {
    std::ofstream sim(d / "run" / "channels.csv"), test(d / "test.csv");
    sim << "time_s,lap_left_tension_N,head_x_m\n";
    test << "time_ms,lap_left_tension_kN\n";
    for (int i = 0; i <= 400; ++i) {
      const double t = i * 5e-4, f = t < 0.1 ? 5000 * std::sin(M_PI * t / 0.1) : 0.0;
      sim << t << "," << f << "," << t << "\n";
      test << t * 1e3 << "," << 1.1 * f / 1e3 << "\n";
    }
  }
  const auto [code, out] = run("compare " + (d / "run").string() + " " + (d / "test.csv").string());
  ASSERT_EQ(code, 0) << out;
  EXPECT_NE(out.find("lap_left_tension"), std::string::npos) << out;
  std::ifstream in(d / "run" / "compare.json");
  const auto j = nlohmann::json::parse(in);
  const auto& c = j["channels"]["lap_left_tension"];
  for (const char* k : {"corridor", "phase", "magnitude", "slope", "overall"}) EXPECT_TRUE(c.contains(k)) << k;
  EXPECT_EQ(c["cfc_hz"], 60.0);
  EXPECT_NEAR(c["peak_error"].get<double>(), 1 / 1.1 - 1, 1e-3);  // (sim - test) / test
  // Bad input: exit 2, the message names what is wrong, nothing new written.
  std::filesystem::remove(d / "run" / "compare.json");
  const auto bad = run("compare " + (d / "run").string() + " " + (d / "test.csv").string() + " --cfc abc");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("--cfc 'abc'"), std::string::npos) << bad.out;
  const auto nomap = run("compare " + (d / "run").string() + " " + (d / "test.csv").string() + " --map foo=bar");
  EXPECT_EQ(nomap.code, 2);
  EXPECT_NE(nomap.out.find("the run has no channel 'foo'"), std::string::npos) << nomap.out;
  EXPECT_FALSE(std::filesystem::exists(d / "run" / "compare.json"));
  std::filesystem::remove_all(d);
}

}  // namespace
