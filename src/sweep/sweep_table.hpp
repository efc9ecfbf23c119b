#pragma once
// sweep.csv: one row per run in run-index order. Columns: run_index, run_seed, run_status,
// run_message, the parameter columns (in the sweep file's order), then the sorted union of the
// flattened summary keys of all rows (key_path_less order) (a cell is empty where a run lacks the key). Numbers in
// shortest round-trip form (fmt "{}", Dragonbox), text quoted as RFC 4180 when it needs it.
#include <string>
#include <vector>

#include "sweep/sweep_row.hpp"

namespace seatsim {

// A run that has no row (not yet run, or interrupted) appears with run_status "not_run" when
// `runs` is larger than the rows cover, so a partial table says what it lacks.
std::string sweep_csv(const std::vector<std::string>& parameter_columns, const std::vector<SweepRow>& rows,
                      std::size_t runs);

// The order of the columns: bytewise, except that runs of digits compare as numbers, so
// contacts[2] comes before contacts[10].
bool key_path_less(const std::string& a, const std::string& b);

// One cell: a number, true/false, text (quoted when it holds , " or a line break), empty for null.
std::string csv_cell(const nlohmann::json& value);

}  // namespace seatsim
