// `aerie sim`: the whole system in SITL from the command line. The paper's
// four-flight demonstration (§8.2) is asserted from events.csv.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "flight_states.hpp"
#include "run_aerie.hpp"

using aerie::testing::run_aerie;
using aerie::testing::slurp;
using aerie::testing::source_path;

namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path =
      fs::temp_directory_path() / ("aerie_sim_" + std::to_string(::getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

std::vector<std::vector<std::string>> csv(const std::string& text) {
  return aerie::testing::csv_rows(text);
}

TEST(SimCli, FourFlightsFollowThePapersSequence) {
  TempDir out;
  const auto r = run_aerie("sim " + source_path("config/scenarios/four-flights.yaml") + " --out " +
                           out.path.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto flights = aerie::testing::flights_from_events(slurp(out.path / "events.csv"));
  ASSERT_EQ(flights.size(), 4u);
  using V = std::vector<std::string>;
  // (1) nominal
  EXPECT_EQ(flights[0].states, (V{"takeoff", "mission", "landing", "charging"}));
  EXPECT_EQ(flights[0].causes, (V{"start", "takeoff_done", "mission_done", "touchdown"}));
  // (2) a low battery aborts the mission
  EXPECT_EQ(flights[1].states, (V{"takeoff", "mission", "landing", "charging"}));
  EXPECT_EQ(flights[1].causes,
            (V{"charging_complete", "takeoff_done", "battery_low", "touchdown"}));
  // (3) the pad is not visible on return: spiral search (below, from flights.csv)
  EXPECT_EQ(flights[2].states, (V{"takeoff", "mission", "landing", "charging"}));
  EXPECT_EQ(flights[2].causes,
            (V{"charging_complete", "takeoff_done", "mission_done", "touchdown"}));
  // (4) a critically low battery: emergency landing in place
  EXPECT_EQ(flights[3].states, (V{"takeoff", "mission", "emergency_landing", "landed_away"}));
  EXPECT_EQ(flights[3].causes,
            (V{"charging_complete", "takeoff_done", "battery_critical", "touchdown"}));

  const auto rows = csv(slurp(out.path / "flights.csv"));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0],
            (V{"flight", "takeoff_s", "touchdown_s", "outcome", "touchdown_x_m", "touchdown_y_m",
               "error_m", "mission_s", "search_s", "min_soc", "gps_error_m", "max_distance_m",
               "takeoff_health", "mission", "mission_version"}));
  EXPECT_EQ(rows[1][13], rows[4][13]);  // one mission, the one the run started with
  EXPECT_FALSE(rows[1][13].empty());
  EXPECT_EQ(rows[1][14], "0");
  EXPECT_EQ(rows[1][3], "pad");
  EXPECT_EQ(rows[2][3], "pad");
  EXPECT_EQ(rows[3][3], "pad");
  EXPECT_EQ(rows[4][3], "emergency");
  EXPECT_EQ(std::stod(rows[1][8]), 0.0);
  EXPECT_EQ(std::stod(rows[2][8]), 0.0);
  EXPECT_GT(std::stod(rows[3][8]), 0.0);  // only flight 3 searched
  // Flight 2 ended its mission early; flight 4 landed with most of its charge.
  EXPECT_LT(std::stod(rows[2][7]), std::stod(rows[1][7]) - 20.0);
  for (int i = 1; i <= 3; ++i) EXPECT_LT(std::stod(rows[i][6]), 0.45) << "flight " << i;

  const auto j = nlohmann::json::parse(slurp(out.path / "summary.json"));
  for (const char* key :
       {"sim_s", "wall_s", "flights", "landed_on_pad", "landed_off_pad", "emergency_landings",
        "crashes", "searches", "aborted_approaches", "charge_failures", "time_in_state_s",
        "landing_error_2sigma_major_m", "landing_error_2sigma_minor_m", "data_flight_fraction"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["flights"], 4);
  EXPECT_EQ(j["landed_on_pad"], 3);
  EXPECT_EQ(j["emergency_landings"], 1);
  EXPECT_EQ(j["crashes"], 0);
  EXPECT_EQ(j["searches"], 1);
  EXPECT_TRUE(fs::exists(out.path / "scenario.yaml"));
  EXPECT_TRUE(fs::exists(out.path / "engine.sqlite"));
  EXPECT_NE(r.out.find("flights 4: 3 on the pad"), std::string::npos) << r.out;

  // Pinned to the byte (tests/golden/README.md says how to renew them).
  for (const char* file : {"events.csv", "flights.csv"}) {
    EXPECT_EQ(slurp(out.path / file), slurp(source_path("tests/golden/four-flights/") + file))
        << file << " differs from tests/golden/four-flights/" << file;
  }
}

TEST(SimCli, JsonSummaryAndSeedOverride) {
  const auto r =
      run_aerie("sim " + source_path("config/scenarios/estimator-loss.yaml") + " --seed 3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["flights"], 1);
  EXPECT_EQ(j["emergency_landings"], 1);
  EXPECT_EQ(j["final_state"], "landed_away");
  // A scenario after a --set is the scenario, not a second override.
  const auto after = run_aerie("sim --seed 3 --set wind.mean_kmh=10 " +
                               source_path("config/scenarios/estimator-loss.yaml") + " --json");
  ASSERT_EQ(after.exit_code, 0) << after.err;
  EXPECT_EQ(nlohmann::json::parse(after.out)["emergency_landings"], 1);
}

// `navigation: truth` flies the same loop on the simulator's truth and the
// true pad (paper §8.1), and says so; the default is the EKF.
TEST(SimCli, NavigationOnTheTruthIsTheSameLoopAndIsReported) {
  const std::string run =
      "sim " + source_path("config/scenarios/landings-30kmh.yaml") + " --flights 3 --json";
  const auto ekf = run_aerie(run);
  ASSERT_EQ(ekf.exit_code, 0) << ekf.err;
  const auto truth = run_aerie(run + " --set navigation=truth");
  ASSERT_EQ(truth.exit_code, 0) << truth.err;
  const auto je = nlohmann::json::parse(ekf.out), jt = nlohmann::json::parse(truth.out);
  EXPECT_EQ(je["navigation"], "ekf");
  EXPECT_EQ(jt["navigation"], "truth");
  EXPECT_EQ(jt["flights"], 3);
  EXPECT_EQ(jt["landed_on_pad"], 3);
  EXPECT_EQ(jt["searches"], je["searches"]);  // the camera and the vision still find the pad
  EXPECT_NE(jt["landing_error_2sigma_major_m"], je["landing_error_2sigma_major_m"]);
  const auto text = run_aerie("sim " + source_path("config/scenarios/landings-30kmh.yaml") +
                              " --flights 1 --set navigation=truth");
  EXPECT_NE(text.out.find("navigation truth (the simulator's true state and pad pose)"),
            std::string::npos)
      << text.out;
  const auto bad = run_aerie(run + " --set navigation=gps");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("navigation"), std::string::npos) << bad.err;
}

TEST(SimCli, BadInputFailsWithOneSentence) {
  const std::string s = source_path("config/scenarios/estimator-loss.yaml");
  auto r = run_aerie("sim " + s + " --duration 3 parsecs");
  EXPECT_NE(r.exit_code, 0);
  r = run_aerie("sim " + s + " --duration 3parsecs");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--duration"), std::string::npos) << r.err;
  r = run_aerie("sim /nonexistent/s.yaml");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent/s.yaml"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  r = run_aerie("sim " + s + " --set wind.speed=3");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("wind.speed"), std::string::npos) << r.err;
  // It had overflowed into "0.0 s simulated".
  r = run_aerie("sim " + s + " --duration 2600000h");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "aerie: --duration: '2600000h' is longer than the longest run (10 years, 3652d)\n");
  // It had wrapped to 2^64 - 1.
  r = run_aerie("sim " + s + " --seed -1");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--seed: expected a non-negative integer, got '-1'"), std::string::npos)
      << r.err;
}

// `--autopilot`: bad input is one sentence; with nobody on the link the
// simulated vehicle rests on the pad for the duration and says so.
TEST(SimCli, TheAutopilotFixtureRefusesBadInputAndRunsAlone) {
  const std::string s = source_path("config/scenarios/default.yaml") + " --duration 1m";
  auto r = run_aerie("sim " + s + " --autopilot tcp://127.0.0.1:14540");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "aerie: --autopilot: MAVLink address 'tcp://127.0.0.1:14540': expected "
            "udp://HOST:PORT, udpin://HOST:PORT or serial:DEVICE:BAUD\n");
  r = run_aerie("sim " + s + " --autopilot udp://127.0.0.1:14540 --realtime -2");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--realtime: expected simulated seconds per wall second"), std::string::npos)
      << r.err;
  r = run_aerie("sim " + s + " --autopilot udp://127.0.0.1:14540 --flights 2");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("give no --resume, --station or --flights with it"), std::string::npos)
      << r.err;
  r = run_aerie("sim " + s + " --autopilot udp://127.0.0.1:0");
  EXPECT_EQ(r.exit_code, 1) << "port 0 is no address to give a companion";
  // Alone, as fast as it goes: a minute on the pad, nothing heard, no crash.
  r = run_aerie("sim " + s + " --autopilot udp://127.0.0.1:24541 --realtime 0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["sim_s"].get<double>(), 60.0);
  EXPECT_EQ(j["liftoffs"], 0);
  EXPECT_EQ(j["crashes"], 0);
  EXPECT_EQ(j["setpoints"], 0);
  EXPECT_NE(r.err.find("autopilot: PX4 rules, listening on 127.0.0.1:24541"), std::string::npos)
      << r.err;
}

