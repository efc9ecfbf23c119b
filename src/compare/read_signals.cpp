#include "compare/read_signals.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace seatsim {
namespace {

constexpr double kG = 9.80665;        // m/s^2 per g (standard gravity)
constexpr double kLbf = 4.4482216152605;  // N per lbf (exact definition)
constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct UnitRow {
  std::string_view token;  // as a CSV suffix
  double factor;
  std::string_view si;
};
// CSV unit suffixes (seatsim's channels.csv names and those `seatsim injury` accepts).
constexpr std::array<UnitRow, 20> kCsvUnits{{
    {"m_s2", 1.0, "m/s^2"},        {"g", kG, "m/s^2"},          {"N_m", 1.0, "N m"},
    {"lbf_ft", kLbf * 0.3048, "N m"}, {"lbf_in", kLbf * 0.0254, "N m"}, {"kN", 1e3, "N"},
    {"lbf", kLbf, "N"},            {"N", 1.0, "N"},             {"m_s", 1.0, "m/s"},
    {"mm", 1e-3, "m"},             {"m", 1.0, "m"},             {"rad_s", 1.0, "rad/s"},
    {"deg_s", kDeg, "rad/s"},      {"rad_s2", 1.0, "rad/s^2"},  {"deg", kDeg, "rad"},
    {"rad", 1.0, "rad"},           {"1", 1.0, "1"},             {"s", 1.0, "s"},
    {"ms", 1e-3, "s"},             {"J", 1.0, "J"},
}};
// ISO-MME `Unit` values (ISO/TS 13499 writes SI: m/s**2, N, Nm, ...; criteria.md 8).
const std::map<std::string, std::pair<double, std::string>>& isomme_units() {
  static const std::map<std::string, std::pair<double, std::string>> u = {
      {"m/s**2", {1.0, "m/s^2"}}, {"m/s^2", {1.0, "m/s^2"}}, {"m/s2", {1.0, "m/s^2"}}, {"g", {kG, "m/s^2"}},
      {"N", {1.0, "N"}},          {"kN", {1e3, "N"}},        {"Nm", {1.0, "N m"}},     {"N*m", {1.0, "N m"}},
      {"N.m", {1.0, "N m"}},      {"m", {1.0, "m"}},         {"mm", {1e-3, "m"}},      {"m/s", {1.0, "m/s"}},
      {"rad", {1.0, "rad"}},      {"deg", {kDeg, "rad"}},    {"rad/s", {1.0, "rad/s"}}, {"deg/s", {kDeg, "rad/s"}},
      {"s", {1.0, "s"}},          {"1", {1.0, "1"}},
  };
  return u;
}

bool parse_double(std::string_view s, double& out) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  if (s.empty()) return false;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size() && !std::isinf(out);  // nan: "no value"
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, sep)) out.push_back(trim(cell));
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

void check_increasing(const std::vector<double>& t, const std::string& where) {
  for (std::size_t i = 1; i < t.size(); ++i)
    if (!(t[i] > t[i - 1]))
      throw SignalReadError(fmt::format("{}: time is not strictly increasing at sample {}", where, i + 1));
}

}  // namespace

bool split_unit_suffix(std::string_view col, UnitSuffix& out) {
  const UnitRow* best = nullptr;
  for (const UnitRow& u : kCsvUnits) {
    if (col.size() <= u.token.size() + 1) continue;
    if (col.substr(col.size() - u.token.size()) != u.token || col[col.size() - u.token.size() - 1] != '_') continue;
    if (best == nullptr || u.token.size() > best->token.size()) best = &u;
  }
  if (best == nullptr) return false;
  out.base = std::string(col.substr(0, col.size() - best->token.size() - 1));
  out.factor = best->factor;
  out.si_unit = std::string(best->si);
  return true;
}

std::vector<Signal> read_signal_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw SignalReadError(fmt::format("{}: cannot open", file.string()));
  std::string line;
  if (!std::getline(in, line)) throw SignalReadError(fmt::format("{}:1: empty file, expected a header row", file.string()));
  const std::vector<std::string> head = split(line, ',');
  double time_factor = 1.0;
  if (head.empty() || (head[0] != "time_s" && head[0] != "time_ms"))
    throw SignalReadError(fmt::format("{}:1: column 1: expected 'time_s' or 'time_ms', found '{}'", file.string(),
                                      head.empty() ? "" : head[0]));
  if (head[0] == "time_ms") time_factor = 1e-3;
  std::vector<Signal> sig(head.size() - 1);
  std::vector<double> factor(head.size() - 1);
  for (std::size_t k = 1; k < head.size(); ++k) {
    UnitSuffix u;
    if (!split_unit_suffix(head[k], u))
      throw SignalReadError(fmt::format("{}:1: column {} '{}': the name must end in its unit (e.g. _g, _m_s2, _N, "
                                        "_kN, _lbf, _N_m, _m, _mm, _m_s, _deg, _rad, _1)",
                                        file.string(), k + 1, head[k]));
    sig[k - 1].name = u.base;
    sig[k - 1].unit = u.si_unit;
    factor[k - 1] = u.factor;
  }
  std::vector<double> time;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    const std::vector<std::string> cells = split(line, ',');
    if (cells.size() != head.size())
      throw SignalReadError(fmt::format("{}:{}: {} values, expected {} (one per header column)", file.string(), line_no,
                                        cells.size(), head.size()));
    double v = 0;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (!parse_double(cells[k], v))
        throw SignalReadError(fmt::format("{}:{}: column {} ('{}'): expected a number, found '{}'", file.string(),
                                          line_no, k + 1, head[k], cells[k]));
      if (k == 0) time.push_back(v * time_factor);
      else sig[k - 1].value.push_back(v * factor[k - 1]);
    }
  }
  if (time.size() < 3) throw SignalReadError(fmt::format("{}: fewer than 3 rows of data", file.string()));
  check_increasing(time, file.string());
  for (Signal& s : sig) s.time = time;
  return sig;
}

