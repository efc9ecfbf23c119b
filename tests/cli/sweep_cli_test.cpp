// `seatsim sweep` as a user runs it: identical sweep.csv for any -j and MPI rank count, resume,
// failed runs recorded, clean stop on SIGINT, located errors for a bad sweep file.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include "cli_helpers.hpp"

namespace sweep_cli_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace sweep_cli_test;
namespace sweep_cli_test {

namespace fs = std::filesystem;
using namespace cli_helpers;
const fs::path kData = fs::path(SEATSIM_SOURCE_DIR) / "tests/sweep/data";

Result sweep(const std::string& args) { return sh(kSeatsim + " sweep " + args); }

TEST(SweepCli, SameSweepCsvForOneTwoThreadsAndThreeMpiRanks) {
  const auto spec = (kData / "short-lhs.yaml").string();
  const auto d1 = tmpdir("j1"), d2 = tmpdir("j2"), dm = tmpdir("mpi");
  const Result r1 = sweep(spec + " -j 1 -q -o " + d1.string());
  ASSERT_EQ(r1.code, 0) << r1.out;
  const Result r2 = sweep(spec + " -j 2 -q -o " + d2.string());
  ASSERT_EQ(r2.code, 0) << r2.out;
  const Result rm = sh("mpirun --oversubscribe --allow-run-as-root -np 3 " + kSeatsim + " sweep " + spec + " --mpi -q -o " + dm.string());
  ASSERT_EQ(rm.code, 0) << rm.out;
  const std::string csv = slurp(d1 / "sweep.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7);
  EXPECT_EQ(csv.find("not_run"), std::string::npos);
  EXPECT_EQ(csv, slurp(d2 / "sweep.csv"));
  EXPECT_EQ(csv, slurp(dm / "sweep.csv"));
  EXPECT_EQ(slurp(d1 / "sweep.json"), slurp(dm / "sweep.json"));
  EXPECT_EQ(slurp(d1 / "sweep_report.html"), slurp(d2 / "sweep_report.html"));
  const auto meta = nlohmann::json::parse(slurp(d1 / "sweep.json"));
  EXPECT_EQ(meta["status"], "completed");
  EXPECT_EQ(meta["counts"]["completed"], 6);
  for (const auto& d : {d1, d2, dm}) fs::remove_all(d);
}

TEST(SweepCli, ResumeRunsOnlyWhatIsMissingAndGivesTheSameTable) {
  const auto spec = (kData / "short-lhs.yaml").string();
  const auto d = tmpdir("resume");
  ASSERT_EQ(sweep(spec + " -j 2 -q -o " + d.string()).code, 0);
  const std::string full = slurp(d / "sweep.csv");
  fs::remove(d / "rows/00001.json");
  fs::remove(d / "rows/00004.json");
  const Result again = sweep(spec + " -j 2 -o " + d.string());
  EXPECT_EQ(again.code, 2) << "an existing sweep folder needs --resume: " << again.out;
  EXPECT_NE(again.out.find("--resume"), std::string::npos) << again.out;
  const Result r = sweep(spec + " -j 2 --resume -o " + d.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("6 runs, 2 to do"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(d / "sweep.csv"), full);
  // Another sweep file in the same folder is refused.
  const Result other = sweep((kData / "short-grid.yaml").string() + " --resume -o " + d.string());
  EXPECT_EQ(other.code, 2) << other.out;
  EXPECT_NE(other.out.find("fingerprint"), std::string::npos) << other.out;
  fs::remove_all(d);
}

TEST(SweepCli, RefusedRunsAreRecordedAndTheSweepGoesOn) {
  const auto d = tmpdir("refused");
  const Result r = sweep((kData / "some-refused.yaml").string() + " -j 2 -q -o " + d.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string csv = slurp(d / "sweep.csv");
  EXPECT_NE(csv.find(",error,\"simulation.duration: must be greater than zero, got -"), std::string::npos) << csv.substr(0, 2000);
  EXPECT_NE(csv.find(",completed,"), std::string::npos);
  const auto meta = nlohmann::json::parse(slurp(d / "sweep.json"));
  EXPECT_GT(meta["counts"]["error"].get<int>(), 0);
  EXPECT_GT(meta["counts"]["completed"].get<int>(), 0);
  EXPECT_EQ(meta["counts"]["error"].get<int>() + meta["counts"]["completed"].get<int>(), 6);
  fs::remove_all(d);
}

TEST(SweepCli, BadSweepFilesExitTwoLocatedAndWriteNothing) {
  const auto d = tmpdir("bad");
  const Result k = sweep((kData / "bad-key.yaml").string() + " -o " + d.string());
  EXPECT_EQ(k.code, 2) << k.out;
  EXPECT_NE(k.out.find("bad-key.yaml:4:10: occupant.scale: 'occupant.scale' is not a key"), std::string::npos) << k.out;
  const Result v = sweep((kData / "bad-value.yaml").string() + " -o " + d.string());
  EXPECT_EQ(v.code, 2) << v.out;
  EXPECT_NE(v.out.find("bad-value.yaml:4:5: parameters[0]: run 1 with occupant.stature = -1: must be greater than zero"), std::string::npos) << v.out;
  EXPECT_FALSE(fs::exists(d));
}

TEST(SweepCli, KeepRunsWritesEachRunsFolder) {
  const auto d = tmpdir("keep");
  const Result r = sweep((kData / "short-grid.yaml").string() + " -j 2 -q --keep-runs -o " + d.string());
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* run : {"00000", "00003"}) {
    EXPECT_TRUE(fs::exists(d / "runs" / run / "summary.json")) << run;
    EXPECT_TRUE(fs::exists(d / "runs" / run / "case.yaml")) << run;
  }
  // The kept case reproduces the run: `seatsim run` on it gives the same summary.json.
  const Result again = sh(kSeatsim + " run " + (d / "runs/00003/case.yaml").string() + " -q -o " + (d / "again").string());
  ASSERT_EQ(again.code, 0) << again.out;
  EXPECT_EQ(slurp(d / "again/summary.json"), slurp(d / "runs/00003/summary.json"));
  const std::string csv = slurp(d / "sweep.csv");
  EXPECT_NE(csv.find("check.overall"), std::string::npos);
  fs::remove_all(d);
}

TEST(SweepCli, SigintStopsCleanlyAndResumeFinishes) {
  const auto spec = (kData / "short-lhs.yaml").string();
  const auto d = tmpdir("sigint");
  const std::string out = d.string();
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen("/dev/null", "w", stderr);
    std::freopen("/dev/null", "w", stdout);
    ::execl(kSeatsim.c_str(), kSeatsim.c_str(), "sweep", spec.c_str(), "-j", "1", "-o", out.c_str(), nullptr);
    std::_Exit(127);
  }
  // Interrupt once the first run is on disk.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(d / "rows/00000.json") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string partial = slurp(d / "sweep.csv");
  EXPECT_NE(partial.find(",not_run,"), std::string::npos) << partial.substr(0, 500);
  EXPECT_EQ(nlohmann::json::parse(slurp(d / "sweep.json"))["status"], "interrupted");
  const Result r = sweep(spec + " -j 2 -q --resume -o " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto fresh = tmpdir("sigint_fresh");
  ASSERT_EQ(sweep(spec + " -j 2 -q -o " + fresh.string()).code, 0);
  EXPECT_EQ(slurp(d / "sweep.csv"), slurp(fresh / "sweep.csv"));
  fs::remove_all(d);
  fs::remove_all(fresh);
}

}  // namespace
