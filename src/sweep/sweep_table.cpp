#include "sweep/sweep_table.hpp"

#include <fmt/format.h>

#include <set>

namespace seatsim {

std::string csv_cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_unsigned()) return fmt::format("{}", v.get<std::uint64_t>());
  if (v.is_number_integer()) return fmt::format("{}", v.get<std::int64_t>());
  if (v.is_number_float()) return fmt::format("{}", v.get<double>());
  const std::string s = v.is_string() ? v.get<std::string>() : v.dump();
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + '"';
}

bool key_path_less(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  while (i < a.size() && j < b.size()) {
    if (digit(a[i]) && digit(b[j])) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && digit(a[ie])) ++ie;
      while (je < b.size() && digit(b[je])) ++je;
      // Numbers without leading zeros: the longer is larger, else compare digit by digit.
      if (ie - i != je - j) return ie - i < je - j;
      if (const int c = a.compare(i, ie - i, b, j, je - j); c != 0) return c < 0;
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
      ++i;
      ++j;
    }
  }
  if ((a.size() - i) != (b.size() - j)) return a.size() - i < b.size() - j;
  return a < b;  // equal under the rule above only if equal
}

std::string sweep_csv(const std::vector<std::string>& parameter_columns, const std::vector<SweepRow>& rows, std::size_t runs) {
  std::set<std::string, bool (*)(const std::string&, const std::string&)> keys(key_path_less);  // sorted union
  for (const auto& r : rows)
    for (const auto& [k, v] : r.results) keys.insert(k);
  std::string out = "run_index,run_seed,run_status,run_message";
  for (const auto& c : parameter_columns) out += ',' + csv_cell(c);
  for (const auto& k : keys) out += ',' + csv_cell(k);
  out += '\n';
  const std::size_t width = parameter_columns.size() + keys.size();
  std::size_t next = 0;
  auto empty_row = [&](std::size_t i) {
    out += fmt::format("{},,not_run,", i);
    out += std::string(width, ',');
    out += '\n';
  };
  for (const auto& r : rows) {
    while (next < r.index) empty_row(next++);
    out += fmt::format("{},{},{},{}", r.index, r.seed, csv_cell(r.status), csv_cell(r.message));
    for (const auto& c : parameter_columns) {
      out += ',';
      if (const auto it = r.parameters.find(c); it != r.parameters.end()) out += csv_cell(it->second);
    }
    for (const auto& k : keys) {
      out += ',';
      if (const auto it = r.results.find(k); it != r.results.end()) out += csv_cell(it->second);
    }
    out += '\n';
    next = r.index + 1;
  }
  while (next < runs) empty_row(next++);
  return out;
}

}  // namespace seatsim
