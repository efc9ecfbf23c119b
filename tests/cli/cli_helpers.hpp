#pragma once
// What the CLI tests share: running the seatsim program as a user does (stdout and stderr
// together, the exit code, or 128 + signal), fresh temporary folders, whole-file reads.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace cli_helpers {

inline const std::string kSeatsim = std::string(SEATSIM_BINARY_DIR) + "/seatsim";
inline const std::filesystem::path kSource = SEATSIM_SOURCE_DIR;

struct Result {
  int code;
  std::string out;  // stdout and stderr together
};

// A shell command line, as a user types it.
inline Result sh(const std::string& cmd) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), out};
}

// `seatsim ARGS`.
inline Result run(const std::string& args) { return sh(kSeatsim + " " + args); }

// An empty path under the temporary folder, unique to this test process.
inline std::filesystem::path tmpdir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("seatsim_cli_" + name + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

inline std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace cli_helpers
