// sweep.csv and the per-run rows it is built from.
#include <gtest/gtest.h>

#include <filesystem>

#include "sweep/sweep_row.hpp"
#include "sweep/sweep_table.hpp"

namespace seatsim {
namespace sweep_table_test {}  // file-local (a named namespace: the tests build as a unity build)
using namespace sweep_table_test;
namespace sweep_table_test {

TEST(SweepTable, FlattensEveryScalar) {
  const auto j = nlohmann::ordered_json::parse(R"({"a": {"b": 1.5, "c": [1, {"d": "x"}]}, "e": null, "f": true, "g": {}})");
  std::map<std::string, nlohmann::json> out;
  flatten_json(j, "", out);
  EXPECT_EQ(out.size(), 5u);
  EXPECT_EQ(out.at("a.b"), 1.5);
  EXPECT_EQ(out.at("a.c[0]"), 1);
  EXPECT_EQ(out.at("a.c[1].d"), "x");
  EXPECT_TRUE(out.at("e").is_null());
  EXPECT_EQ(out.at("f"), true);
}

TEST(SweepTable, CellsAreShortestRoundTripAndQuotedWhenNeeded) {
  EXPECT_EQ(csv_cell(0.1), "0.1");
  EXPECT_EQ(csv_cell(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(csv_cell(1e-300), "1e-300");
  EXPECT_EQ(csv_cell(42), "42");
  EXPECT_EQ(csv_cell(nullptr), "");
  EXPECT_EQ(csv_cell(false), "false");
  EXPECT_EQ(csv_cell("a,b \"c\""), "\"a,b \"\"c\"\"\"");
  EXPECT_EQ(csv_cell("plain"), "plain");
}

TEST(SweepTable, ColumnsAreTheSortedUnionAndMissingRunsAreMarked) {
  SweepRow a;
  a.index = 0;
  a.seed = 5;
  a.status = "completed";
  a.parameters["param.x_m"] = 0.25;
  a.results = {{"z", 1}, {"c[10]", 2}, {"c[2]", 3}};
  SweepRow b;
  b.index = 2;
  b.seed = 6;
  b.status = "error";
  b.message = "occupant.stature: must be greater than zero";
  b.parameters["param.x_m"] = -1.0;
  b.results = {{"y", "t"}};
  const std::string csv = sweep_csv({"param.x_m"}, {a, b}, 4);
  EXPECT_EQ(csv,
            "run_index,run_seed,run_status,run_message,param.x_m,c[2],c[10],y,z\n"
            "0,5,completed,,0.25,3,2,,1\n"
            "1,,not_run,,,,,,\n"
            "2,6,error,occupant.stature: must be greater than zero,-1,,,t,\n"
            "3,,not_run,,,,,,\n");
}

TEST(SweepTable, RowsRoundTripThroughTheirFiles) {
  const auto dir = std::filesystem::temp_directory_path() / ("seatsim_rows_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  SweepRow r;
  r.index = 3;
  r.seed = 0xffffffffffffffffULL;
  r.status = "completed";
  r.parameters["param.p_m_s2"] = 205.93965000000003;
  r.results["injury.hic"] = 0.1 + 0.2;
  r.results["solver.steps"] = 410;
  write_row(dir, r);
  EXPECT_TRUE(std::filesystem::exists(dir / "rows" / "00003.json"));
  const auto back = read_rows(dir, 10);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].seed, r.seed);
  EXPECT_EQ(back[0].parameters.at("param.p_m_s2").get<double>(), 205.93965000000003);
  EXPECT_EQ(back[0].results.at("injury.hic").get<double>(), 0.1 + 0.2);
  EXPECT_TRUE(back[0].results.at("solver.steps").is_number_integer());
  EXPECT_TRUE(read_rows(dir, 3).empty());  // rows at or past `runs` are not this sweep's
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace seatsim
