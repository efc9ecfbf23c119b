#pragma once
// Time histories at the output interval: the rows of channels.csv. Storage is reserved before the
// run so that recording a row inside the integration never allocates.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace seatsim {

struct ChannelTable {
  std::vector<std::string> names;  // first is "time_s"; each name ends in its unit
  std::vector<double> values;      // row-major, names.size() per row
  std::size_t rows() const { return names.empty() ? 0 : values.size() / names.size(); }
  double at(std::size_t row, std::size_t col) const { return values[row * names.size() + col]; }
  // Column index by name, or -1.
  int column(const std::string& name) const;
};

// CSV text: a header line of names, then one line per row, numbers in shortest round-trip form.
std::string to_csv(const ChannelTable& t);

// The same text in pieces of some 64 KiB (whole rows), each handed to `sink` in order: what
// `seatsim run` streams into channels.csv, without the ~2 MB text in memory.
void write_csv_pieces(const ChannelTable& t, const std::function<void(std::string_view)>& sink);

}  // namespace seatsim