TEST(SimCli, AStorageThatCannotBeReplacedIsAnError) {
  TempDir out;
  // A non-empty directory where the database file should be.
  fs::create_directories(out.path / "engine.sqlite" / "x");
  const auto r = run_aerie("sim " + source_path("config/scenarios/estimator-loss.yaml") +
                           " --force --out " + out.path.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("engine.sqlite: cannot remove it for --force"), std::string::npos) << r.err;
}

// Seeds that were grounded for good with nothing injected (the at-rest test
// of the estimator's initialisation rejected a healthy, large accelerometer
// bias): each flies its whole duration with every flight on the pad.
TEST(SimCli, TheSeedsThatWereGroundedFlyTheirWholeDuration) {
  for (const auto& [seed, duration] : std::vector<std::pair<int, std::string>>{
           {105, "1h"}, {107, "1h"}, {16, "10m"}, {4711, "10m"}}) {
    const auto r =
        run_aerie("sim --duration " + duration + " --seed " + std::to_string(seed) + " --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_NE(j["final_state"], "grounded");
    EXPECT_EQ(j["crashes"], 0);
    EXPECT_GE(j["flights"].get<int>(), duration == "1h" ? 6 : 2);
    EXPECT_EQ(j["landed_on_pad"], j["flights"]);
  }
}

// A survey drawn in QGroundControl (a survey complex item in a .plan file)
// is the scenario's mission: an hour of flights, every one on the pad, each
// flying the survey's 8 transect ends.
TEST(SimCli, AQGroundControlSurveyFliesForAnHourWithEveryLandingOnThePad) {
  TempDir out;
  const auto r = run_aerie("sim " + source_path("config/scenarios/survey-qgc.yaml") +
                           " --json --out " + out.path.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["sim_s"].get<double>(), 3600.0, 1.0);
  EXPECT_EQ(j["crashes"], 0);
  EXPECT_EQ(j["emergency_landings"], 0);
  EXPECT_GE(j["flights"].get<int>(), 3);
  EXPECT_EQ(j["landed_on_pad"], j["flights"]);
  const auto flights = csv(slurp(out.path / "flights.csv"));
  ASSERT_EQ(flights.size(), j["flights"].get<size_t>() + 1);
  auto column = [&](const std::string& name) {
    const auto& h = flights[0];
    return static_cast<size_t>(std::find(h.begin(), h.end(), name) - h.begin());
  };
  for (size_t i = 1; i < flights.size(); ++i) {
    SCOPED_TRACE("flight " + flights[i][0]);
    EXPECT_EQ(flights[i][column("mission")], "survey-qgc");
    EXPECT_EQ(flights[i][column("outcome")], "pad");
    // The whole survey: its plan lasts 104 s, its far corner (44, 40) m is 59.5 m out.
    EXPECT_GT(std::stod(flights[i][column("mission_s")]), 100.0);
    EXPECT_GT(std::stod(flights[i][column("max_distance_m")]), 55.0);
  }
}

// A wind-driven geofence breach (config/scenarios/geofence-breach.yaml):
// out of the fence on the mission, the vehicle returns and lands on the pad;
// out of it on the way home, it lands in place.
TEST(SimCli, AGeofenceBreachEndsTheMissionOrLandsInPlace) {
  TempDir out;
  const auto r = run_aerie("sim " + source_path("config/scenarios/geofence-breach.yaml") +
                           " --json --out " + out.path.string());
  // The emergency landing is the safe answer to the injected fault, not a failure.
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto flights = aerie::testing::flights_from_events(slurp(out.path / "events.csv"));
  ASSERT_EQ(flights.size(), 2u);
  using V = std::vector<std::string>;
  EXPECT_EQ(flights[0].states, (V{"takeoff", "mission", "landing", "charging"}));
  EXPECT_EQ(flights[0].causes[2], "geofence_breach");
  EXPECT_EQ(flights[1].states,
            (V{"takeoff", "mission", "landing", "emergency_landing", "landed_away"}));
  EXPECT_EQ(flights[1].causes[3], "geofence_breach");
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["landed_on_pad"], 1);
  EXPECT_EQ(j["emergency_landings"], 1);
  EXPECT_EQ(j["crashes"], 0);
}

