#include "io/channels.hpp"

#include <algorithm>

#include "io/shortest_double.hpp"

namespace seatsim {

int ChannelTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

std::string to_csv(const ChannelTable& t) {
  std::size_t header = 0;
  for (const std::string& name : t.names) header += name.size() + 1;
  // One allocation for the whole text: at most 24 characters and a separator per number, and the
  // scratch space the last number's writer may touch; cut to the written length at the end.
  std::string out(header + t.values.size() * 25 + kShortestDoubleSpace, '\0');
  char* p = out.data();
  for (std::size_t i = 0; i < t.names.size(); ++i) {
    if (i) *p++ = ',';
    p = std::copy(t.names[i].begin(), t.names[i].end(), p);
  }
  *p++ = '\n';
  const std::size_t n = t.names.size();
  const double* v = t.values.data();
  for (std::size_t r = 0; r < t.rows(); ++r) {
    // Each number in shortest round-trip form, the text of fmt::format("{}", x) (io/shortest_double.hpp).
    for (std::size_t c = 0; c < n; ++c) {
      p = write_shortest_double(*v++, p);
      *p++ = ',';
    }
    p[-1] = '\n';
  }
  out.resize(static_cast<std::size_t>(p - out.data()));
  return out;
}

}  // namespace seatsim
