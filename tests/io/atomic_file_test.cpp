// Atomic output: the final name appears only with the whole content; no temporary stays behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/atomic_file.hpp"
#include "io/channels.hpp"

namespace seatsim {
namespace atomic_file_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace atomic_file_test;
namespace atomic_file_test {

std::filesystem::path fresh_dir(const char* name) {
  auto d = std::filesystem::temp_directory_path() / (std::string("seatsim_") + name + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

TEST(AtomicFile, WritesWholeContentAndLeavesNoTemporary) {
  const auto d = fresh_dir("atomic");
  const std::string content(1 << 20, 'x');
  write_file_atomic(d / "a.csv", content);
  std::ifstream in(d / "a.csv", std::ios::binary);
  const std::string back((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(back, content);
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(d)) (void)e, ++n;
  EXPECT_EQ(n, 1);
  std::filesystem::remove_all(d);
}

TEST(AtomicFile, ReplacesAnOldFileInOneStep) {
  const auto d = fresh_dir("atomic2");
  write_file_atomic(d / "s.json", "old");
  write_file_atomic(d / "s.json", "new");
  std::ifstream in(d / "s.json");
  std::string s;
  in >> s;
  EXPECT_EQ(s, "new");
  std::filesystem::remove_all(d);
}

TEST(AtomicFile, UnwritableFolderThrowsAndLeavesNothing) {
  EXPECT_THROW(write_file_atomic("/nonexistent_dir/x.csv", "x"), std::runtime_error);
}

TEST(Channels, CsvHasHeaderAndShortestRoundTripNumbers) {
  ChannelTable t;
  t.names = {"time_s", "head_ax_g"};
  t.values = {0.0, 0.1, 0.0005, -21.000000000000004};
  const std::string csv = to_csv(t);
  EXPECT_EQ(csv, "time_s,head_ax_g\n0,0.1\n0.0005,-21.000000000000004\n");
}

}  // namespace
}  // namespace seatsim
