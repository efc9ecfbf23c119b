#include "io/validate_text.hpp"

#include <fmt/format.h>

namespace seatsim {

std::optional<Utf8Error> first_invalid_utf8(std::string_view s) {
  // Well-formed UTF-8 (Unicode 15, Table 3-7): no overlong forms, no surrogates, at most U+10FFFF.
  int line = 1, column = 1;
  std::size_t i = 0;
  while (i < s.size()) {
    const auto b = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // range of the second byte
    if (b < 0x80) n = 1;
    else if (b >= 0xC2 && b <= 0xDF) n = 2;
    else if (b == 0xE0) n = 3, lo = 0xA0;
    else if ((b >= 0xE1 && b <= 0xEC) || b == 0xEE || b == 0xEF) n = 3;
    else if (b == 0xED) n = 3, hi = 0x9F;
    else if (b == 0xF0) n = 4, lo = 0x90;
    else if (b >= 0xF1 && b <= 0xF3) n = 4;
    else if (b == 0xF4) n = 4, hi = 0x8F;
    else return Utf8Error{i, SourceMark{line, column}};
    if (i + n > s.size()) return Utf8Error{i, SourceMark{line, column}};
    for (std::size_t k = 1; k < n; ++k) {
      const auto c = static_cast<unsigned char>(s[i + k]);
      if (k == 1 ? (c < lo || c > hi) : (c < 0x80 || c > 0xBF)) return Utf8Error{i, SourceMark{line, column}};
    }
    if (b == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += n;
  }
  return std::nullopt;
}

void check_case_text(std::string_view text, const std::string& label) {
  if (text.size() > kMaxCaseFileBytes)
    throw CaseError(label, {}, "",
                    fmt::format("is larger than {} bytes ({} MiB), the most a case file may hold; is it a case file?",
                                kMaxCaseFileBytes, kMaxCaseFileBytes >> 20));
  if (const auto at = first_invalid_utf8(text))
    throw CaseError(label, at->mark, "",
                    fmt::format("the file is not UTF-8 text: invalid byte 0x{:02X}",
                                static_cast<unsigned char>(text[at->offset])));
}

}  // namespace seatsim
