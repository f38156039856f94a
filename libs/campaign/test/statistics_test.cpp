#include "aerie/campaign/statistics.hpp"

#include <gtest/gtest.h>

namespace aerie::campaign {
namespace {

TEST(Wilson, MatchesTheIntervalsOfTheLiterature) {
  // Newcombe (1998), table I: 0/10, 10/10 and 5/10 at 95 %.
  auto i = wilson_interval(0, 10);
  EXPECT_NEAR(i.lo, 0.0, 1e-12);
  EXPECT_NEAR(i.hi, 0.2775, 5e-5);
  i = wilson_interval(10, 10);
  EXPECT_NEAR(i.lo, 0.7225, 5e-5);
  EXPECT_NEAR(i.hi, 1.0, 1e-12);
  i = wilson_interval(5, 10);
  EXPECT_NEAR(i.lo, 0.2366, 5e-5);
  EXPECT_NEAR(i.hi, 0.7634, 5e-5);
  i = wilson_interval(0, 0);
  EXPECT_EQ(i.lo, 0.0);
  EXPECT_EQ(i.hi, 1.0);
}

TEST(Csv, QuotedFieldsAndRowsAreReadBack) {
  const auto t = parse_csv("a,b,c\n1,\"x, \"\"y\"\"\",\n2,\"line\nbreak\",z\n", "t.csv");
  ASSERT_TRUE(t) << t.error().message;
  ASSERT_EQ(t->rows.size(), 2u);
  EXPECT_EQ(t->rows[0][1], "x, \"y\"");
  EXPECT_EQ(t->rows[0][2], "");
  EXPECT_EQ(t->rows[1][1], "line\nbreak");
  EXPECT_EQ(t->column("c"), 2);
  EXPECT_EQ(t->column("d"), -1);
}

TEST(Csv, DamagedTablesAreRefusedWithTheLine) {
  EXPECT_NE(parse_csv("a,b\n1\n", "t.csv").error().message.find("row 2 has 1 fields"),
            std::string::npos);
  EXPECT_NE(parse_csv("a,b\n1,2", "t.csv").error().message.find("cut short"), std::string::npos);
  EXPECT_NE(parse_csv("a,b\n1,\"2\n", "t.csv").error().message.find("never ends"),
            std::string::npos);
  EXPECT_NE(parse_csv("a,b\n1,x\"y\n", "t.csv").error().message.find("t.csv:2: a quote"),
            std::string::npos);
  EXPECT_FALSE(parse_csv("", "t.csv"));
}

RunResult run(const std::vector<std::vector<std::string>>& rows, int searches, int aborts) {
  RunResult r;
  r.flights.header = {"flight", "outcome", "touchdown_x_m", "touchdown_y_m", "error_m"};
  r.flights.rows = rows;
  r.summary = {1000.0, 0.1, searches, aborts, 0};
  return r;
}

TEST(CampaignStatistics, EachCellIsTalliedFromItsOwnRuns) {
  Campaign c;
  c.name = "t";
  c.seeds = {1, 2};
  c.flights = 2;
  c.sweep = {
      SweepAxis{"wind.mean_kmh", {{"wind.mean_kmh", "0", "0"}, {"wind.mean_kmh", "30", "30"}}}};
  const Plan plan = make_plan(c);
  ASSERT_EQ(plan.runs.size(), 4u);
  PlanResults results(4);
  results[0] =
      run({{"1", "pad", "0.03", "0.04", "0.05"}, {"2", "pad", "-0.03", "0.0", "0.03"}}, 1, 0);
  results[1] = run({{"1", "off_pad", "0.6", "0", "0.6"}, {"2", "crash", "", "", ""}}, 0, 2);
  results[2] = run({{"1", "pad", "0.0", "-0.01", "0.01"}, {"2", "aborted", "", "", ""}}, 0, 0);
  // results[3]: not finished.
  const auto j = campaign_json(c, plan, results, {"c1-s2"});
  EXPECT_EQ(j["runs"], 4);
  EXPECT_EQ(j["runs_finished"], 3);
  const auto& calm = j["cells"][0];
  EXPECT_EQ(calm["sweep"]["wind.mean_kmh"], 0.0);
  EXPECT_EQ(calm["runs"], 2);
  EXPECT_EQ(calm["flights"], 4);
  EXPECT_EQ(calm["landings"], 3);
  EXPECT_EQ(calm["aborted_flights"], 1);
  EXPECT_EQ(calm["on_pad_rate"], 1.0);  // 3 of the 3 flights that ended
  EXPECT_DOUBLE_EQ(calm["error_median_m"].get<double>(), 0.03);
  EXPECT_DOUBLE_EQ(calm["error_max_m"].get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(calm["searches_per_landing"].get<double>(), 1.0 / 3.0);
  EXPECT_TRUE(calm["landing_error_2sigma"].is_object());
  const auto& windy = j["cells"][1];
  EXPECT_EQ(windy["runs"], 1);
  EXPECT_EQ(windy["crashes"], 1);
  EXPECT_EQ(windy["off_pad"], 1);
  EXPECT_EQ(windy["on_pad_rate"], 0.0);
  EXPECT_EQ(windy["aborted_approaches_per_landing"], 2.0);
  EXPECT_TRUE(windy["landing_error_2sigma"].is_null());  // one touchdown
  EXPECT_NEAR(windy["on_pad_rate_ci95"][1].get<double>(), wilson_interval(0, 2).hi, 1e-12);
}

TEST(CampaignStatistics, TheMergedTableCarriesTheRunAndItsSweepValues) {
  Campaign c;
  c.seeds = {5, 5};
  c.sweep = {SweepAxis{
      "bundle", {{"bundle", "a, b.yaml", "/x/a, b.yaml"}, {"bundle", "c.yaml", "/x/c.yaml"}}}};
  const Plan plan = make_plan(c);
  PlanResults results(2);
  results[0] = run({{"1", "pad", "0", "0", "0"}}, 0, 0);
  results[1] = run({{"1", "pad", "0", "0", "0"}, {"2", "pad", "0", "0", "0"}}, 0, 0);
  const auto csv = merged_flights_csv(c, plan, results);
  ASSERT_TRUE(csv) << csv.error().message;
  EXPECT_EQ(*csv,
            "run,seed,bundle,flight,outcome,touchdown_x_m,touchdown_y_m,error_m\n"
            "c0-s5,5,\"a, b.yaml\",1,pad,0,0,0\n"
            "c1-s5,5,c.yaml,1,pad,0,0,0\n"
            "c1-s5,5,c.yaml,2,pad,0,0,0\n");
  results[1]->flights.header.back() = "other";
  EXPECT_FALSE(merged_flights_csv(c, plan, results));
}

}  // namespace
}  // namespace aerie::campaign
