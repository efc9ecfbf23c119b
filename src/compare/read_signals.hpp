#pragma once
// A cell "nan" (seatsim writes it where a channel has no value) reads as NaN; such a channel
// is skipped by the comparison. Readers of the two test-data formats `seatsim compare` accepts, giving SI signals:
//  - CSV with one header row of names carrying their unit as a suffix, seatsim's own
//    convention (`time_s` or `time_ms` first, then e.g. `head_ax_g`, `lap_left_tension_N`);
//  - an ISO/TS 13499 (ISO-MME) test folder (criteria.md 8.1): Channel/<test>.001 ... each with
//    `Name : value` header lines (`Channel code`, `Unit`, `Time of first sample`, `Sampling
//    interval`, `Number of samples`; implicit time base) and then one sample per line.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "compare/signal.hpp"

namespace seatsim {

// Bad input: names the file, the line or column, and what was expected.
class SignalReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Splits "head_ax_g" into ("head_ax", factor to SI, SI unit) by the longest known unit suffix;
// false when the name carries none.
struct UnitSuffix {
  std::string base, si_unit;
  double factor = 1.0;
};
bool split_unit_suffix(std::string_view column, UnitSuffix& out);

std::vector<Signal> read_signal_csv(const std::filesystem::path& file);
std::vector<Signal> read_isomme_folder(const std::filesystem::path& folder);
// A directory is read as ISO-MME, a file as CSV.
std::vector<Signal> read_signals(const std::filesystem::path& path);

}  // namespace seatsim
