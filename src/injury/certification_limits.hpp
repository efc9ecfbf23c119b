#pragma once
// Occupant pass/fail limits of the dynamic seat rules 14 CFR 23.562, 25.562, 27.562, 29.562
// (criteria.md §4.3) as one data table, and the check of a run's or test's summary against them.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace seatsim {

enum class LimitKind {
  kAtMost,    // numeric value must not exceed the limit
  kMustHold,  // boolean flag must be true
};

struct CertificationLimit {
  std::string_view rule;        // "14cfr25.562"
  std::string_view criterion;   // row name, e.g. "lumbar_compression"
  std::string_view key;         // summary.json path, e.g. "injury.lumbar_compression_N"
  std::string_view fallback;    // path used when `key` is absent (empty: none)
  std::string_view applies_if;  // boolean path; the row is not applicable when it is false
  LimitKind kind;
  double limit;                 // SI (N) or dimensionless (HIC); unused for kMustHold
  std::string_view unit;        // "N", "", "flag"
  std::string_view paragraph;   // "14 CFR 25.562(c)(2)"
  std::string_view tag;         // criteria.md tag of the number/paragraph: "V", "P", "R"
  std::string_view note;        // wording, condition of applicability
};

// All rows, grouped by rule.
std::span<const CertificationLimit> certification_limits();
// The rule ids the table knows.
std::vector<std::string_view> certification_rules();

enum class CheckStatus { kPass, kFail, kNotApplicable, kMissing };
std::string_view status_name(CheckStatus s);  // "pass", "fail", "not_applicable", "missing"

struct CheckRow {
  std::string criterion;
  std::optional<double> value;   // numeric value, or 1/0 for a flag; absent if missing
  double limit = 0.0;
  std::string unit;
  std::optional<double> margin;  // (limit - value) / limit for kAtMost rows
  bool pass = false;             // status == kPass
  CheckStatus status = CheckStatus::kMissing;
  std::string paragraph;
  std::string tag;
  std::string source_key;        // summary.json path the value came from
  std::string note;
};

struct CheckReport {
  std::string rule;
  std::vector<CheckRow> rows;
  std::string overall;  // "pass" (every applicable row passes), "fail", "incomplete" (a value is
                        // missing and nothing fails)
};

// `summary` is an object with `injury` and (optionally) `restraint`, `seat` members shaped like
// summary.json. Throws std::invalid_argument for an unknown rule (message lists the rules).
CheckReport check_certification(const nlohmann::json& summary, std::string_view rule);

// Rows as summary.json `checks`: {rule, overall, rows: [{criterion, value, limit, unit, margin,
// pass, status, paragraph, tag, source, note}]}.
nlohmann::json to_json(const CheckReport& report);

// Fixed-width text table for the terminal.
std::string format_check_table(const CheckReport& report);

}  // namespace seatsim
