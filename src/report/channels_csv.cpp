#include "report/channels_csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_set>

#include <fmt/format.h>

#include "report/report_error.hpp"

namespace seatsim {
namespace {

// The units of channels.csv (seatsim output contract), longest first so that "_m_s2" is found
// before "_m_s" and "_s", "_N_m" before "_m", "_rad_s" before "_s".
constexpr std::array<std::string_view, 12> kUnitSuffixes = {
    "_m_s2", "_rad_s", "_m_s", "_N_m", "_deg", "_rad", "_g", "_N", "_m", "_s", "_J", "_1"};

bool valid_name(std::string_view name) {
  if (name.empty()) return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
                    (c >= 'A' && c <= 'Z');  // unit letters (N, J) are upper case
    if (!ok) return false;
  }
  return true;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// A field as a double; std::from_chars takes "nan", "inf", "-inf" but no leading '+'.
bool parse_number(std::string_view s, double& out) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

// Splits one line into fields; quotes are not part of the channels.csv contract (names are
// identifiers, values numbers), so a quote is reported rather than half-handled.
template <typename F>
void for_each_field(std::string_view line, F&& f) {
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == ',') {
      f(line.substr(start, i - start), start + 1);
      start = i + 1;
    }
  }
}

}  // namespace

std::string_view channel_unit_suffix(std::string_view name) {
  for (std::string_view s : kUnitSuffixes) {
    if (name.size() > s.size() && name.substr(name.size() - s.size()) == s) return s;
  }
  return {};
}

ChannelColumns parse_channels_csv(std::string_view csv, const std::string& source) {
  ChannelColumns t;
  std::size_t pos = 0;
  int line_no = 0;
  bool header_done = false;
  double last_time = -INFINITY;
  while (pos < csv.size()) {
    std::size_t nl = csv.find('\n', pos);
    if (nl == std::string_view::npos) nl = csv.size();
    std::string_view line = csv.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (trim(line).empty()) continue;
    if (line.find('"') != std::string_view::npos) {
      throw ReportError(fmt::format("{}:{}: quoted fields are not part of channels.csv", source, line_no));
    }
    if (!header_done) {
      std::unordered_set<std::string> seen;
      for_each_field(line, [&](std::string_view field, std::size_t col) {
        const std::string name(trim(field));
        if (!valid_name(name)) {
          throw ReportError(fmt::format("{}:{}:{}: channel name '{}' is not an identifier [A-Za-z0-9_]",
                                        source, line_no, col, name));
        }
        if (!seen.insert(name).second) {
          throw ReportError(fmt::format("{}:{}:{}: channel '{}' appears twice", source, line_no, col, name));
        }
        t.names.push_back(name);
      });
      if (t.names.front() != "time_s") {
        throw ReportError(fmt::format("{}:{}:1: first column is '{}', expected 'time_s'", source, line_no,
                                      t.names.front()));
      }
      t.columns.resize(t.names.size());
      header_done = true;
      continue;
    }
    std::size_t c = 0;
    for_each_field(line, [&](std::string_view field, std::size_t col) {
      if (c >= t.names.size()) {
        throw ReportError(fmt::format("{}:{}:{}: more fields than the {} columns of the header", source,
                                      line_no, col, t.names.size()));
      }
      double v = 0.0;
      if (!parse_number(field, v)) {
        throw ReportError(fmt::format("{}:{}:{}: {} is '{}', expected a number", source, line_no, col,
                                      t.names[c], trim(field)));
      }
      t.columns[c].push_back(v);
      ++c;
    });
    if (c != t.names.size()) {
      throw ReportError(fmt::format("{}:{}: {} fields, expected {} as in the header", source, line_no, c,
                                    t.names.size()));
    }
    const double time = t.columns[0].back();
    if (!std::isfinite(time) || time < last_time) {
      throw ReportError(fmt::format("{}:{}:1: time_s is {} after {}, expected a finite, non-decreasing time",
                                    source, line_no, time, last_time));
    }
    last_time = time;
  }
  if (!header_done) throw ReportError(fmt::format("{}: empty file, expected a header 'time_s,...'", source));
  if (t.rows() == 0) throw ReportError(fmt::format("{}: no data rows after the header", source));
  return t;
}

void check_channel_table(const ChannelTable& table, const std::string& source) {
  // Line numbers of the messages are those of the file the table becomes: the header is line 1.
  std::unordered_set<std::string_view> seen;
  std::size_t col = 1;  // byte column of the name in the header line, as the reader reports it
  for (const std::string& name : table.names) {
    if (!valid_name(name))
      throw ReportError(fmt::format("{}:1:{}: channel name '{}' is not an identifier [A-Za-z0-9_]", source, col, name));
    if (!seen.insert(name).second) throw ReportError(fmt::format("{}:1:{}: channel '{}' appears twice", source, col, name));
    col += name.size() + 1;
  }
  if (table.names.empty()) throw ReportError(fmt::format("{}: empty file, expected a header 'time_s,...'", source));
  if (table.names.front() != "time_s")
    throw ReportError(fmt::format("{}:1:1: first column is '{}', expected 'time_s'", source, table.names.front()));
  const std::size_t n = table.names.size(), rows = table.rows();
  if (rows == 0) throw ReportError(fmt::format("{}: no data rows after the header", source));
  double last_time = -INFINITY;
  for (std::size_t r = 0; r < rows; ++r) {
    const double v = table.values[r * n];
    const double time = std::isnan(v) ? std::copysign(std::numeric_limits<double>::quiet_NaN(), v) : v;
    if (!std::isfinite(time) || time < last_time)
      throw ReportError(fmt::format("{}:{}:1: time_s is {} after {}, expected a finite, non-decreasing time", source,
                                    r + 2, time, last_time));
    last_time = time;
  }
}

ChannelColumns channel_columns(const ChannelTable& table, const std::string& source) {
  check_channel_table(table, source);
  ChannelColumns t;
  t.names = table.names;
  const std::size_t n = t.names.size(), rows = table.rows();
  t.columns.assign(n, std::vector<double>(rows));
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < n; ++c) {
      const double v = table.values[r * n + c];
      t.columns[c][r] = std::isnan(v) ? std::copysign(std::numeric_limits<double>::quiet_NaN(), v) : v;
    }
  }
  return t;
}

ChannelColumns read_channels_csv(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ReportError(fmt::format("{}: cannot be read (missing?)", path.string()));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ReportError(fmt::format("{}: read error", path.string()));
  return parse_channels_csv(ss.str(), path.string());
}

}  // namespace seatsim
