#pragma once
// `seatsim compare`: pairs a run's channels with measured ones, puts both on one time base over
// their common interval (time zero = t = 0 of each file, or the test's --t0; never shifted to
// fit), filters both with the same SAE J211 CFC, and rates each pair with ISO/TS 18571 plus
// peak and time-of-peak errors.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "compare/iso18571.hpp"
#include "compare/signal.hpp"

namespace seatsim {

// Common sample interval: the ISO/TS 18571 reference implementation's 0.1 ms (criteria.md 7.1).
inline constexpr double kCompareDt = 1e-4;  // s

struct CompareOptions {
  enum class Cfc { by_channel, none, fixed } cfc = Cfc::by_channel;
  double cfc_value = 0.0;                       // Hz, for Cfc::fixed
  std::map<std::string, std::string> map;       // sim base name -> test name (--map)
  double test_t0 = 0.0;                         // s: test time that is sim t = 0 (--t0)
};

// Default CFC of a seatsim channel (SAE J211-1 usage, criteria.md 6.1); nullopt: no class
// (positions, angles, lengths...), compared unfiltered.
std::optional<double> default_cfc(const std::string& sim_name);

struct ChannelComparison {
  std::string sim, test, unit;
  std::optional<double> cfc;     // Hz; nullopt: unfiltered
  double t_start = 0, t_end = 0; // s, common interval
  std::size_t samples = 0;
  Iso18571Rating rating;
  double sim_peak = 0, test_peak = 0;            // SI, signed value of max |x|
  double sim_peak_time = 0, test_peak_time = 0;  // s
  double peak_error = 0;       // (sim - test) / |test|
  double peak_time_error = 0;  // s, sim - test
};

struct CompareResult {
  std::vector<ChannelComparison> channels;
  std::vector<std::string> notes;  // unpaired channels, unfiltered channels
};

// Throws std::invalid_argument (bad input: unknown --map names, no common interval, CFC too high
// for the 0.1 ms grid, nothing paired).
CompareResult compare_signals(const std::vector<Signal>& sim, const std::vector<Signal>& test, const CompareOptions& opt);

nlohmann::json to_json(const CompareResult& r, const CompareOptions& opt);

}  // namespace seatsim
