#pragma once
// What a sweep leaves in its folder, rebuilt from rows/*.json whenever the sweep stops:
//   sweep.csv          one row per run (sweep_table.hpp)
//   sweep.json         the sweep's status, counts, fingerprint and the influence ranking
//   sweep_report.html  scatter plots of each criterion against each parameter (web/src/sweep.js)
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/sweep_row.hpp"
#include "sweep/sweep_spec.hpp"

namespace seatsim {

// FNV-1a (64 bit) of the sweep file and the base case texts: a resume must find the same.
std::uint64_t sweep_fingerprint(const SweepSpec& spec);

// The criteria a sweep report plots: numeric summary keys of completed runs under injury.
// (without the times `_s` and filter classes `_cfc`) and restraint.peak_tension_N.
std::vector<std::string> sweep_criteria(const std::vector<SweepRow>& rows);

// Parameters, criteria with their limit under the sweep's rule, Spearman's rho of each
// criterion against each parameter (completed runs), and the points for the plots.
nlohmann::ordered_json sweep_analysis(const SweepSpec& spec, const std::vector<SweepRow>& rows);

// `status` is "completed" or "interrupted". Writes the three files atomically.
void write_sweep_outputs(const SweepSpec& spec, const std::filesystem::path& dir, const std::string& status);

// The report page: the analysis as JSON and the bundled front end.
std::string assemble_sweep_report_html(const nlohmann::ordered_json& analysis);

}  // namespace seatsim
