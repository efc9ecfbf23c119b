#include "injury/channel_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <fstream>

#include "injury/resample.hpp"
#include "math/types.hpp"

namespace seatsim {

namespace {

// Exact definitions: lbf = 0.45359237 kg x 9.80665 m/s^2; ft = 0.3048 m; in = 0.0254 m.

struct UnitSuffix {
  std::string_view token;  // as written after the last '_' group, e.g. "m_s2"
  ChannelQuantity quantity;
  double to_si;
};
constexpr UnitSuffix kUnits[] = {
    {"m_s2", ChannelQuantity::kAcceleration, 1.0},
    {"g", ChannelQuantity::kAcceleration, kStandardGravity},
    {"N_m", ChannelQuantity::kMoment, 1.0},
    {"lbf_ft", ChannelQuantity::kMoment, kPoundForce * 0.3048},
    {"lbf_in", ChannelQuantity::kMoment, kPoundForce * 0.0254},
    {"kN", ChannelQuantity::kForce, 1000.0},
    {"lbf", ChannelQuantity::kForce, kPoundForce},
    {"N", ChannelQuantity::kForce, 1.0},
};

std::string_view quantity_name(ChannelQuantity q) {
  switch (q) {
    case ChannelQuantity::kAcceleration: return "an acceleration (_g or _m_s2)";
    case ChannelQuantity::kForce: return "a force (_N, _kN or _lbf)";
    case ChannelQuantity::kMoment: return "a moment (_N_m, _lbf_ft or _lbf_in)";
  }
  return "";
}

const UnitSuffix* find_unit(std::string_view token) {
  for (const UnitSuffix& u : kUnits)
    if (u.token == token) return &u;
  return nullptr;
}

// Splits "head_ax_m_s2" into ("head_ax", unit). The longest matching suffix wins.
std::optional<std::pair<std::string_view, const UnitSuffix*>> split_suffix(std::string_view h) {
  const UnitSuffix* best = nullptr;
  for (const UnitSuffix& u : kUnits) {
    if (h.size() > u.token.size() + 1 && h.ends_with(u.token) &&
        h[h.size() - u.token.size() - 1] == '_' && (!best || u.token.size() > best->token.size()))
      best = &u;
  }
  if (!best) return std::nullopt;
  return std::make_pair(h.substr(0, h.size() - best->token.size() - 1), best);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '"')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '"'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_cells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

}  // namespace

ColumnMapping parse_column_mapping(std::string_view text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0 || eq + 1 == text.size())
    throw ChannelCsvError(fmt::format(
        "--map '{}': expected CHANNEL=COLUMN or CHANNEL=COLUMN:UNIT, e.g. head_ax=HEADX:g", text));
  const std::string_view name = text.substr(0, eq);
  const auto channel = find_channel(name);
  if (!channel)
    throw ChannelCsvError(fmt::format("--map '{}': '{}' is not a seatsim channel (expected one of "
                                      "head_ax, ..., lap_right_tension; see docs/injury.md)",
                                      text, name));
  std::string_view column = text.substr(eq + 1);
  ColumnMapping m{*channel, std::string(column), std::nullopt};
  const std::size_t colon = column.rfind(':');
  if (colon != std::string_view::npos) {
    const std::string_view unit = column.substr(colon + 1);
    if (!find_unit(unit))
      throw ChannelCsvError(fmt::format(
          "--map '{}': unknown unit '{}' (expected g, m_s2, N, kN, lbf, N_m, lbf_ft or lbf_in)",
          text, unit));
    m.column = std::string(column.substr(0, colon));
    m.unit = std::string(unit);
  }
  return m;
}

