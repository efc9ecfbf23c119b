#include "report/rule_checks.hpp"

#include <cctype>

#include "injury/certification_limits.hpp"

namespace seatsim {
namespace {

// "lumbar_compression" (seatsim check) or "Lumbar compression" (a hand-made table).
bool names_lumbar(std::string c) {
  for (char& ch : c) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return c.find("lumbar") != std::string::npos;
}

}  // namespace

std::vector<nlohmann::ordered_json> rule_checks(const nlohmann::ordered_json& summary) {
  std::vector<nlohmann::ordered_json> out;
  if (!summary.contains("checks") || !summary.at("checks").is_object()) return out;
  const auto& checks = summary.at("checks");
  if (checks.contains("rows")) {
    out.push_back(checks);  // one table {rule, rows}
    return out;
  }
  for (const auto& [rule, table] : checks.items()) {  // {<rule>: {rule, overall, rows}}
    if (!table.is_object() || !table.contains("rows")) continue;
    nlohmann::ordered_json t = table;
    if (!t.contains("rule")) t["rule"] = rule;
    out.push_back(std::move(t));
  }
  return out;
}

LimitLine lumbar_limit(const nlohmann::ordered_json& summary) {
  for (const auto& table : rule_checks(summary)) {
    for (const auto& row : table.at("rows")) {
      if (!names_lumbar(row.value("criterion", "")) || !row.contains("limit") || !row.at("limit").is_number()) {
        continue;
      }
      return {row.at("limit").get<double>(), row.value("paragraph", ""), table.value("rule", ""), true};
    }
  }
  for (const CertificationLimit& l : certification_limits()) {
    if (l.rule == "14cfr25.562" && l.criterion == "lumbar_compression") {
      return {l.limit, std::string(l.paragraph), std::string(l.rule), false};
    }
  }
  return {};  // unreachable while the table holds the row (tested)
}

nlohmann::ordered_json plot_limits_json(const nlohmann::ordered_json& summary) {
  const LimitLine l = lumbar_limit(summary);
  nlohmann::ordered_json j;
  j["lumbar_compression"] = {{"limit_N", l.value}, {"paragraph", l.paragraph}, {"rule", l.rule},
                             {"from_checks", l.from_checks}};
  return j;
}

}  // namespace seatsim
