#include "io/channels.hpp"

#include <fmt/format.h>

namespace seatsim {

int ChannelTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

std::string to_csv(const ChannelTable& t) {
  fmt::memory_buffer out;
  for (std::size_t i = 0; i < t.names.size(); ++i) fmt::format_to(std::back_inserter(out), "{}{}", i ? "," : "", t.names[i]);
  out.push_back('\n');
  const std::size_t n = t.names.size();
  for (std::size_t r = 0; r < t.rows(); ++r) {
    for (std::size_t c = 0; c < n; ++c) {
      // fmt's default for double is the shortest representation that round-trips.
      fmt::format_to(std::back_inserter(out), "{}{}", c ? "," : "", t.values[r * n + c]);
    }
    out.push_back('\n');
  }
  return fmt::to_string(out);
}

}  // namespace seatsim
