// The paper's four-flight demonstration (config/scenarios/four-flights.yaml)
// flown by `aerie vehicle` beside `aerie sim --autopilot`, two processes
// over the loopback at ten times real time (about 13 minutes): the same
// sequence of master states, flight by flight, as the full stack flies
// (tests/cli/sim_cli_test.cpp, SimCli.FourFlightsFollowThePapersSequence),
// the three landings on the pad by the simulator's truth, and the fourth
// an emergency landing in place; beside PX4's rules and beside ArduCopter's.
// Label `long`.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "aerie_process.hpp"
#include "flight_states.hpp"
#include "run_aerie.hpp"
#include "vehicle_files.hpp"

namespace fs = std::filesystem;
using aerie::testing::AerieProcess;
using aerie::testing::run_aerie;
using aerie::testing::slurp;
using aerie::testing::source_path;
using aerie::testing::wait_for;

namespace {

// The demonstration with the vehicle file's companion.autopilot set to
// `autopilot`, the simulated autopilot listening on `port`.
void fly_the_four_flights(const std::string& autopilot, int port) {
  const fs::path dir = fs::temp_directory_path() /
                       ("aerie_vehicle_long_" + autopilot + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path vehicle_file =
      aerie::testing::pelican_with(dir, "autopilot: px4", "autopilot: " + autopilot);
  ASSERT_FALSE(vehicle_file.empty());
  const std::string scenario = source_path("config/scenarios/four-flights.yaml");
  const std::string at = "udp://127.0.0.1:" + std::to_string(port);
  AerieProcess sim("sim " + scenario + " --set vehicle=" + vehicle_file.string() + " --autopilot " +
                       at + " --realtime 10 --json",
                   dir, "sim");
  ASSERT_TRUE(wait_for([&] { return sim.err().find("listening") != std::string::npos; }, 30.0))
      << sim.err();
  const auto vehicle = run_aerie("vehicle " + scenario + " --vehicle " + vehicle_file.string() +
                                 " --mavlink " + at + " --out " + (dir / "vehicle").string());
  ASSERT_EQ(vehicle.exit_code, 0) << vehicle.err;

  const auto f = aerie::testing::flights_from_events(slurp(dir / "vehicle" / "events.csv"));
  using V = std::vector<std::string>;
  ASSERT_EQ(f.size(), 4u) << vehicle.err;
  EXPECT_EQ(f[0].states, (V{"takeoff", "mission", "landing", "charging"}));
  EXPECT_EQ(f[0].causes, (V{"start", "takeoff_done", "mission_done", "touchdown"}));
  EXPECT_EQ(f[1].states, (V{"takeoff", "mission", "landing", "charging"}));
  EXPECT_EQ(f[1].causes, (V{"charging_complete", "takeoff_done", "battery_low", "touchdown"}));
  EXPECT_EQ(f[2].states, (V{"takeoff", "mission", "landing", "charging"}));
  EXPECT_EQ(f[2].causes, (V{"charging_complete", "takeoff_done", "mission_done", "touchdown"}));
  EXPECT_EQ(f[3].states, (V{"takeoff", "mission", "emergency_landing", "landed_away"}));
  EXPECT_EQ(f[3].causes, (V{"charging_complete", "takeoff_done", "battery_critical", "touchdown"}));
  const auto flights = aerie::testing::csv_rows(slurp(dir / "vehicle" / "flights.csv"));
  ASSERT_EQ(flights.size(), 5u);
  EXPECT_GT(std::stod(flights[3][8]), 0.0) << "flight 3 searched for the pad";

  // The simulator's side: four liftoffs, three touchdowns on the pad (the
  // fourth is away from it), no crash, and the pace kept.
  sim.kill(SIGTERM);
  EXPECT_EQ(sim.wait(), 128 + SIGTERM) << sim.err();
  const auto j = nlohmann::json::parse(sim.out());
  EXPECT_EQ(j["liftoffs"], 4);
  EXPECT_EQ(j["touchdowns"], 4);
  EXPECT_EQ(j["touchdowns_on_pad"], 3);
  EXPECT_EQ(j["crashes"], 0);
  EXPECT_LT(j["max_lag_s"].get<double>(), 0.5);
  fs::remove_all(dir);
}

}  // namespace

TEST(VehicleLong, TheFourFlightDemonstrationFliesBesidePx4) {
  fly_the_four_flights("px4", 24560);
}

TEST(VehicleLong, TheFourFlightDemonstrationFliesBesideArduPilot) {
  fly_the_four_flights("ardupilot", 24561);
}
