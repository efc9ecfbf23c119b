#include "injury/certification_limits.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "math/types.hpp"

namespace seatsim {

namespace {

// 1 lbf = 0.45359237 kg x 9.80665 m/s^2 (exact).

// Paragraph citations per rule. Numbers (criteria.md §4.3): strap 1,750/2,000 lbf [V] (ASTM
// WK77612); lumbar 1,500 lbf, HIC 1,000, femur 2,250 lbf [P] (FAA/industry test plans).
// Paragraph numbers: 25.562(c)(5) HIC [P]; the other sub-paragraph numbers are as recalled [R]
// (criteria.md §10 item 1: check against eCFR); for 27/29.562 only "(c)" is cited.
// HIC window: none in 25.562 (evaluated over the head-contact interval, AC 25.562-1B [R]);
// t2 - t1 <= 0.05 s in 23/27/29.562 [R]. Parts 27/29 have no femur criterion.
struct RuleParagraphs {
  std::string_view rule;
  std::string_view strap, lumbar, shoulder, lap, hic, femur, attach;  // femur empty: none
  std::string_view hic_key, hic_fallback, hic_note;
};
constexpr std::string_view kHicNote25 =
    "HIC <= 1,000 where head contact can occur; over the head-contact interval, no window in "
    "the rule";
constexpr std::string_view kHicNote50 =
    "HIC <= 1,000 where head contact can occur; t2 - t1 <= 0.05 s [R]";
constexpr RuleParagraphs kRules[] = {
    {"14cfr23.562", "14 CFR 23.562(c)(1)", "14 CFR 23.562(c)(2)", "14 CFR 23.562(c)(3)",
     "14 CFR 23.562(c)(4)", "14 CFR 23.562(c)(5)", "14 CFR 23.562(c)(6)", "14 CFR 23.562(c)",
     "injury.hic_contact_50ms", "injury.hic_50ms", kHicNote50},
    {"14cfr25.562", "14 CFR 25.562(c)(1)", "14 CFR 25.562(c)(2)", "14 CFR 25.562(c)(3)",
     "14 CFR 25.562(c)(4)", "14 CFR 25.562(c)(5)", "14 CFR 25.562(c)(6)", "14 CFR 25.562(c)(7)",
     "injury.hic_contact", "injury.hic", kHicNote25},
    {"14cfr27.562", "14 CFR 27.562(c)", "14 CFR 27.562(c)", "14 CFR 27.562(c)",
     "14 CFR 27.562(c)", "14 CFR 27.562(c)(5)", "", "14 CFR 27.562(c)", "injury.hic_contact_50ms",
     "injury.hic_50ms", kHicNote50},
    {"14cfr29.562", "14 CFR 29.562(c)", "14 CFR 29.562(c)", "14 CFR 29.562(c)",
     "14 CFR 29.562(c)", "14 CFR 29.562(c)(5)", "", "14 CFR 29.562(c)", "injury.hic_contact_50ms",
     "injury.hic_50ms", kHicNote50},
};

std::vector<CertificationLimit> build_limits() {
  using K = LimitKind;
  std::vector<CertificationLimit> t;
  for (const RuleParagraphs& p : kRules) {
    const std::string_view r = p.rule;
    t.push_back({r, "shoulder_strap_single", "injury.shoulder_strap_N", "",
                 "restraint.upper_torso_straps", K::kAtMost, 1750.0 * kPoundForce, "N", p.strap, "R",
                 "tension in an individual upper-torso strap <= 1,750 lbf"});
    t.push_back({r, "shoulder_straps_dual_total", "injury.shoulder_straps_total_N", "",
                 "injury.shoulder_straps_dual", K::kAtMost, 2000.0 * kPoundForce, "N", p.strap, "R",
                 "total tension of dual upper-torso straps <= 2,000 lbf"});
    t.push_back({r, "lumbar_compression", "injury.lumbar_compression_N", "", "", K::kAtMost,
                 1500.0 * kPoundForce, "N", p.lumbar, "R",
                 "compressive load between pelvis and lumbar column <= 1,500 lbf"});
    t.push_back({r, "upper_torso_straps_on_shoulder", "restraint.upper_torso_straps_on_shoulder",
                 "", "restraint.upper_torso_straps", K::kMustHold, 1.0, "flag", p.shoulder, "R",
                 "upper-torso straps (where installed) stay on the shoulder"});
    t.push_back({r, "lap_belt_on_pelvis", "restraint.lap_belt_on_pelvis",
                 "injury.lap_belt_on_pelvis", "", K::kMustHold, 1.0, "flag", p.lap, "R",
                 "lap belt stays on the pelvis during the impact"});
    t.push_back({r, "hic", p.hic_key, p.hic_fallback, "injury.head_contact", K::kAtMost, 1000.0,
                 "", p.hic, r == "14cfr25.562" ? "P" : "R", p.hic_note});
    if (!p.femur.empty()) {
      t.push_back({r, "femur_compression_left", "injury.femur_compression_l_N", "",
                   "injury.leg_contact", K::kAtMost, 2250.0 * kPoundForce, "N", p.femur, "R",
                   "axial compression in each femur <= 2,250 lbf (where leg contact can occur)"});
      t.push_back({r, "femur_compression_right", "injury.femur_compression_r_N", "",
                   "injury.leg_contact", K::kAtMost, 2250.0 * kPoundForce, "N", p.femur, "R",
                   "axial compression in each femur <= 2,250 lbf (where leg contact can occur)"});
    }
    t.push_back({r, "seat_remains_attached", "seat.remains_attached", "", "", K::kMustHold, 1.0,
                 "flag", p.attach, "R", "seat stays attached at all points (may yield)"});
  }
  return t;
}

const std::vector<CertificationLimit>& limits() {
  static const std::vector<CertificationLimit> table = build_limits();
  return table;
}

// "injury.hic" -> summary["injury"]["hic"]; nullptr if any step is absent.
const nlohmann::json* lookup(const nlohmann::json& j, std::string_view path) {
  const nlohmann::json* node = &j;
  while (!path.empty()) {
    const std::size_t dot = path.find('.');
    const std::string key(path.substr(0, dot));
    if (!node->is_object()) return nullptr;
    const auto it = node->find(key);
    if (it == node->end()) return nullptr;
    node = &*it;
    path = dot == std::string_view::npos ? std::string_view{} : path.substr(dot + 1);
  }
  return node;
}

}  // namespace

std::span<const CertificationLimit> certification_limits() { return limits(); }

std::vector<std::string_view> certification_rules() {
  std::vector<std::string_view> rules;
  for (const CertificationLimit& l : limits())
    if (std::find(rules.begin(), rules.end(), l.rule) == rules.end()) rules.push_back(l.rule);
  return rules;
}

std::string_view status_name(CheckStatus s) {
  switch (s) {
    case CheckStatus::kPass: return "pass";
    case CheckStatus::kFail: return "fail";
    case CheckStatus::kNotApplicable: return "not_applicable";
    case CheckStatus::kMissing: return "missing";
  }
  return "";
}

CheckReport check_certification(const nlohmann::json& summary, std::string_view rule) {
  const auto rules = certification_rules();
  if (std::find(rules.begin(), rules.end(), rule) == rules.end()) {
    std::string list;
    for (std::string_view r : rules) list += (list.empty() ? "" : ", ") + std::string(r);
    throw std::invalid_argument(fmt::format("unknown rule '{}': expected one of {}", rule, list));
  }
  CheckReport report;
  report.rule = rule;
  bool any_fail = false, any_missing = false;
  for (const CertificationLimit& l : limits()) {
    if (l.rule != rule) continue;
    CheckRow row;
    row.criterion = l.criterion;
    row.limit = l.limit;
    row.unit = l.unit;
    row.paragraph = l.paragraph;
    row.tag = l.tag;
    row.note = l.note;
    const nlohmann::json* cond = l.applies_if.empty() ? nullptr : lookup(summary, l.applies_if);
    const nlohmann::json* v = lookup(summary, l.key);
    row.source_key = l.key;
    if (!v && !l.fallback.empty()) {
      v = lookup(summary, l.fallback);
      if (v) {
        row.source_key = l.fallback;
        row.note += fmt::format("; {} absent, {} used", l.key, l.fallback);
      }
    }
    if (cond && cond->is_boolean() && !cond->get<bool>()) {
      row.status = CheckStatus::kNotApplicable;
      row.note += fmt::format("; not applicable ({} is false)", l.applies_if);
    } else if (l.kind == LimitKind::kAtMost && v && v->is_number()) {
      const double x = v->get<double>();
      row.value = x;
      row.margin = (l.limit - x) / l.limit;
      row.status = x <= l.limit ? CheckStatus::kPass : CheckStatus::kFail;  // "must not exceed"
    } else if (l.kind == LimitKind::kMustHold && v && v->is_boolean()) {
      row.value = v->get<bool>() ? 1.0 : 0.0;
      row.status = v->get<bool>() ? CheckStatus::kPass : CheckStatus::kFail;
    } else {
      row.status = CheckStatus::kMissing;
      row.note += fmt::format("; no {} value at {}", l.kind == LimitKind::kAtMost ? "numeric"
                                                                                  : "boolean",
                              l.key);
    }
    row.pass = row.status == CheckStatus::kPass;
    any_fail |= row.status == CheckStatus::kFail;
    any_missing |= row.status == CheckStatus::kMissing;
    report.rows.push_back(std::move(row));
  }
  report.overall = any_fail ? "fail" : (any_missing ? "incomplete" : "pass");
  return report;
}

nlohmann::json to_json(const CheckReport& report) {
  nlohmann::json rows = nlohmann::json::array();
  for (const CheckRow& r : report.rows) {
    nlohmann::json j;
    j["criterion"] = r.criterion;
    if (r.unit == "flag") {
      j["value"] = r.value ? nlohmann::json(*r.value != 0.0) : nlohmann::json(nullptr);
      j["limit"] = true;
    } else {
      j["value"] = r.value ? nlohmann::json(*r.value) : nlohmann::json(nullptr);
      j["limit"] = r.limit;
    }
    j["unit"] = r.unit;
    j["margin"] = r.margin ? nlohmann::json(*r.margin) : nlohmann::json(nullptr);
    j["pass"] = r.pass;
    j["status"] = std::string(status_name(r.status));
    j["paragraph"] = r.paragraph;
    j["tag"] = r.tag;
    j["source"] = r.source_key;
    j["note"] = r.note;
    rows.push_back(j);
  }
  return {{"rule", report.rule}, {"overall", report.overall}, {"rows", rows}};
}

std::string format_check_table(const CheckReport& report) {
  std::string out = fmt::format("{:<32} {:>12} {:>12} {:<4} {:>8} {:<15} {:<22} {}\n", "criterion",
                                "value", "limit", "unit", "margin", "status", "paragraph", "tag");
  for (const CheckRow& r : report.rows) {
    std::string value = "-", limit, margin = "-";
    if (r.unit == "flag") {
      if (r.value) value = *r.value != 0.0 ? "yes" : "no";
      limit = "yes";
    } else {
      if (r.value) value = fmt::format("{:.1f}", *r.value);
      limit = fmt::format("{:.1f}", r.limit);
      if (r.margin) margin = fmt::format("{:+.1f}%", 100.0 * *r.margin);
    }
    out += fmt::format("{:<32} {:>12} {:>12} {:<4} {:>8} {:<15} {:<22} [{}]\n", r.criterion, value,
                       limit, r.unit, margin, status_name(r.status), r.paragraph, r.tag);
  }
  out += fmt::format("{}: {}\n", report.rule, report.overall);
  return out;
}

}  // namespace seatsim
