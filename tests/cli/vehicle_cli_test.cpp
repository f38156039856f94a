// `aerie vehicle` beside `aerie sim --autopilot`: two processes, MAVLink
// over real UDP and the camera over TCP on the loopback, the simulation
// paced against the wall clock (docs/companion.md). The companion computer
// flies the autonomy engine on the autopilot's estimate, streaming
// setpoints under PX4's OFFBOARD or ArduCopter's GUIDED rules (the vehicle
// file's companion.autopilot, which both read); the simulated autopilot
// scores its touchdowns against the truth. Ports 24551-24559 are this file's.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "aerie_process.hpp"
#include "flight_states.hpp"
#include "run_aerie.hpp"
#include "vehicle_files.hpp"

namespace fs = std::filesystem;
using aerie::testing::AerieProcess;
using aerie::testing::flights_from_events;
using aerie::testing::pelican_with;
using aerie::testing::run_aerie;
using aerie::testing::slurp;
using aerie::testing::source_path;
using aerie::testing::wait_for;

namespace {

struct TempDir {
  fs::path path =
      fs::temp_directory_path() / ("aerie_vehicle_" + std::to_string(::getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

const std::string kFourFlights = source_path("config/scenarios/four-flights.yaml");

// The flight's sequence in the companion's events.csv, and the autopilot's
// scoring in the simulator's summary: one flight, on the pad.
void expect_one_flight_on_the_pad(const fs::path& out, const std::string& sim_json) {
  const auto flights = flights_from_events(slurp(out / "events.csv"));
  ASSERT_EQ(flights.size(), 1u);
  using V = std::vector<std::string>;
  EXPECT_EQ(flights[0].states, (V{"takeoff", "mission", "landing", "charging"}));
  EXPECT_EQ(flights[0].causes, (V{"start", "takeoff_done", "mission_done", "touchdown"}));
  const auto rows = aerie::testing::csv_rows(slurp(out / "flights.csv"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][3], "pad");
  EXPECT_EQ(rows[1][4], "") << "no truth on the companion's side";
  const auto j = nlohmann::json::parse(sim_json);
  EXPECT_EQ(j["liftoffs"], 1);
  EXPECT_EQ(j["touchdowns_on_pad"], 1);
  EXPECT_EQ(j["crashes"], 0);
  EXPECT_LT(j["max_lag_s"].get<double>(), 0.5);
}

// `aerie vehicle SITE ARGS` beside the running `sim`, killed 10 s into the
// mission; the simulator's summary must then show the one flight down and
// no crash. `said` gets what the simulator said (its commander's events).
void kill_the_companion_in_the_mission(AerieProcess& sim, const std::string& args,
                                       const fs::path& dir, std::string& said) {
  AerieProcess vehicle(
      "vehicle " + kFourFlights + " " + args + " --out " + (dir / "vehicle").string(), dir,
      "vehicle");
  const fs::path events = dir / "vehicle" / "events.csv";
  ASSERT_TRUE(
      wait_for([&] { return slurp(events).find("takeoff_done") != std::string::npos; }, 60.0))
      << vehicle.err() << sim.err();
  std::this_thread::sleep_for(std::chrono::seconds(2));  // 10 s into the mission
  vehicle.kill(SIGKILL);
  EXPECT_EQ(vehicle.wait(), 128 + SIGKILL);
  ASSERT_EQ(sim.wait(), 0) << sim.err();
  const auto j = nlohmann::json::parse(sim.out());
  EXPECT_EQ(j["liftoffs"], 1);
  EXPECT_EQ(j["touchdowns"], 1);
  EXPECT_EQ(j["crashes"], 0);
  said = sim.err();
}

}  // namespace

TEST(VehicleCli, BadInputIsOneSentenceAndAMissingAutopilotIsAFailure) {
  TempDir dir;
  const std::string site = kFourFlights + " --mavlink udp://127.0.0.1:24551";
  auto r = run_aerie("vehicle " + site + " --camera tcp://127.0.0.1:24551");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "aerie: --camera tcp://127.0.0.1:24551: expected sitl://HOST:PORT, /dev/videoN, a "
            "video file or an image sequence\n");
  r = run_aerie("vehicle " + site + " --camera " + (dir.path / "none.mp4").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("none.mp4: no such file or device"), std::string::npos) << r.err;
  r = run_aerie("vehicle " + kFourFlights + " --mavlink tcp://127.0.0.1:24551");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--mavlink: MAVLink address 'tcp://127.0.0.1:24551'"), std::string::npos)
      << r.err;
  r = run_aerie("vehicle " + site + " --flights -1");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--flights: expected a number of flights >= 1"), std::string::npos) << r.err;

  // A vehicle file without a companion section, and one with an autopilot
  // aerie does not know.
  const std::string section = "\ncompanion:\n";
  fs::path v = pelican_with(dir.path, section, "\nnot_a_companion:\n");
  ASSERT_FALSE(v.empty());
  r = run_aerie("vehicle " + site + " --vehicle " + v.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not_a_companion"), std::string::npos) << "an unknown key: " << r.err;
  v = pelican_with(dir.path, "autopilot: px4", "autopilot: inav");
  r = run_aerie("vehicle " + site + " --vehicle " + v.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("companion.autopilot"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("vehicle.yaml:"), std::string::npos) << "file and line: " << r.err;

  // Nobody at the address: a failure once the connect time-out has passed.
  v = pelican_with(dir.path, "connect_timeout_s: 60.0", "connect_timeout_s: 1.0");
  r = run_aerie("vehicle " + site + " --vehicle " + v.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("aerie: no autopilot heard at 127.0.0.1:24551 in 1 s "
                       "(companion.connect_timeout_s)"),
            std::string::npos)
      << r.err;
}

// PX4's offboard-loss failsafe (COM_OF_LOSS_T, then COM_OBL_RC_ACT's land):
// the companion computer killed in the air, the autopilot lands where it is
// and disarms, and nothing crashes.
TEST(VehicleCli, KillingTheCompanionInTheAirLandsTheVehicleWithTheAutopilotsFailsafe) {
  TempDir dir;
  AerieProcess sim("sim " + kFourFlights +
                       " --autopilot udp://127.0.0.1:24552 --realtime 5 --duration 75s --json",
                   dir.path, "sim");
  ASSERT_TRUE(wait_for([&] { return sim.err().find("listening") != std::string::npos; }, 30.0))
      << sim.err();
  std::string said;
  kill_the_companion_in_the_mission(sim, "--mavlink udp://127.0.0.1:24552", dir.path, said);
  const auto lost = said.find("offboard lost: failsafe AUTO.LAND");
  ASSERT_NE(lost, std::string::npos) << said;
  EXPECT_NE(said.find("disarmed", lost), std::string::npos) << said;
}

// The companion's own pre-arm check: a camera whose frames are not the
// camera file's size stops at once, the takeoff waits for it up to the
// arming time-out and then fails with the reason; the autopilot is never
// asked to arm, and nothing lifts off.
TEST(VehicleCli, ACameraThatStoppedKeepsTheVehicleOnTheGroundAndSaysWhy) {
  TempDir dir;
  fs::create_directories(dir.path / "frames");
  // A pad's picture (not 752 x 480) as the one frame of an image sequence.
  ASSERT_EQ(run_aerie("pad render " + source_path("config/bundles/flight.yaml") +
                      " --dpi 20 --out " + (dir.path / "frames" / "00.png").string())
                .exit_code,
            0);
  AerieProcess sim("sim " + kFourFlights +
                       " --autopilot udp://127.0.0.1:24554 --realtime 5 --duration 45s --json",
                   dir.path, "sim");
  ASSERT_TRUE(wait_for([&] { return sim.err().find("listening") != std::string::npos; }, 30.0))
      << sim.err();
  const fs::path out = dir.path / "vehicle";
  const auto vehicle = run_aerie(
      "vehicle " + kFourFlights + " --mavlink udp://127.0.0.1:24554 --camera " +
      (dir.path / "frames" / "%02d.png").string() + " --duration 30s --out " + out.string());
  ASSERT_EQ(vehicle.exit_code, 0) << vehicle.err;
  const std::string events = slurp(out / "events.csv");
  const auto at = events.find("takeoff_aborted");
  ASSERT_NE(at, std::string::npos) << events;
  EXPECT_NE(events.find("the companion computer's pre-arm check failed: the navigation camera "
                        "has stopped",
                        at),
            std::string::npos)
      << events;
  EXPECT_NE(events.find("but the camera file says 752x480", at), std::string::npos) << events;
  ASSERT_EQ(sim.wait(), 0) << sim.err();
  const auto j = nlohmann::json::parse(sim.out());
  EXPECT_EQ(j["liftoffs"], 0);
  EXPECT_EQ(j["commands"], 5) << "the five telemetry rates asked, and never an arming";
  EXPECT_EQ(sim.err().find("armed"), std::string::npos) << sim.err();
}

// One flight of the four-flight demonstration from the companion computer:
// takeoff under OFFBOARD, the mission, the landing on the vision's pad
// estimate, and charging; the autopilot's truth puts it on the pad. The
// landing station (its own process) gates the takeoff with its campaign
// and hears the flight and the vehicle's check-ins.
TEST(VehicleCli, AFlightBesideTheAutopilotLandsOnThePad) {
  TempDir dir;
  const fs::path data = dir.path / "station";
  AerieProcess station("station serve --data " + data.string() + " --listen 127.0.0.1:0", dir.path,
                       "station");
  std::string url;
  ASSERT_TRUE(wait_for(
      [&] {
        const std::string text = station.out() + station.err();
        const auto at = text.find("http://");
        const auto end = text.find('\n', at);
        if (at == std::string::npos || end == std::string::npos) return false;
        url = text.substr(at, end - at);
        return true;
      },
      30.0));
  const std::string op = " --token " + (data / "tokens" / "operator.token").string();
  ASSERT_EQ(run_aerie("station command " + url + op + " start").exit_code, 0);

  AerieProcess sim("sim " + kFourFlights +
                       " --autopilot udp://127.0.0.1:24553 --realtime 5 --duration 7m --json",
                   dir.path, "sim");
  ASSERT_TRUE(wait_for([&] { return sim.err().find("listening") != std::string::npos; }, 30.0))
      << sim.err();
  const fs::path out = dir.path / "vehicle";
  auto vehicle = run_aerie("vehicle " + kFourFlights +
                           " --mavlink udp://127.0.0.1:24553 --duration 6m --out " + out.string() +
                           " --station " + url + " --station-token " +
                           (data / "tokens" / "vehicle.token").string());
  ASSERT_EQ(vehicle.exit_code, 0) << vehicle.err;
  ASSERT_EQ(sim.wait(), 0) << sim.err();
  expect_one_flight_on_the_pad(out, sim.out());
  const auto resources = aerie::testing::csv_rows(slurp(out / "resources.csv"));
  ASSERT_EQ(resources.size(), 2u) << "the header and the row at the start";
  EXPECT_EQ(resources[1][2], "0") << "no flight yet";
  const auto v = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(v["final_state"], "charging");
  EXPECT_GT(v["camera_frames"].get<int>(), 100);
  EXPECT_GT(v["landing_targets_sent"].get<int>(), 20) << "the pad, for PX4's precision landing";
  const auto j = nlohmann::json::parse(sim.out());
  EXPECT_EQ(j["landing_targets"], v["landing_targets_sent"]) << "every one heard";

  const auto status = run_aerie("station status " + url + op);
  ASSERT_EQ(status.exit_code, 0) << status.err;
  const auto st = nlohmann::json::parse(status.out);
  EXPECT_EQ(st["flights"], 1);
  ASSERT_TRUE(st["vehicle"].is_object()) << status.out;
  EXPECT_EQ(st["vehicle"]["state"], "charging");
  EXPECT_EQ(st["vehicle"]["flights"], 1);
}

// ArduCopter's GUIDED, with the vehicle file's companion.autopilot:
// ardupilot read by both programs. A companion whose file says PX4 is
// refused by what the autopilot's heartbeat says. Then the takeoff through
// MAV_CMD_NAV_TAKEOFF, and the companion killed in the air: GUIDED holds
// the last target, and the GCS failsafe (FS_GCS_TIMEOUT 5 s, FS_GCS_ENABLE
// land) lands the vehicle where it is and it disarms; nothing crashes.
TEST(VehicleCli, WithArduPilotKillingTheCompanionLandsTheVehicleWithTheGcsFailsafe) {
  TempDir dir;
  const fs::path ardupilot = pelican_with(dir.path, "autopilot: px4", "autopilot: ardupilot");
  ASSERT_FALSE(ardupilot.empty());
  AerieProcess sim("sim " + kFourFlights + " --set vehicle=" + ardupilot.string() +
                       " --autopilot udp://127.0.0.1:24555 --realtime 5 --duration 80s --json",
                   dir.path, "sim");
  ASSERT_TRUE(wait_for([&] { return sim.err().find("listening") != std::string::npos; }, 30.0))
      << sim.err();
  const auto px4 = run_aerie("vehicle " + kFourFlights + " --mavlink udp://127.0.0.1:24555");
  EXPECT_EQ(px4.exit_code, 2);
  EXPECT_NE(px4.err.find("aerie: the autopilot at 127.0.0.1:24555 says in its heartbeat that it "
                         "runs ArduPilot, but the vehicle file's companion.autopilot is px4\n"),
            std::string::npos)
      << px4.err;

  std::string said;
  kill_the_companion_in_the_mission(
      sim, "--vehicle " + ardupilot.string() + " --mavlink udp://127.0.0.1:24555", dir.path, said);
  const auto guided = said.find("mode LOITER -> GUIDED");
  ASSERT_NE(guided, std::string::npos) << said;
  const auto takeoff = said.find("takeoff to 1.0 m", guided);
  ASSERT_NE(takeoff, std::string::npos) << said;
  const auto lost = said.find("GCS failsafe: LAND", takeoff);
  ASSERT_NE(lost, std::string::npos) << said;
  EXPECT_NE(said.find("disarmed", lost), std::string::npos) << said;
  EXPECT_EQ(said.find("offboard lost"), std::string::npos) << "PX4's failsafe is not ArduPilot's";
}

// One flight of the four-flight demonstration beside ArduCopter's GUIDED:
// the same sequence, on the pad.
TEST(VehicleCli, AFlightBesideArduPilotLandsOnThePad) {
  TempDir dir;
  const fs::path ardupilot = pelican_with(dir.path, "autopilot: px4", "autopilot: ardupilot");
  ASSERT_FALSE(ardupilot.empty());
  AerieProcess sim("sim " + kFourFlights + " --set vehicle=" + ardupilot.string() +
                       " --autopilot udp://127.0.0.1:24556 --realtime 5 --duration 7m --json",
                   dir.path, "sim");
  ASSERT_TRUE(wait_for([&] { return sim.err().find("listening") != std::string::npos; }, 30.0))
      << sim.err();
  const fs::path out = dir.path / "vehicle";
  const auto vehicle =
      run_aerie("vehicle " + kFourFlights + " --vehicle " + ardupilot.string() +
                " --mavlink udp://127.0.0.1:24556 --duration 6m --out " + out.string());
  ASSERT_EQ(vehicle.exit_code, 0) << vehicle.err;
  ASSERT_EQ(sim.wait(), 0) << sim.err();
  expect_one_flight_on_the_pad(out, sim.out());
  EXPECT_NE(sim.err().find("takeoff to 1.0 m"), std::string::npos) << sim.err();
}
