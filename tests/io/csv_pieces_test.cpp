// channels.csv streamed in pieces (write_csv_pieces + write_file_atomic_pieces) against the text
// built number by number with fmt::format("{}") (fmt's shortest round-trip form, the
// channels.csv contract): a table of many pieces, every piece whole rows; and the atomic writer
// leaving neither file nor temporary when the producer throws.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "io/atomic_file.hpp"
#include "io/channels.hpp"

namespace seatsim {
namespace csv_pieces_test {

namespace fs = std::filesystem;

ChannelTable big_table() {
  ChannelTable t;
  t.names = {"time_s"};
  for (int c = 1; c < 241; ++c) t.names.push_back(fmt::format("channel{}_m", c));
  std::mt19937_64 rng(2026);
  std::normal_distribution<double> value(0.0, 30.0);
  for (int r = 0; r < 401; ++r) {
    t.values.push_back(r * 0.0005);
    for (int c = 1; c < 241; ++c) t.values.push_back(c % 17 == 0 ? 0.0 : value(rng) * std::pow(10.0, c % 9 - 4));
  }
  return t;
}

std::string reference_text(const ChannelTable& t) {
  std::string s;
  for (std::size_t i = 0; i < t.names.size(); ++i) s += (i ? "," : "") + t.names[i];
  s += '\n';
  for (std::size_t r = 0; r < t.rows(); ++r) {
    for (std::size_t c = 0; c < t.names.size(); ++c) s += fmt::format("{}{}", c ? "," : "", t.at(r, c));
    s += '\n';
  }
  return s;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace csv_pieces_test

TEST(CsvPieces, PiecesAreWholeRowsAndJoinToTheFmtText) {
  const ChannelTable t = csv_pieces_test::big_table();
  const std::string want = csv_pieces_test::reference_text(t);
  std::string joined;
  int pieces = 0;
  bool whole_rows = true;
  write_csv_pieces(t, [&](std::string_view p) {
    ++pieces;
    whole_rows = whole_rows && !p.empty() && p.back() == '\n';
    joined += p;
  });
  EXPECT_GT(pieces, 10);  // ~1.7 MB in pieces of ~64 KiB
  EXPECT_TRUE(whole_rows);
  EXPECT_EQ(joined, want);
  EXPECT_EQ(to_csv(t), want);
}

TEST(CsvPieces, AtomicPieceWriterWritesAllOrNothing) {
  namespace fs = std::filesystem;
  const fs::path d = fs::temp_directory_path() / ("seatsim_csv_pieces" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  const ChannelTable t = csv_pieces_test::big_table();
  write_file_atomic_pieces(d / "channels.csv", [&](const PieceSink& sink) { write_csv_pieces(t, sink); },
                           FileSync::page_cache);
  EXPECT_EQ(csv_pieces_test::slurp(d / "channels.csv"), csv_pieces_test::reference_text(t));
  // A producer that fails half-way: the previous file stays, no temporary is left.
  EXPECT_THROW(write_file_atomic_pieces(d / "channels.csv",
                                        [&](const PieceSink& sink) {
                                          sink("time_s\n0\n");
                                          throw std::runtime_error("stop");
                                        },
                                        FileSync::page_cache),
               std::runtime_error);
  EXPECT_EQ(csv_pieces_test::slurp(d / "channels.csv"), csv_pieces_test::reference_text(t));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++entries;
  EXPECT_EQ(entries, 1);
  fs::remove_all(d);
}

}  // namespace seatsim
