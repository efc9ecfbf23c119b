#pragma once
// The certification checks a run's summary.json holds, and the limit lines the plots draw from
// them. `seatsim check DIR --rule R` stores its table as summary.json `checks.<R>` = {rule,
// overall, rows: [...]} (injury/certification_limits.hpp to_json); a single table
// `checks` = {rule, rows} is accepted too. Both report pages (HTML and PNG) read them here.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace seatsim {

// The check tables of summary.json, in file order: each an object with `rows` (and `rule`).
std::vector<nlohmann::ordered_json> rule_checks(const nlohmann::ordered_json& summary);

struct LimitLine {
  double value = 0.0;      // SI (N)
  std::string paragraph;   // "14 CFR 25.562(c)(2)"
  std::string rule;        // "14cfr25.562"
  bool from_checks = false;  // true: the run was checked against `rule`; false: reference only
};

// The lumbar compression limit (criteria.md §4.3: 1,500 lbf = 6,672 N in 14 CFR 23/25/27/
// 29.562): the limit and paragraph of the first checks row whose criterion names "lumbar", else the
// 14cfr25.562 row of seatsim's certification table (injury/certification_limits.cpp) as a
// reference line for an unchecked run.
LimitLine lumbar_limit(const nlohmann::ordered_json& summary);

// {"lumbar_compression": {"limit_N", "paragraph", "rule", "from_checks"}}: the derived limits
// report.html embeds for its plots, so the page and the PNG plots draw the same line.
nlohmann::ordered_json plot_limits_json(const nlohmann::ordered_json& summary);

}  // namespace seatsim
