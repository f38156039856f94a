// The paper's 4 h outdoor experiment (§8.2) end to end: `aerie sim` with its
// default scenario. About a minute of wall time, so labelled `long`.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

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
