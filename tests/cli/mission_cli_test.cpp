#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_aerie.hpp"

using aerie::testing::run_aerie;
using aerie::testing::source_path;

namespace {

std::string temp_file(const std::string& name, const std::string& text) {
  const auto p =
      std::filesystem::temp_directory_path() / ("aerie_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p.string();
}

TEST(MissionCli, CheckPrintsFiguresAndJson) {
  const auto human = run_aerie("mission check " + source_path("config/missions/field-survey.yaml"));
  ASSERT_EQ(human.exit_code, 0) << human.err;
  EXPECT_NE(human.out.find("max tilt"), std::string::npos);

  const auto r =
      run_aerie("mission check --json " + source_path("config/missions/field-survey.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"duration_s", "length_m", "max_speed_mps", "max_accel_mps2", "max_tilt_deg", "waypoints"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["waypoints"], 4);
  EXPECT_NEAR(j["max_speed_mps"].get<double>(), 2.0, 1e-6);
  // Four sides of 20 m, corners cut by the fillets.
  EXPECT_GT(j["length_m"].get<double>(), 55.0);
  EXPECT_LT(j["length_m"].get<double>(), 60.0);
  EXPECT_LE(j["max_tilt_deg"].get<double>(), 20.0);
}

TEST(MissionCli, CheckNamesTheCornersWhereTheSpeedWasLowered) {
  // Every mission of config/missions plans; only the tight zigzag is slowed.
  for (const auto& entry : std::filesystem::directory_iterator(source_path("config/missions"))) {
    const std::string name = entry.path().filename().string();
    const auto r = run_aerie("mission check --json " + entry.path().string());
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    const auto slowed = nlohmann::json::parse(r.out)["slowed"];
    ASSERT_TRUE(slowed.is_array()) << name;
    if (name != "zigzag-tight.yaml") {
      EXPECT_TRUE(slowed.empty()) << name;
      continue;
    }
    // Its six corners, named with their lines in the file, at one lower speed.
    ASSERT_EQ(slowed.size(), 6u);
    for (size_t k = 0; k < slowed.size(); ++k) {
      EXPECT_EQ(slowed[k]["waypoint"], k + 1);
      EXPECT_EQ(slowed[k]["line"], k + 11);
      EXPECT_EQ(slowed[k]["reason"], "corner");
      EXPECT_EQ(slowed[k]["from_mps"], 2.5);
      EXPECT_GT(slowed[k]["to_mps"].get<double>(), 1.0);
      EXPECT_LT(slowed[k]["to_mps"].get<double>(), 2.5);
    }
  }
  const auto human = run_aerie("mission check " + source_path("config/missions/zigzag-tight.yaml"));
  ASSERT_EQ(human.exit_code, 0) << human.err;
  EXPECT_NE(human.out.find("speed lowered at 6 waypoints:"), std::string::npos) << human.out;
  EXPECT_NE(human.out.find("waypoints[1] (line 11) corner"), std::string::npos) << human.out;
  const auto plain = run_aerie("mission check " + source_path("config/missions/field-survey.yaml"));
  EXPECT_NE(plain.out.find("every corner, start and stop fits at the commanded speeds"),
            std::string::npos)
      << plain.out;
}

TEST(MissionCli, ImportAndExportQGroundControlPlans) {
  const std::string survey = source_path("config/missions/survey-qgc.plan");
  // A plan is a mission file wherever one is read.
  const auto check = run_aerie("mission check --json " + survey);
  ASSERT_EQ(check.exit_code, 0) << check.err;
  EXPECT_EQ(nlohmann::json::parse(check.out)["waypoints"], 9);
  const std::string yaml = temp_file("imported.yaml", "");
  const auto imported = run_aerie("mission import " + survey + " --out " + yaml);
  ASSERT_EQ(imported.exit_code, 0) << imported.err;
  EXPECT_NE(imported.out.find("9 waypoints written"), std::string::npos) << imported.out;
  const auto again = run_aerie("mission check --json " + yaml);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NEAR(nlohmann::json::parse(again.out)["duration_s"].get<double>(),
              nlohmann::json::parse(check.out)["duration_s"].get<double>(), 1e-3);
  // Exported with the default scenario's origin as home, and read back.
  const std::string plan = temp_file("exported.plan", "");
  const auto exported = run_aerie("mission export " + yaml + " --scenario " +
                                  source_path("config/scenarios/default.yaml") + " --out " + plan);
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  const auto round = run_aerie("mission check --json " + plan);
  ASSERT_EQ(round.exit_code, 0) << round.err;
  EXPECT_NEAR(nlohmann::json::parse(round.out)["duration_s"].get<double>(),
              nlohmann::json::parse(check.out)["duration_s"].get<double>(), 1e-3);
  // Export needs the station position.
  const auto no_home = run_aerie("mission export " + yaml + " --out " + plan);
  EXPECT_NE(no_home.exit_code, 0);
  EXPECT_NE(no_home.err.find("give the station position"), std::string::npos) << no_home.err;
  // A broken plan: one sentence naming the file, nothing written.
  const std::string bad = temp_file("bad.plan", "{\"fileType\": \"Plan\", \"version\": 1}");
  const std::string out = temp_file("never.yaml", "kept");
  const auto refused = run_aerie("mission import " + bad + " --out " + out);
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.err.find(bad + ": expected the key 'mission'"), std::string::npos)
      << refused.err;
  EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << refused.err;
  EXPECT_EQ(aerie::testing::slurp(out), "kept");
  for (const auto& f : {yaml, plan, bad, out}) std::filesystem::remove(f);
}

TEST(MissionCli, CheckRefusesAMissionThatLeavesItsGeofence) {
  const std::string head =
      "name: t\ncruise_speed_mps: 2.0\nrepeat: once\nwaypoints:\n"
      "  - {p: [0, 0, 10]}\n  - {p: [20, 0, 10]}\n  - {p: [20, 20, 10]}\n";
  struct Case {
    std::string fence, expected, where;
  } cases[] = {
      {"    - {inclusion: true, vertices: [[-5, -5], [15, -5], [15, 25], [-5, 25]]}\n",
       "the planned trajectory leaves the geofence ", "at (15.0, 0.0) m from home"},
      {"    - {inclusion: true, vertices: [[5, -5], [25, -5], [25, 25], [5, 25]]}\n",
       "home (the landing station) is outside the mission's geofence", ""},
      // An L around the path: the straight return from (20, 20) cuts its corner.
      {"    - {inclusion: true, vertices: [[-5, -5], [25, -5], [25, 25], [15, 25], [15, 5], "
       "[-5, 5]]}\n",
       "the return from the mission's end to home leaves the geofence at ", "m from home"},
  };
  for (const auto& c : cases) {
    const std::string path = temp_file("fenced.yaml", head + "geofence:\n  polygons:\n" + c.fence);
    const auto r = run_aerie("mission check " + path);
    EXPECT_NE(r.exit_code, 0) << c.fence;
    EXPECT_NE(r.err.find(path + ": " + c.expected), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.where), std::string::npos) << r.err;
    std::filesystem::remove(path);
  }
  const auto ok = run_aerie("mission check " + source_path("config/missions/fenced-square.yaml"));
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST(MissionCli, PlanWritesTheSampledCsv) {
  const auto out = std::filesystem::temp_directory_path() /
                   ("aerie_plan_" + std::to_string(::getpid()) + ".csv");
  const auto r = run_aerie("mission plan " + source_path("config/missions/field-survey.yaml") +
                           " --rate 10 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,px,py,pz,vx,vy,vz,ax,ay,az,jx,jy,jz,sx,sy,sz,yaw,yaw_rate");
  int rows = 0;
  double last_t = -1.0;
  for (std::string line; std::getline(in, line); ++rows) {
    const double t = std::stod(line.substr(0, line.find(',')));
    EXPECT_GT(t, last_t);
    last_t = t;
  }
  const auto check = nlohmann::json::parse(
      run_aerie("mission check --json " + source_path("config/missions/field-survey.yaml")).out);
  const double duration = check["duration_s"];
  EXPECT_NEAR(last_t, duration, 1e-6);
  EXPECT_NEAR(rows, duration * 10.0 + 1.0, 1.0);
  std::filesystem::remove(out);
}

TEST(MissionCli, InvalidMissionsExitNonZeroWithOneClearSentence) {
  const std::string head = "name: t\ncruise_speed_mps: 2.0\nrepeat: once\nwaypoints:\n";
  struct Case {
    std::string yaml, expected;
  } cases[] = {
      {head + "  - {p: [0, 0, 10]}\n", "a mission needs at least 2 waypoints"},
      {head + "  - {p: [0, 0, 10]}\n  - {p: [0, 0, 10]}\n", "waypoint repeats the one before it"},
      {head + "  - {p: [0, 0, 10], speed_mps: 0}\n  - {p: [5, 0, 10]}\n",
       "waypoints[0].speed_mps: expected a number in [0.1, 100]"},
      {head + "  - {p: [0, 0, 10]}\n  - {p: [5, 0, 0.2]}\n", "below the minimum of 0.5 m"},
      {head + "  - {p: [0, 0, 10], speed_mps: 9}\n  - {p: [50, 0, 10]}\n",
       ":5: waypoints[0]: segment speed 9 m/s exceeds the vehicle limit of 5 m/s"},
  };
  int i = 0;
  for (const auto& c : cases) {
    const std::string path = temp_file("bad" + std::to_string(i++) + ".yaml", c.yaml);
    const auto r = run_aerie("mission check " + path);
    EXPECT_NE(r.exit_code, 0) << c.yaml;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << r.err;  // names the file
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    std::filesystem::remove(path);
  }
}

TEST(MissionCli, AnOutputThatCannotBeReplacedSaysWhy) {
  // The reason survives the clean-up of the temporary file (it had read
  // "(Success)").
  const auto dir =
      std::filesystem::temp_directory_path() / ("aerie_plan_dir_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "inside");
  const auto r = run_aerie("mission plan " + source_path("config/missions/field-survey.yaml") +
                           " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(dir.string() + ": cannot replace the file (Is a directory)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.string() + ".tmp"));
  std::filesystem::remove_all(dir);
}

TEST(MissionCli, BadVehicleFileAndMissingFiles) {
  const std::string vehicle = temp_file("vehicle.yaml", "name: x\nlimits: {}\n");
  const auto r = run_aerie("mission check --vehicle " + vehicle + " " +
                           source_path("config/missions/field-survey.yaml"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(vehicle + ":2: missing required key 'limits.max_speed_mps'"),
            std::string::npos)
      << r.err;
  std::filesystem::remove(vehicle);
  const auto m = run_aerie("mission check /nonexistent/m.yaml");
  EXPECT_EQ(m.exit_code, 1);
  EXPECT_NE(m.err.find("/nonexistent/m.yaml: cannot open the file"), std::string::npos);
}

TEST(MissionCli, PlanToUnwritablePathFailsCleanly) {
  const auto r = run_aerie("mission plan " + source_path("config/missions/field-survey.yaml") +
                           " --out /nonexistent/dir/x.csv");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent/dir/x.csv: cannot open for writing"), std::string::npos);
}

// The sample rate is finite and at most 1 kHz: NaN had written a header-only
// CSV, 1e7 Hz passed 1 GB. Nothing is written.
TEST(MissionCli, PlanRefusesARateThatIsNotFiniteOrTooHigh) {
  const std::string m = source_path("config/missions/field-survey.yaml");
  for (const char* rate : {"nan", "1e7", "0", "inf"}) {
    SCOPED_TRACE(rate);
    const std::string out = "/tmp/aerie_rate_" + std::to_string(::getpid()) + ".csv";
    const auto r = run_aerie("mission plan " + m + " --rate " + rate + " --out " + out);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(
        r.err.find("--rate: expected a number in [0.1, 1000], got '" + std::string(rate) + "'"),
        std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

}  // namespace
