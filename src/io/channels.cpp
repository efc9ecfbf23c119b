#include "io/channels.hpp"

#include <algorithm>

#include "io/shortest_double.hpp"

namespace seatsim {

int ChannelTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

void write_csv_pieces(const ChannelTable& t, const std::function<void(std::string_view)>& sink) {
  const std::size_t n = t.names.size();
  // A row is at most 24 characters and a separator per number, plus the scratch space the last
  // number's writer may touch; the buffer holds a piece of some 64 KiB and one row more.
  constexpr std::size_t kPiece = 64 * 1024;
  const std::size_t row_max = n * 25 + kShortestDoubleSpace;
  std::size_t header = 0;
  for (const std::string& name : t.names) header += name.size() + 1;
  std::string buf(std::max(header, kPiece) + row_max, '\0');
  char* const start = buf.data();
  char* p = start;
  for (std::size_t i = 0; i < n; ++i) {
    if (i) *p++ = ',';
    p = std::copy(t.names[i].begin(), t.names[i].end(), p);
  }
  *p++ = '\n';
  const double* v = t.values.data();
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (static_cast<std::size_t>(p - start) >= kPiece) {
      sink(std::string_view(start, static_cast<std::size_t>(p - start)));
      p = start;
    }
    // Each number in shortest round-trip form, the text of fmt::format("{}", x) (io/shortest_double.hpp).
    p = write_shortest_doubles(v, n, p);
    v += n;
    p[-1] = '\n';
  }
  sink(std::string_view(start, static_cast<std::size_t>(p - start)));
}

std::string to_csv(const ChannelTable& t) {
  std::string out;
  out.reserve(t.values.size() * 19 + 4096);  // ~18 characters a number in a run's table
  write_csv_pieces(t, [&](std::string_view piece) { out += piece; });
  return out;
}

}  // namespace seatsim
