// The paper's 4 h outdoor experiment (§8.2) end to end: `aerie sim` with its
// default scenario. About a minute of wall time, so labelled `long`.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "aerie/autonomy/storage.hpp"
#include "run_aerie.hpp"

namespace {

TEST(SimLong, FourHoursOutdoorsEveryFlightOnThePad) {
  const auto r = aerie::testing::run_aerie("sim --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GE(j["sim_s"].get<double>(), 4.0 * 3600.0);
  EXPECT_EQ(j["crashes"], 0);
  EXPECT_EQ(j["emergency_landings"], 0);
  EXPECT_EQ(j["landed_off_pad"], 0);
  EXPECT_EQ(j["landed_on_pad"], j["flights"]);
  EXPECT_GE(j["flights"].get<int>(), 15);
  // Within the 90 x 90 cm surface, with margin: 2-sigma under a quarter of it.
  EXPECT_LT(j["landing_error_2sigma_major_m"].get<double>(), 0.225);
}

}  // namespace

namespace {

// The paper's SITL landing study (§8.1): 200 landings in a 30 km/h wind whose
// direction is a random walk; here on the EKF and the vision pipeline.
TEST(SimLong, TwoHundredLandingsInA30kmhWind) {
  const auto r = aerie::testing::run_aerie(
      "sim " + aerie::testing::source_path("config/scenarios/landings-30kmh.yaml") +
      " --flights 200 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["flights"], 200);
  EXPECT_EQ(j["landed_on_pad"], 200);
  EXPECT_EQ(j["crashes"], 0);
  EXPECT_EQ(j["final_state"], "done");
}

}  // namespace

namespace {

namespace fs = std::filesystem;

// Rows of a plain CSV file (no quoted fields in the columns read here).
std::vector<std::vector<std::string>> rows_of(const fs::path& p) {
  return aerie::testing::csv_rows(aerie::testing::slurp(p));
}

// A week of operations (config/scenarios/week.yaml, docs/reliability.md):
// at least 800 flights, every one on the pad, no crash, no grounding; memory
// flat from day 1 to day 7; the storage bounded and intact.
TEST(SimLong, AWeekOfOperations) {
  const fs::path out = fs::temp_directory_path() / ("aerie_week_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const auto r =
      aerie::testing::run_aerie("sim " + aerie::testing::source_path("config/scenarios/week.yaml") +
                                " --json --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GE(j["sim_s"].get<double>(), 7 * 86400.0);
  EXPECT_GE(j["flights"].get<int>(), 800);
  EXPECT_EQ(j["landed_on_pad"], j["flights"]);
  EXPECT_EQ(j["crashes"], 0);
  EXPECT_EQ(j["emergency_landings"], 0);
  EXPECT_NE(j["final_state"], "grounded");
  // Memory: RSS at the end of day 7 within 10 MB of the end of day 1.
  const auto res = rows_of(out / "resources.csv");  // sim_s, wall_s, flights, rss_mb, storage_bytes
  double rss_day1 = 0.0, rss_day7 = 0.0, storage_day2 = 0.0, storage_end = 0.0;
  for (size_t i = 1; i < res.size(); ++i) {
    const double t = std::stod(res[i][0]);
    if (t <= 86400.0) rss_day1 = std::stod(res[i][3]);
    rss_day7 = std::stod(res[i][3]);
    if (t <= 2 * 86400.0) storage_day2 = std::stod(res[i][4]);
    storage_end = std::stod(res[i][4]);
  }
  EXPECT_GT(rss_day1, 0.0);
  EXPECT_LT(rss_day7 - rss_day1, 10.0) << "day 1 " << rss_day1 << " MB, day 7 " << rss_day7;
  // Storage bounded: the event log keeps its latest 20 000 events (a few MB).
  EXPECT_LT(storage_end, 8e6) << "day 2 " << storage_day2 << " B";
  // Intact: the flight count and the state agree with the run.
  auto storage = aerie::autonomy::Storage::open((out / "engine.sqlite").string());
  ASSERT_TRUE(storage) << storage.error().message;
  EXPECT_EQ((*storage)->flight_count().value(), j["flights"].get<int>());
  EXPECT_EQ((*storage)->master_state().value().value_or(""), j["final_state"].get<std::string>());
  // Every flight in flights.csv, numbered without a gap.
  const auto flights = rows_of(out / "flights.csv");
  ASSERT_EQ(static_cast<int>(flights.size()) - 1, j["flights"].get<int>());
  for (size_t i = 1; i < flights.size(); ++i) EXPECT_EQ(flights[i][0], std::to_string(i));
  fs::remove_all(out);
}

}  // namespace
