#pragma once
// Bit-for-bit comparison for the tests that hold a faster path against the one it replaces:
// equal bit patterns, so +0 and -0 differ and a NaN equals itself.
#include <bit>
#include <cstdint>

namespace seatsim::test {

inline bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// Every coefficient of two Eigen objects of the same type (plain storage: data() and size()).
template <class M>
bool same_bits(const M& a, const M& b) {
  for (decltype(a.size()) i = 0; i < a.size(); ++i)
    if (!same_bits(a.data()[i], b.data()[i])) return false;
  return true;
}

}  // namespace seatsim::test
