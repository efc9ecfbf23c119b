#pragma once
// Checks on the raw text of a case file before YAML sees it (hardening, issue 11): a size bound,
// so a wrong file (a log, a binary, /dev/zero) is refused quickly instead of read to the end, and
// UTF-8, which YAML requires and the JSON outputs need (a name with an invalid byte would otherwise
// fail only when summary.json is written, after the whole run).
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "io/case.hpp"

namespace seatsim {

// The largest case file accepted, bytes. The biggest legitimate content is tabulated
// accelerations: six channels of a measured pulse at 50 kHz over 0.3 s are 90 000 rows of about
// 25 bytes, 2.3 MB; 8 MiB leaves room for four times that.
inline constexpr std::size_t kMaxCaseFileBytes = 8u << 20;

// Throws CaseError (file:line:col) at the first byte that is not valid UTF-8, or when the text
// is longer than kMaxCaseFileBytes.
void check_case_text(std::string_view text, const std::string& file_label);

// The first invalid UTF-8 sequence: its byte offset and its line and column (1-based, columns
// counted in characters).
struct Utf8Error {
  std::size_t offset = 0;
  SourceMark mark;
};
std::optional<Utf8Error> first_invalid_utf8(std::string_view text);

}  // namespace seatsim
