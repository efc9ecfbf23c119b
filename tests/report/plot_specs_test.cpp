// main_plot_specs and rule_checks: which channels each static plot shows, the HIC window and
// the lumbar limit they draw, the seat groups drawn generically when a run writes them.
#include "report/plot_specs.hpp"

#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "report/rule_checks.hpp"
#include "report/write_report.hpp"

namespace seatsim {
namespace plot_specs_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace plot_specs_test;
namespace plot_specs_test {

namespace fs = std::filesystem;
const fs::path kFixture = fs::path(SEATSIM_SOURCE_DIR) / "tests/report/fixtures/sled_run";

const PlotSpec* find(const PlotSet& s, const std::string& id) {
  for (const auto& p : s.plots) {
    if (p.id == id) return &p;
  }
  return nullptr;
}

// 14 CFR 25.562(c)(2): 1,500 lbf; 1 lbf = 0.45359237 kg x 9.80665 m/s^2 (exact definitions).
constexpr double kLumbarLimitN = 1500.0 * 0.45359237 * 9.80665;

TEST(PlotSpecs, FixtureGivesTheMainPlots) {
  const ReportInputs in = read_report_inputs(kFixture);
  const PlotSet s = main_plot_specs(in);
  for (const char* id : {"pulse", "head_accel", "chest_accel", "pelvis_accel", "belts", "cushions", "lumbar_N",
                         "lumbar_N_m"}) {
    EXPECT_NE(find(s, id), nullptr) << id;
  }
  const PlotSpec* head = find(s, "head_accel");
  ASSERT_NE(head, nullptr);
  EXPECT_EQ(head->unit, "g");
  EXPECT_EQ(head->series.size(), 4u);
  EXPECT_EQ(head->series[3].label, "head_ar");
  ASSERT_TRUE(head->band.has_value());
  EXPECT_EQ(head->band->t1, in.summary["injury"]["hic_t1_s"].get<double>());
  EXPECT_EQ(head->band->t2, in.summary["injury"]["hic_t2_s"].get<double>());
  const PlotSpec* lumbar = find(s, "lumbar_N");
  ASSERT_TRUE(lumbar->level.has_value());
  // The fixture's checks row (a hand-made {rule, rows} table) gives the limit: 6,672 N.
  EXPECT_EQ(lumbar->level->value, -6672.0);
  EXPECT_FALSE(find(s, "lumbar_N_m")->level.has_value());
  EXPECT_EQ(find(s, "lumbar_N_m")->unit, "N·m");
  EXPECT_EQ(find(s, "belts")->series.size(), 3u);
  // The fixture has no seat structure: those groups are named as absent, not drawn.
  for (const char* t : {"Seat energy absorber", "Seat deflections", "Floor reactions"}) {
    EXPECT_NE(std::find(s.not_in_run.begin(), s.not_in_run.end(), t), s.not_in_run.end()) << t;
  }
}

TEST(PlotSpecs, SeatChannelsAreDrawnGenerically) {
  ReportInputs in = read_report_inputs(kFixture);
  // The names the FE seat coupling writes (docs/report.md): any node, any attachment.
  for (const char* n : {"seat_n7_dx_m", "seat_n7_dz_m", "ea_stroke_m", "ea_load_N", "ea_energy_J",
                        "floor_reaction_1_Fx_N", "floor_reaction_1_Mz_N_m"}) {
    in.channels.names.push_back(n);
    in.channels.columns.push_back(std::vector<double>(in.channels.rows(), 1.0));
  }
  const PlotSet s = main_plot_specs(in);
  ASSERT_NE(find(s, "seat_deflection"), nullptr);
  EXPECT_EQ(find(s, "seat_deflection")->series.size(), 2u);
  for (const char* id : {"seat_ea_m", "seat_ea_N", "seat_ea_J", "floor_reactions_N", "floor_reactions_N_m"}) {
    EXPECT_NE(find(s, id), nullptr) << id;
  }
  // Cushion floor loads stay in their own group, not among the seat's floor reactions.
  for (const auto& ser : find(s, "floor_reactions_N")->series) EXPECT_NE(ser.label, "floor_normal");
  EXPECT_TRUE(s.not_in_run.empty() || std::find(s.not_in_run.begin(), s.not_in_run.end(), "Floor reactions") == s.not_in_run.end());
}

TEST(RuleChecks, ReadsTheTablesSeatsimCheckWrites) {
  // `seatsim check DIR --rule 14cfr25.562` stores checks.<rule> = {rule, overall, rows}.
  nlohmann::ordered_json s = {{"checks",
                               {{"14cfr25.562",
                                 {{"rule", "14cfr25.562"},
                                  {"overall", "fail"},
                                  {"rows", {{{"criterion", "lumbar_compression"}, {"value", 10757.0}, {"limit", 6000.0},
                                             {"paragraph", "14 CFR 25.562(c)(2)"}, {"pass", false}}}}}}}}};
  ASSERT_EQ(rule_checks(s).size(), 1u);
  const LimitLine l = lumbar_limit(s);
  EXPECT_TRUE(l.from_checks);
  EXPECT_EQ(l.value, 6000.0);
  EXPECT_EQ(l.rule, "14cfr25.562");
}

TEST(RuleChecks, UncheckedRunGetsTheReferenceLumbarLimit) {
  const LimitLine l = lumbar_limit(nlohmann::ordered_json::object());
  EXPECT_FALSE(l.from_checks);
  EXPECT_NEAR(l.value, kLumbarLimitN, 1e-9);
  EXPECT_EQ(l.paragraph, "14 CFR 25.562(c)(2)");
  const auto j = plot_limits_json(nlohmann::ordered_json::object());
  EXPECT_NEAR(j["lumbar_compression"]["limit_N"].get<double>(), 6672.3, 0.05);
}

}  // namespace
}  // namespace seatsim