std::vector<Signal> read_isomme_folder(const std::filesystem::path& folder) {
  const std::filesystem::path chdir = folder / "Channel";
  if (!std::filesystem::is_directory(chdir))
    throw SignalReadError(fmt::format("{}: not an ISO-MME test folder (no Channel/ sub-folder)", folder.string()));
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(chdir)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && ext.size() == 4 && std::all_of(ext.begin() + 1, ext.end(), ::isdigit)) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());  // channel order 001, 002, ...
  if (files.empty()) throw SignalReadError(fmt::format("{}: no channel files (<test>.001 ...)", chdir.string()));
  std::vector<Signal> out;
  for (const auto& f : files) {
    std::ifstream in(f);
    if (!in) throw SignalReadError(fmt::format("{}: cannot open", f.string()));
    std::map<std::string, std::pair<std::string, int>> hdr;  // key -> (value, line)
    std::vector<double> data;
    std::string line;
    int line_no = 0;
    bool in_data = false;
    while (std::getline(in, line)) {
      ++line_no;
      const std::string t = trim(line);
      if (t.empty()) continue;
      double v = 0;
      if (!in_data) {
        const auto colon = line.find(':');
        if (colon != std::string::npos && !parse_double(t, v)) {
          hdr[trim(line.substr(0, colon))] = {trim(line.substr(colon + 1)), line_no};
          continue;
        }
        in_data = true;
      }
      if (!parse_double(t, v))
        throw SignalReadError(fmt::format("{}:{}: expected a sample value, found '{}'{}", f.string(), line_no, t,
                                          t == "NOVALUE" ? " (NOVALUE samples are not supported)" : ""));
      data.push_back(v);
    }
    auto need = [&](const char* key) -> const std::pair<std::string, int>& {
      const auto it = hdr.find(key);
      if (it == hdr.end() || it->second.first == "NOVALUE")
        throw SignalReadError(fmt::format("{}: header '{}' missing", f.string(), key));
      return it->second;
    };
    auto need_number = [&](const char* key) {
      const auto& [text, ln] = need(key);
      double v = 0;
      if (!parse_double(text, v))
        throw SignalReadError(fmt::format("{}:{}: '{}': expected a number, found '{}'", f.string(), ln, key, text));
      return v;
    };
    if (const auto it = hdr.find("Reference channel"); it != hdr.end() && it->second.first != "implicit")
      throw SignalReadError(fmt::format("{}:{}: 'Reference channel' is '{}': only implicit time bases are supported",
                                        f.string(), it->second.second, it->second.first));
    Signal s;
    s.name = need("Channel code").first;
    const auto& [unit_text, unit_line] = need("Unit");
    const auto u = isomme_units().find(unit_text);
    if (u == isomme_units().end())
      throw SignalReadError(fmt::format("{}:{}: unit '{}' not known (expected m/s**2, g, N, kN, Nm, m, mm, m/s, rad, deg)",
                                        f.string(), unit_line, unit_text));
    s.unit = u->second.second;
    const double t0 = need_number("Time of first sample"), dt = need_number("Sampling interval");
    if (!(dt > 0)) throw SignalReadError(fmt::format("{}: 'Sampling interval' must be > 0", f.string()));
    if (hdr.count("Number of samples")) {
      const double n = need_number("Number of samples");
      if (n != static_cast<double>(data.size()))
        throw SignalReadError(fmt::format("{}: 'Number of samples' says {}, the file has {}", f.string(), n, data.size()));
    }
    if (data.size() < 3) throw SignalReadError(fmt::format("{}: fewer than 3 samples", f.string()));
    for (std::size_t i = 0; i < data.size(); ++i) {
      s.time.push_back(t0 + static_cast<double>(i) * dt);
      s.value.push_back(data[i] * u->second.first);
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<Signal> read_signals(const std::filesystem::path& p) {
  if (std::filesystem::is_directory(p)) return read_isomme_folder(p);
  return read_signal_csv(p);
}

}  // namespace seatsim
