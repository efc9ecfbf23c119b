#include "io/shortest_double.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <fmt/format.h>

namespace seatsim {
namespace shortest_double {

// "00".."99": two digits per table look-up.
constexpr char kDigitPairs[201] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

constexpr std::uint64_t kPow10[20] = {1ull,
                                      10ull,
                                      100ull,
                                      1000ull,
                                      10000ull,
                                      100000ull,
                                      1000000ull,
                                      10000000ull,
                                      100000000ull,
                                      1000000000ull,
                                      10000000000ull,
                                      100000000000ull,
                                      1000000000000ull,
                                      10000000000000ull,
                                      100000000000000ull,
                                      1000000000000000ull,
                                      10000000000000000ull,
                                      100000000000000000ull,
                                      1000000000000000000ull,
                                      10000000000000000000ull};

// Decimal digits of n (n >= 1 has floor(log10 n) + 1; 0 has 1, as fmt's count_digits).
// log10(2) ~ 1233/4096 turns the bit width into a digit estimate that is exact or one low.
// n | 1 has the digits of n (powers of ten above 1 are even) and gives 0 its one digit.
int count_digits(std::uint64_t n) {
  n |= 1;
  const int t = (static_cast<int>(std::bit_width(n)) * 1233) >> 12;
  return t + (n >= kPow10[t] ? 1 : 0);
}

}  // namespace shortest_double

// n/10^6 as a fixed-point number with 57 fraction bits, y = n * ceil(2^57/10^6): the top bits
// are the first two digits, and each multiplication of the fraction by 100 brings up the next
// two (James Anhalt's "jeaiii" method). The scale exceeds 2^57/10^6 by under one unit, so y is
// high by under n/2^57 < 7e-10 of the first pair's unit; three multiplications by 100 grow that
// to under 7e-4 of the last pair's unit, short of the next digit (the true fractions are whole
// hundredths). tests/io/shortest_double_test checks all 10^8 values of n.

namespace shortest_double {
inline void eight_digits(char* p, std::uint32_t n) {
  constexpr std::uint64_t kScale = (std::uint64_t{1} << 57) / 1000000 + 1;
  constexpr std::uint64_t kFraction = (std::uint64_t{1} << 57) - 1;
  std::uint64_t y = std::uint64_t{n} * kScale;
  std::memcpy(p, shortest_double::kDigitPairs + 2 * (y >> 57), 2);
  y = (y & kFraction) * 100;
  std::memcpy(p + 2, shortest_double::kDigitPairs + 2 * (y >> 57), 2);
  y = (y & kFraction) * 100;
  std::memcpy(p + 4, shortest_double::kDigitPairs + 2 * (y >> 57), 2);
  y = (y & kFraction) * 100;
  std::memcpy(p + 6, shortest_double::kDigitPairs + 2 * (y >> 57), 2);
}
}  // namespace shortest_double

void write_eight_digits(char* p, std::uint32_t n) { shortest_double::eight_digits(p, n); }

namespace shortest_double {

// The digits of n < 10^17 as 24 characters with leading zeros at buf (buf[0..24)); the last
// `count_digits(n)` of them are n's.
inline void write_digits24(char* buf, std::uint64_t n) {
  constexpr std::uint64_t k8 = 100000000ull;
  if (n < k8) {
    eight_digits(buf + 16, static_cast<std::uint32_t>(n));
    return;
  }
  std::uint64_t high = n / k8;
  eight_digits(buf + 16, static_cast<std::uint32_t>(n - high * k8));
  const std::uint64_t top = high / k8;  // the 17th digit, 0..9
  eight_digits(buf + 8, static_cast<std::uint32_t>(high - top * k8));
  buf[7] = static_cast<char>('0' + top);
}

// Fixed-size copies (at most 17 digits are ever needed): a register move each, no memcpy call.
inline void copy24(char* dst, const char* src) {
  char tmp[24];
  std::memcpy(tmp, src, 24);
  std::memcpy(dst, tmp, 24);
}

}  // namespace shortest_double

char* write_shortest_double(double x, char* out) {
  using shortest_double::copy24, shortest_double::count_digits, shortest_double::kDigitPairs,
      shortest_double::write_digits24;
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  constexpr std::uint64_t kExponentMask = 0x7ff0000000000000ull;
  if ((bits & kExponentMask) == kExponentMask) return fmt::format_to(out, "{}", x);  // nan, inf (fmt's words)
  if (bits >> 63) *out++ = '-';
  if ((bits << 1) == 0) {  // +-0, some 6% of a run's numbers (unused axes): no digit search
    *out = '0';
    return out + 1;
  }
  const auto dec = fmt::detail::dragonbox::to_decimal(std::fabs(x));
  const int size = count_digits(dec.significand);
  // The digits in a scratch buffer, with 24 readable bytes from their start for copy24.
  char scratch[48] = {};
  write_digits24(scratch, dec.significand);
  const char* digits = scratch + 24 - size;
  const int output_exp = dec.exponent + size - 1;  // x = d.ddd * 10^output_exp
  if (output_exp < -4 || output_exp >= 16) {
    // d[.ddd]e+XX (fmt: the point only with more than one digit; two exponent digits at least).
    out[0] = digits[0];
    if (size > 1) {
      out[1] = '.';
      copy24(out + 2, digits + 1);
      out += size + 1;
    } else {
      out += 1;
    }
    *out++ = 'e';
    int e = output_exp;
    if (e < 0) {
      *out++ = '-';
      e = -e;
    } else {
      *out++ = '+';
    }
    if (e >= 100) {
      *out++ = static_cast<char>('0' + e / 100);
      e %= 100;
    }
    std::memcpy(out, kDigitPairs + 2 * e, 2);
    return out + 2;
  }
  const int point = dec.exponent + size;  // digits before the decimal point
  if (dec.exponent >= 0) {
    // 1234e5 -> 123400000 (point <= 16 here).
    copy24(out, digits);
    std::memset(out + size, '0', 16);
    return out + point;
  }
  if (point > 0) {
    // 1234e-2 -> 12.34 (1 <= point <= 16, and size - point <= 16 digits after the point).
    copy24(out, digits);
    out[point] = '.';
    copy24(out + point + 1, digits + point);
    return out + size + 1;
  }
  // 1234e-6 -> 0.001234 (0 <= -point <= 3).
  std::memcpy(out, "0.000", 5);
  copy24(out + 2 - point, digits);
  return out + 2 - point + size;
}

}  // namespace seatsim
