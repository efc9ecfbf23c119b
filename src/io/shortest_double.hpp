#pragma once
// The shortest decimal text that reads back to the same double, written without fmt's general
// formatting machinery: Dragonbox gives the digits (the shortest round-trip significand and
// its exponent; fmt's algorithm with a full table of powers of ten), and this file lays them out exactly as fmt::format("{}", x) does
// (fmt 9 do_write_float, default specs): fixed notation for decimal exponents in [-4, 16),
// otherwise d.ddde+XX with at least two exponent digits; "-0" for negative zero; nan/inf as fmt.
// channels.csv writes some 10^5 numbers a run, and fmt's layout step cost ~250 instructions each.
#include <cstddef>
#include <cstdint>

namespace seatsim {

// Bytes `write_shortest_double` may touch past `out` (the text is at most 24 characters,
// "-2.2250738585072014e-308"; the digit copies are fixed-size and run beyond it).
inline constexpr std::size_t kShortestDoubleSpace = 64;

// Writes x at `out` (which must have kShortestDoubleSpace writable bytes) and returns the end of
// the text. Identical to fmt::format("{}", x) for every double (tests/io/shortest_double_test).
char* write_shortest_double(double x, char* out);

// The n numbers at `values`, each as write_shortest_double writes it and followed by ',', at
// `out` (which must have 25 bytes a number and kShortestDoubleSpace more writable); returns the
// end. A channels.csv row in one call.
char* write_shortest_doubles(const double* values, std::size_t n, char* out);

// The shortest decimal significand and exponent of a positive finite x (x = significand *
// 10^exponent, the closest such when several are shortest): fmt::detail::dragonbox::to_decimal's.
struct Decimal64 {
  std::uint64_t significand;
  int exponent;
};
Decimal64 shortest_decimal(double x);

// The 8 decimal digits of n < 10^8, leading zeros included, at p[0..8).
void write_eight_digits(char* p, std::uint32_t n);

}  // namespace seatsim