MeasuredChannels parse_channel_csv(std::istream& in, std::string_view source,
                                   const std::vector<ColumnMapping>& mappings) {
  // Header (first line that is neither blank nor a '#' comment).
  std::string line;
  std::size_t line_no = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string_view t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    for (std::string_view c : split_cells(line)) header.emplace_back(c);
    break;
  }
  if (header.empty()) throw ChannelCsvError(fmt::format("{}: no header line found", source));
  double time_scale = 0.0;
  if (header[0] == "time_s") time_scale = 1.0;
  else if (header[0] == "time_ms") time_scale = 1e-3;
  else
    throw ChannelCsvError(fmt::format(
        "{}: line {}, column 1 '{}': expected the time column 'time_s' or 'time_ms'", source,
        line_no, header[0]));

  // Column -> (channel, scale to SI).
  struct Target {
    std::size_t column;
    Channel channel;
    double to_si;
  };
  std::vector<Target> targets;
  MeasuredChannels out;
  std::array<bool, kChannelCount> taken{};
  auto add_target = [&](std::size_t col, Channel ch, const UnitSuffix* unit) {
    const ChannelInfo& info = channel_info(ch);
    if (unit->quantity != info.quantity)
      throw ChannelCsvError(fmt::format("{}: column {} '{}': unit '{}' given, but {} is {}",
                                        source, col + 1, header[col], unit->token, info.name,
                                        quantity_name(info.quantity)));
    if (taken[static_cast<std::size_t>(ch)])
      throw ChannelCsvError(fmt::format("{}: column {} '{}': channel {} is given twice", source,
                                        col + 1, header[col], info.name));
    taken[static_cast<std::size_t>(ch)] = true;
    targets.push_back({col, ch, unit->to_si});
  };
  std::vector<bool> used(header.size(), false);
  std::array<bool, kChannelCount> mapped{};
  for (const ColumnMapping& m : mappings) {
    const auto it = std::find(header.begin() + 1, header.end(), m.column);
    if (it == header.end())
      throw ChannelCsvError(fmt::format("{}: column '{}' (mapped to {}) is not in the header",
                                        source, m.column, channel_info(m.channel).name));
    const std::size_t col = static_cast<std::size_t>(it - header.begin());
    const UnitSuffix* unit = nullptr;
    if (m.unit) {
      unit = find_unit(*m.unit);
    } else if (const auto split = split_suffix(m.column)) {
      unit = split->second;
    }
    if (!unit)
      throw ChannelCsvError(fmt::format(
          "{}: column {} '{}' (mapped to {}): no unit; add a suffix or write {}={}:UNIT", source,
          col + 1, m.column, channel_info(m.channel).name, channel_info(m.channel).name,
          m.column));
    add_target(col, m.channel, unit);
    used[col] = true;
    mapped[static_cast<std::size_t>(m.channel)] = true;
  }
  for (std::size_t col = 1; col < header.size(); ++col) {
    if (used[col]) continue;
    const auto split = split_suffix(header[col]);
    const auto channel = split ? find_channel(split->first) : std::nullopt;
    if (!channel) {
      out.ignored_columns.push_back(header[col]);
      continue;
    }
    if (mapped[static_cast<std::size_t>(*channel)]) {
      out.ignored_columns.push_back(header[col]);  // a --map supplies this channel instead
      continue;
    }
    add_target(col, *channel, split->second);
  }

  // Data rows.
  std::vector<double> time;
  std::vector<std::vector<double>> data(targets.size());
  while (std::getline(in, line)) {
    ++line_no;
    const std::string_view t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    const auto cells = split_cells(line);
    if (cells.size() != header.size())
      throw ChannelCsvError(fmt::format("{}: line {}: {} values, expected {} (one per header column)",
                                        source, line_no, cells.size(), header.size()));
    auto number = [&](std::size_t col) {
      double v = 0.0;
      const std::string_view c = cells[col];
      const auto [ptr, ec] = std::from_chars(c.data(), c.data() + c.size(), v);
      if (ec != std::errc() || ptr != c.data() + c.size() || !std::isfinite(v))
        throw ChannelCsvError(fmt::format("{}: line {}, column {} '{}': '{}' is not a number",
                                          source, line_no, col + 1, header[col], c));
      return v;
    };
    const double ts = number(0) * time_scale;
    if (!time.empty() && !(ts > time.back()))
      throw ChannelCsvError(fmt::format(
          "{}: line {}, column 1 '{}': time {} s is not after the previous sample ({} s)", source,
          line_no, header[0], ts, time.back()));
    time.push_back(ts);
    for (std::size_t k = 0; k < targets.size(); ++k)
      data[k].push_back(number(targets[k].column) * targets[k].to_si);
  }
  if (time.size() < 2)
    throw ChannelCsvError(fmt::format("{}: expected at least 2 data rows, found {}", source,
                                      time.size()));

  std::vector<double> dts(time.size() - 1);
  for (std::size_t k = 0; k + 1 < time.size(); ++k) dts[k] = time[k + 1] - time[k];
  std::nth_element(dts.begin(), dts.begin() + static_cast<std::ptrdiff_t>(dts.size() / 2), dts.end());
  out.source_rate_hz = 1.0 / dts[dts.size() / 2];
  if (out.source_rate_hz < 10000.0)
    out.notes.push_back(fmt::format("{}: sampled at {:.0f} Hz, below the 10 kHz J211 recommends "
                                    "for CFC 1000 channels; resampled linearly to 20 kHz",
                                    source, out.source_rate_hz));

  const UniformGrid grid = make_uniform_grid(time.front(), time.back(), kInjuryDt);
  out.channels.t0_s = grid.t0_s;
  out.channels.dt_s = grid.dt_s;
  for (std::size_t k = 0; k < targets.size(); ++k)
    out.channels[targets[k].channel] = resample_linear(time, data[k], grid);
  return out;
}

MeasuredChannels read_channel_csv(const std::filesystem::path& path,
                                  const std::vector<ColumnMapping>& mappings) {
  std::ifstream in(path);
  if (!in) throw ChannelCsvError(fmt::format("{}: cannot open file", path.string()));
  return parse_channel_csv(in, path.string(), mappings);
}

}  // namespace seatsim
