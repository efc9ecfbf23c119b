#pragma once
// One finished run of a sweep as a row: its index, seed, status and message, its parameter
// values, and every scalar of its summary.json flattened to dotted key paths. Rows are kept
// on disk (rows/NNNNN.json, one per finished run, written atomically) so that an interrupted
// sweep resumes where it stopped and sweep.csv is always rebuilt from the same bytes.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace seatsim {

struct SweepRow {
  std::size_t index = 0;
  std::uint64_t seed = 0;
  std::string status;   // "completed", "failed" (the simulation stopped), "error" (the case was refused)
  std::string message;  // why, when not completed
  std::map<std::string, nlohmann::json> parameters;  // column -> SI number or text
  std::map<std::string, nlohmann::json> results;     // flattened summary key -> scalar
};

// Flattens a JSON value into `out`: objects by ".key", arrays by "[i]", scalars (number,
// string, boolean, null) as leaves. An empty object or array leaves nothing.
void flatten_json(const nlohmann::ordered_json& value, const std::string& prefix,
                  std::map<std::string, nlohmann::json>& out);

nlohmann::json row_to_json(const SweepRow& row);
// Throws std::runtime_error naming `source` when the JSON is not a row.
SweepRow row_from_json(const nlohmann::json& j, const std::string& source);

// rows/00017.json under the sweep folder.
std::filesystem::path row_path(const std::filesystem::path& sweep_dir, std::size_t index);
void write_row(const std::filesystem::path& sweep_dir, const SweepRow& row);
// Every row file of the folder whose index is below `runs`, in index order.
std::vector<SweepRow> read_rows(const std::filesystem::path& sweep_dir, std::size_t runs);

}  // namespace seatsim