// The charge is checked before every takeoff, at boot too: a half-empty or
// flat pack is charged first, and every flight ends on the pad.
TEST(SimCli, APackShortOfChargeIsChargedBeforeTheFirstTakeoff) {
  for (const char* soc : {"0.5", "0.05", "0"}) {
    TempDir out;
    SCOPED_TRACE(std::string("initial_soc ") + soc);
    const auto r = run_aerie("sim --duration 2h --set initial_soc=" + std::string(soc) +
                             " --json --out " + out.path.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["crashes"], 0);
    EXPECT_EQ(j["emergency_landings"], 0);
    EXPECT_GE(j["flights"].get<int>(), 1);
    EXPECT_EQ(j["landed_on_pad"], j["flights"]);
    const auto events = csv(slurp(out.path / "events.csv"));
    ASSERT_GE(events.size(), 2u);
    EXPECT_EQ(events[1][1], "charge_needed");  // the first event, before any takeoff
    EXPECT_EQ(events[1][3], "charging");
  }
}

// A crash fails the run (exit 2, the reason on stderr) after the report and
// the files are written; the same with the wind the vehicle can fly in
// exits 0 (docs/outputs.md).
TEST(SimCli, ACrashExitsTwoAfterWritingTheRun) {
  TempDir out;
  // A wind that crashes the vehicle in the air, after its takeoff.
  const auto r = run_aerie(
      "sim --duration 10m --set wind.mean_kmh=70 --set wind.turbulence=3 "
      "--json --out " +
      out.path.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("aerie: 1 crash (", 0), 0u) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["crashes"], 1);
  EXPECT_TRUE(fs::exists(out.path / "summary.json"));
  ASSERT_TRUE(fs::exists(out.path / "flights.csv"));
  // The crashed flight's lowest charge is what the battery reached, not the
  // record's initial 1.0.
  std::istringstream rows(slurp(out.path / "flights.csv"));
  std::string header, row, last;
  std::getline(rows, header);
  while (std::getline(rows, row)) last = row;
  std::vector<std::string> cols;
  std::istringstream fields(last);
  for (std::string c; std::getline(fields, c, ',');) cols.push_back(c);
  ASSERT_GT(cols.size(), 9u) << last;
  EXPECT_EQ(cols[3], "crash") << last;
  EXPECT_LT(std::stod(cols[9]), 1.0) << "min_soc of a crashed flight: " << last;
}

}  // namespace
