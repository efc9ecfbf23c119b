// sweep.json's analysis and the sweep report page, from synthetic rows.
#include <gtest/gtest.h>

#include <cmath>

#include "sweep/sweep_result.hpp"

namespace seatsim {
namespace sweep_result_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace sweep_result_test;
namespace sweep_result_test {

const std::filesystem::path kCases = std::filesystem::path(SEATSIM_SOURCE_DIR) / "cases";

std::vector<SweepRow> rows_where_lumbar_rises_with_peak(const SweepSpec& s) {
  std::vector<SweepRow> rows;
  for (std::size_t i = 0; i < 5; ++i) {
    SweepRow r;
    r.index = i;
    r.status = i == 4 ? "failed" : "completed";
    r.parameters[s.parameters[0].column] = 150.0 + 10.0 * double(i);
    r.parameters[s.parameters[1].column] = i % 2 ? 0.1 : 0.2;
    r.results["injury.lumbar_compression_N"] = 5000.0 + std::pow(double(i), 3) * 100.0;  // monotone in peak
    r.results["injury.hic_t1_s"] = 0.1;  // a time, not a criterion
    rows.push_back(r);
  }
  return rows;
}

TEST(SweepResult, InfluenceAndLimitsOfTheRule) {
  const SweepSpec s = parse_sweep_spec(
      "base: cami-sled.yaml\nrule: 14cfr25.562\ndesign: list\nparameters:\n"
      "  - key: crash.pulse.peak\n    values: [15 g, 16 g, 17 g, 18 g, 19 g]\n"
      "  - key: cushions.pan.friction\n    values: [0.2, 0.1, 0.2, 0.1, 0.2]\n",
      "s.yaml", kCases);
  const auto rows = rows_where_lumbar_rises_with_peak(s);
  EXPECT_EQ(sweep_criteria(rows), std::vector<std::string>{"injury.lumbar_compression_N"});
  const auto a = sweep_analysis(s, rows);
  ASSERT_EQ(a["criteria"].size(), 1u);
  const auto& c = a["criteria"][0];
  // 14 CFR 25.562(c)(7): 1,500 lbf = 6672.3 N (criteria.md 4.3), from the certification table.
  EXPECT_NEAR(c["limit"].get<double>(), 1500 * 4.4482216152605, 1e-6);
  // Over the four completed runs the criterion rises with the peak: rho = 1; friction alternates.
  EXPECT_DOUBLE_EQ(c["spearman_rho"][0].get<double>(), 1.0);
  EXPECT_NEAR(c["spearman_rho"][1].get<double>(), -0.4472135954999579, 1e-15);  // ranks (3.5,1.5,3.5,1.5) vs (1,2,3,4)
  EXPECT_EQ(a["counts"]["completed"], 4);
  EXPECT_EQ(a["counts"]["failed"], 1);
  EXPECT_EQ(a["counts"]["not_run"], 0);
  const std::string html = assemble_sweep_report_html(a);
  const auto open = html.find("<script type=\"application/json\" id=\"seatsim-sweep\">");
  ASSERT_NE(open, std::string::npos);
  EXPECT_LT(html.find("</script>", open), html.find("<script>\n", open));  // the data block closes before the code
  EXPECT_NE(html.find("uplot (1."), std::string::npos);  // the bundled library and its licence
}

}  // namespace
}  // namespace seatsim
