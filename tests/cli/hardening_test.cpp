// Hardening of `seatsim run` (issue 11): runs that blow up end `failed` (exit 3) with what they
// computed written; SIGINT and SIGTERM end a run `interrupted` (exit 130 / 143) with partial
// outputs; a 10 MB file generated here is refused; a failed run is as deterministic as a good one.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_helpers.hpp"

extern char** environ;

namespace hardening_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace hardening_test;
namespace hardening_test {

using namespace cli_helpers;

std::string expectation(const std::filesystem::path& f) {
  std::ifstream in(f);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first.rfind("# expect: ", 0), 0u) << f;
  return first.size() > 10 ? first.substr(10) : first;
}

std::size_t data_rows(const std::filesystem::path& csv) {
  const std::string s = slurp(csv);
  std::size_t n = 0;
  for (char c : s) n += c == '\n';
  return n > 0 ? n - 1 : 0;
}

TEST(Hardening, EveryUnstableCaseFailsWithItsMessageAndKeepsWhatItComputed) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kSource / "tests/cli/unstable_cases")) {
    const std::string expect = expectation(e.path());
    const auto out = tmpdir("unstable");
    const Result r = run("run " + e.path().string() + " -q -o " + out.string());
    EXPECT_EQ(r.code, 3) << e.path() << "\n" << r.out;
    EXPECT_NE(r.out.find(expect), std::string::npos) << e.path() << "\nexpected: " << expect << "\ngot: " << r.out;
    const auto s = nlohmann::json::parse(slurp(out / "summary.json"));
    EXPECT_EQ(s["status"], "failed") << e.path();
    EXPECT_NE(s["failure"].get<std::string>().find(expect), std::string::npos) << s["failure"];
    // Rows up to where it stopped: at least the t = 0 row, never the whole duration.
    EXPECT_GE(data_rows(out / "channels.csv"), 1u) << e.path();
    EXPECT_LT(s["duration_s"].get<double>(), 0.1) << e.path();
    for (const char* f : {"model.json", "timing.json", "report.html"}) EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
    std::filesystem::remove_all(out);
    ++n;
  }
  EXPECT_GE(n, 3);
}

TEST(Hardening, FailedRunGivesByteIdenticalOutputs) {
  const auto a = tmpdir("fail_a"), b = tmpdir("fail_b");
  const std::string c = (kSource / "tests/cli/unstable_cases/penetration.yaml").string();
  ASSERT_EQ(run("run " + c + " -q -o " + a.string()).code, 3);
  ASSERT_EQ(run("run " + c + " -q -o " + b.string()).code, 3);
  for (const char* f : {"channels.csv", "summary.json", "model.json"}) EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}

// Starts `seatsim run` on a long case, waits for its "running" line (printed once the signal
// handlers are in place), sends `sig` and returns the exit code.
int run_and_signal(int sig, const std::filesystem::path& out) {
  int err[2];
  if (pipe(err) != 0) return -1;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, err[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&fa, err[0]);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  const std::string c = (kSource / "tests/cli/long_run.yaml").string(), o = out.string();
  std::vector<std::string> args{kSeatsim, "run", c, "-o", o};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, kSeatsim.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(err[1]);
  if (rc != 0) return -1;
  std::string text;
  char ch = 0;
  while (text.find("seatsim: running") == std::string::npos || text.back() != '\n') {
    if (read(err[0], &ch, 1) != 1) break;
    text += ch;
  }
  kill(pid, sig);
  while (read(err[0], &ch, 1) == 1) {}
  close(err[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status) << " instead of exiting";
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(Hardening, SigintAndSigtermEndARunInterruptedWithPartialOutputs) {
  for (const auto& [sig, code] : {std::pair{SIGINT, 130}, std::pair{SIGTERM, 143}}) {
    const auto out = tmpdir("signal");
    EXPECT_EQ(run_and_signal(sig, out), code) << "signal " << sig;
    const auto s = nlohmann::json::parse(slurp(out / "summary.json"));
    EXPECT_EQ(s["status"], "interrupted");
    EXPECT_NE(s["failure"].get<std::string>().find("interrupted by signal " + std::to_string(sig)), std::string::npos)
        << s["failure"];
    EXPECT_LT(s["duration_s"].get<double>(), 5.0) << "the run was to go on to 5 s";
    EXPECT_GE(data_rows(out / "channels.csv"), 1u);
    std::filesystem::remove_all(out);
  }
}

TEST(Hardening, TenMegabyteFileGeneratedHereIsRefused) {
  const auto d = tmpdir("big");
  std::filesystem::create_directories(d);
  {
    // A plausible-looking case: a tabulated x acceleration of 400 000 rows.
    std::string text = "crash:\n  acceleration:\n    x:\n      units: [s, g]\n      points:\n";
    for (int i = 0; text.size() < (10u << 20); ++i) text += "        - [" + std::to_string(i * 1e-6) + ", 1.0]\n";
    std::ofstream(d / "huge.yaml", std::ios::binary) << text;
  }
  ASSERT_GE(std::filesystem::file_size(d / "huge.yaml"), 10u << 20);
  const Result r = run("run " + (d / "huge.yaml").string() + " -o " + (d / "out").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("huge.yaml: is larger than 8388608 bytes"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(d / "out"));
  std::filesystem::remove_all(d);
}

}  // namespace
