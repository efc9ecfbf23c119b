// Certification checks: each limit just above and just below, flags, applicability, missing.
#include "injury/certification_limits.hpp"

#include <gtest/gtest.h>

#include <string>

namespace seatsim {
namespace certification_limits_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace certification_limits_test;
namespace certification_limits_test {

// criteria.md §4.3 gives the SI equivalents: 7,784 N, 8,896 N, 6,672 N, 10,008 N (independent
// of the exact lbf used here).
TEST(CertificationLimits, LimitsEqualTheRulesPoundValues) {
  for (const CertificationLimit& l : certification_limits()) {
    if (l.criterion == "shoulder_strap_single") {
      EXPECT_NEAR(l.limit, 7784.0, 1.0);
    }
    if (l.criterion == "shoulder_straps_dual_total") {
      EXPECT_NEAR(l.limit, 8896.0, 1.0);
    }
    if (l.criterion == "lumbar_compression") {
      EXPECT_NEAR(l.limit, 6672.0, 1.0);
    }
    if (l.criterion.starts_with("femur")) {
      EXPECT_NEAR(l.limit, 10008.0, 1.0);
    }
    if (l.criterion == "hic") {
      EXPECT_EQ(l.limit, 1000.0);
    }
    EXPECT_FALSE(l.paragraph.empty());
    EXPECT_NE(l.paragraph.find(l.rule.substr(5)), std::string_view::npos) << l.paragraph;
  }
  EXPECT_EQ(certification_rules().size(), 4u);
}

// A summary in which every row passes comfortably; single rows are then moved across limits.
nlohmann::json passing_summary() {
  return nlohmann::json::parse(R"({
    "injury": {"shoulder_strap_N": 5000, "shoulder_straps_total_N": 6000, "shoulder_straps_dual": true,
               "lumbar_compression_N": 4000, "hic": 400, "hic_contact": 300, "hic_50ms": 400,
               "hic_contact_50ms": 300, "femur_compression_l_N": 2000, "femur_compression_r_N": 2000},
    "restraint": {"lap_belt_on_pelvis": true, "upper_torso_straps_on_shoulder": true},
    "seat": {"remains_attached": true}})");
}

void set_path(nlohmann::json& j, std::string_view path, nlohmann::json v) {
  nlohmann::json* node = &j;
  while (true) {
    const std::size_t dot = path.find('.');
    if (dot == std::string_view::npos) {
      (*node)[std::string(path)] = std::move(v);
      return;
    }
    node = &(*node)[std::string(path.substr(0, dot))];
    path = path.substr(dot + 1);
  }
}

const CheckRow& row(const CheckReport& r, std::string_view criterion) {
  for (const CheckRow& x : r.rows)
    if (x.criterion == criterion) return x;
  ADD_FAILURE() << "no row " << criterion;
  return r.rows.front();
}

// "must not exceed": limit x (1 - 1e-6) passes with a positive margin, limit x (1 + 1e-6) fails.
TEST(CertificationLimits, JustBelowPassesJustAboveFails) {
  for (std::string_view rule : certification_rules()) {
    const CheckReport base = check_certification(passing_summary(), rule);
    EXPECT_EQ(base.overall, "pass") << rule;
    for (const CertificationLimit& l : certification_limits()) {
      if (l.rule != rule || l.kind != LimitKind::kAtMost) continue;
      for (double f : {1.0 - 1e-6, 1.0 + 1e-6}) {
        nlohmann::json s = passing_summary();
        set_path(s, l.key, l.limit * f);
        const CheckReport r = check_certification(s, rule);
        const CheckRow& x = row(r, l.criterion);
        EXPECT_EQ(x.pass, f < 1.0) << rule << " " << l.criterion;
        EXPECT_EQ(r.overall, f < 1.0 ? "pass" : "fail") << rule << " " << l.criterion;
        EXPECT_NEAR(*x.margin, 1.0 - f, 1e-12);
        EXPECT_EQ(x.paragraph, l.paragraph);
      }
    }
  }
}

TEST(CertificationLimits, FlagsMustHold) {
  nlohmann::json s = passing_summary();
  s["restraint"]["lap_belt_on_pelvis"] = false;
  const CheckReport r = check_certification(s, "14cfr25.562");
  EXPECT_FALSE(row(r, "lap_belt_on_pelvis").pass);
  EXPECT_EQ(r.overall, "fail");
  s = passing_summary();
  s["restraint"].erase("lap_belt_on_pelvis");
  s["injury"]["lap_belt_on_pelvis"] = true;  // flag passed in to compute_injury
  EXPECT_TRUE(row(check_certification(s, "14cfr25.562"), "lap_belt_on_pelvis").pass);
}

// Part 25 uses the head-contact HIC without a window, 23/27/29 the 0.05 s one; without a contact
// interval the whole-record value stands in (conservative) and the row says so.
TEST(CertificationLimits, HicSourcePerRule) {
  nlohmann::json s = passing_summary();
  s["injury"]["hic_contact"] = 1200;
  s["injury"]["hic_contact_50ms"] = 900;
  EXPECT_FALSE(row(check_certification(s, "14cfr25.562"), "hic").pass);
  EXPECT_TRUE(row(check_certification(s, "14cfr27.562"), "hic").pass);
  s["injury"].erase("hic_contact");
  s["injury"]["hic"] = 1100;
  const CheckReport report = check_certification(s, "14cfr25.562");
  const CheckRow& x = row(report, "hic");
  EXPECT_FALSE(x.pass);
  EXPECT_EQ(x.source_key, "injury.hic");
  s["injury"]["head_contact"] = false;
  EXPECT_EQ(row(check_certification(s, "14cfr25.562"), "hic").status, CheckStatus::kNotApplicable);
}

TEST(CertificationLimits, FemurOnlyInParts23And25) {
  for (std::string_view rule : certification_rules()) {
    bool femur = false;
    for (const CheckRow& x : check_certification(passing_summary(), rule).rows)
      femur |= x.criterion.starts_with("femur");
    EXPECT_EQ(femur, rule == "14cfr23.562" || rule == "14cfr25.562") << rule;
  }
}

TEST(CertificationLimits, MissingValueMakesReportIncomplete) {
  nlohmann::json s = passing_summary();
  s["injury"].erase("lumbar_compression_N");
  const CheckReport r = check_certification(s, "14cfr29.562");
  EXPECT_EQ(row(r, "lumbar_compression").status, CheckStatus::kMissing);
  EXPECT_FALSE(row(r, "lumbar_compression").pass);
  EXPECT_EQ(r.overall, "incomplete");
  // A single diagonal strap: the dual-total row does not apply.
  s = passing_summary();
  s["injury"].erase("shoulder_straps_total_N");
  s["injury"]["shoulder_straps_dual"] = false;
  EXPECT_EQ(row(check_certification(s, "14cfr25.562"), "shoulder_straps_dual_total").status,
            CheckStatus::kNotApplicable);
}

TEST(CertificationLimits, UnknownRuleListsKnownRules) {
  try {
    check_certification(passing_summary(), "14cfr25.561");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("14cfr25.562"), std::string::npos);
  }
}

TEST(CertificationLimits, JsonRowsCarryEveryField) {
  const nlohmann::json j = to_json(check_certification(passing_summary(), "14cfr23.562"));
  EXPECT_EQ(j["rule"], "14cfr23.562");
  for (const auto& r : j["rows"])
    for (const char* k : {"criterion", "value", "limit", "unit", "margin", "pass", "paragraph"})
      EXPECT_TRUE(r.contains(k)) << k;
}

}  // namespace
}  // namespace seatsim
