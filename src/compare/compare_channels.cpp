#include "compare/compare_channels.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "injury/j211_filter.hpp"
#include "injury/resample.hpp"

namespace seatsim {
namespace {

bool starts_with(const std::string& s, std::string_view p) { return s.rfind(p, 0) == 0; }
bool contains(const std::string& s, std::string_view p) { return s.find(p) != std::string::npos; }

// Linear interpolation of `s` at t (clamped at the ends; only used inside the signal's span).
std::vector<double> on_grid(const std::vector<double>& time, const std::vector<double>& value, const UniformGrid& g) {
  return resample_linear(time, value, g);
}

// The signal on a 0.1 ms grid over its own span, filtered there (so the filter's end effects
// fall outside the common interval as far as the data allow), then returned as (time, value).
std::pair<std::vector<double>, std::vector<double>> filtered(const Signal& s, double time_offset,
                                                             std::optional<double> cfc) {
  std::vector<double> t(s.time);
  for (double& x : t) x -= time_offset;
  if (!cfc) return {t, s.value};
  const UniformGrid g = make_uniform_grid(t.front(), t.back(), kCompareDt);
  std::vector<double> x = on_grid(t, s.value, g);
  x = filter_j211(x, kCompareDt, *cfc);
  std::vector<double> tg(g.count);
  for (std::size_t i = 0; i < g.count; ++i) tg[i] = g.t0_s + static_cast<double>(i) * g.dt_s;
  return {tg, x};
}

void peak_of(const std::vector<double>& x, double t0, double& peak, double& at) {
  std::size_t k = 0;
  for (std::size_t i = 1; i < x.size(); ++i)
    if (std::abs(x[i]) > std::abs(x[k])) k = i;
  peak = x[k];
  at = t0 + static_cast<double>(k) * kCompareDt;
}

}  // namespace

std::optional<double> default_cfc(const std::string& n) {
  // criteria.md 6.1 (SAE J211-1 typical assignments).
  if (starts_with(n, "head_a") || starts_with(n, "pelvis_a")) return 1000.0;  // head, pelvis accelerations
  if (starts_with(n, "chest_a")) return 180.0;                                 // thoracic spine accelerations
  if (starts_with(n, "neck_upper_") || starts_with(n, "lumbar_") || starts_with(n, "femur_")) return 600.0;
  if (contains(n, "_tension") || contains(n, "_belt_load")) return 60.0;      // belt load cells
  if (starts_with(n, "aircraft_a") || starts_with(n, "aircraft_pulse")) return 60.0;  // sled / floor pulse
  if (starts_with(n, "pan_") || starts_with(n, "back_") || starts_with(n, "floor_")) return 60.0;  // seat loads
  return std::nullopt;
}

CompareResult compare_signals(const std::vector<Signal>& sim, const std::vector<Signal>& test, const CompareOptions& opt) {
  CompareResult r;
  auto find = [](const std::vector<Signal>& v, const std::string& name) -> const Signal* {
    for (const Signal& s : v)
      if (s.name == name) return &s;
    return nullptr;
  };
  // Pairs: every --map entry, then every other test channel with a sim channel of its name.
  std::vector<std::pair<const Signal*, const Signal*>> pairs;
  for (const auto& [sn, tn] : opt.map) {
    const Signal* a = find(sim, sn);
    const Signal* b = find(test, tn);
    if (a == nullptr) throw std::invalid_argument(fmt::format("--map {}={}: the run has no channel '{}'", sn, tn, sn));
    if (b == nullptr) throw std::invalid_argument(fmt::format("--map {}={}: the test has no channel '{}'", sn, tn, tn));
    pairs.emplace_back(a, b);
  }
  for (const Signal& b : test) {
    bool mapped = false;
    for (const auto& [sn, tn] : opt.map) mapped = mapped || tn == b.name;
    if (mapped || opt.map.count(b.name)) continue;
    if (const Signal* a = find(sim, b.name)) pairs.emplace_back(a, &b);
    else r.notes.push_back(fmt::format("test channel '{}' has no run channel of that name (use --map): skipped", b.name));
  }
  if (pairs.empty()) throw std::invalid_argument("no channel of the test pairs with a run channel (use --map SIM=TEST)");

  auto has_nan = [](const Signal& s) { return std::any_of(s.value.begin(), s.value.end(), [](double v) { return std::isnan(v); }); };
  for (const auto& [a, b] : pairs) {
    if (has_nan(*a) || has_nan(*b)) {
      r.notes.push_back(fmt::format("'{}' / '{}': samples without a value (nan): skipped", a->name, b->name));
      continue;
    }
    ChannelComparison c;
    c.sim = a->name;
    c.test = b->name;
    if (a->unit != b->unit)
      throw std::invalid_argument(fmt::format("'{}' is in {}, '{}' in {}: not the same quantity", a->name, a->unit,
                                              b->name, b->unit));
    c.unit = a->unit;
    if (opt.cfc == CompareOptions::Cfc::fixed) c.cfc = opt.cfc_value;
    else if (opt.cfc == CompareOptions::Cfc::by_channel) c.cfc = default_cfc(a->name);
    if (opt.cfc == CompareOptions::Cfc::by_channel && !c.cfc)
      r.notes.push_back(fmt::format("'{}': no default CFC for this kind of channel: compared unfiltered", a->name));
    // J211 design frequency 2.0775 CFC must stay below the grid's Nyquist frequency.
    if (c.cfc && !(kJ211DesignConstant * *c.cfc < 0.5 / kCompareDt))
      throw std::invalid_argument(fmt::format("CFC {} is too high for the 0.1 ms comparison grid (at most {:.0f})", *c.cfc,
                                              0.5 / kCompareDt / kJ211DesignConstant));
    const auto [ts, xs] = filtered(*a, 0.0, c.cfc);
    const auto [tt, xt] = filtered(*b, opt.test_t0, c.cfc);
    const double lo = std::max(ts.front(), tt.front()), hi = std::min(ts.back(), tt.back());
    const UniformGrid g = make_uniform_grid(lo, hi, kCompareDt);
    if (!(hi > lo) || g.count < 10)
      throw std::invalid_argument(fmt::format("'{}' and '{}' share no common interval of at least 1 ms (run {:.4g}..{:.4g} s, "
                                              "test {:.4g}..{:.4g} s after --t0)",
                                              a->name, b->name, ts.front(), ts.back(), tt.front(), tt.back()));
    const std::vector<double> s_g = on_grid(ts, xs, g), t_g = on_grid(tt, xt, g);
    c.t_start = g.t0_s;
    c.t_end = g.t0_s + static_cast<double>(g.count - 1) * g.dt_s;
    c.samples = g.count;
    c.rating = rate_iso18571(t_g, s_g, kCompareDt);
    peak_of(s_g, g.t0_s, c.sim_peak, c.sim_peak_time);
    peak_of(t_g, g.t0_s, c.test_peak, c.test_peak_time);
    c.peak_error = c.test_peak != 0 ? (c.sim_peak - c.test_peak) / std::abs(c.test_peak) : 0.0;
    c.peak_time_error = c.sim_peak_time - c.test_peak_time;
    r.channels.push_back(c);
  }
  if (r.channels.empty()) throw std::invalid_argument("no paired channel could be compared");
  return r;
}

nlohmann::json to_json(const CompareResult& r, const CompareOptions& opt) {
  using nlohmann::json;
  json ch = json::object();
  for (const ChannelComparison& c : r.channels) {
    ch[c.sim] = {
        {"test_channel", c.test},
        {"unit", c.unit},
        {"cfc_hz", c.cfc ? json(*c.cfc) : json(nullptr)},
        {"interval_s", {c.t_start, c.t_end}},
        {"samples", c.samples},
        {"corridor", c.rating.corridor},
        {"phase", c.rating.phase},
        {"magnitude", c.rating.magnitude},
        {"slope", c.rating.slope},
        {"overall", c.rating.overall},
        {"grade", std::string(iso18571_grade(c.rating.overall))},
        {"phase_shift_s", static_cast<double>(c.rating.phase_shift_samples) * kCompareDt},
        {"magnitude_error", c.rating.magnitude_error},
        {"slope_error", c.rating.slope_error},
        {"sim_peak", c.sim_peak},
        {"test_peak", c.test_peak},
        {"peak_error", c.peak_error},
        {"sim_peak_time_s", c.sim_peak_time},
        {"test_peak_time_s", c.test_peak_time},
        {"peak_time_error_s", c.peak_time_error},
    };
  }
  return {
      {"method", "ISO/TS 18571 (corridor 0.4, phase 0.2, magnitude 0.2, slope 0.2) on a 0.1 ms grid over the common "
                 "interval; SAE J211 filtering of both curves with the same CFC; peaks are the value of max |x|, "
                 "peak_error = (sim - test) / |test|"},
      {"test_t0_s", opt.test_t0},
      {"channels", ch},
      {"notes", r.notes},
  };
}

}  // namespace seatsim
