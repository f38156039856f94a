#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "run_aerie.hpp"

using aerie::testing::run_aerie;
using aerie::testing::source_path;

namespace {

TEST(FlyCli, FliesTheMissionAndReportsJson) {
  const auto r = run_aerie("fly " + source_path("config/missions/field-survey.yaml") +
                           " --state truth --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"sim_s", "wall_s", "tracking_rms_m", "tracking_max_m", "max_tilt_deg",
                          "touchdown_error_m", "crashed"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_FALSE(j["crashed"].get<bool>());
  EXPECT_GT(j["sim_s"].get<double>(), 60.0);
  EXPECT_LT(j["tracking_rms_m"].get<double>(), 0.05);
  // The default state source is the EKF, which adds its figures.
  const auto e = run_aerie("fly " + source_path("config/missions/field-survey.yaml") + " --json");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const auto k = nlohmann::json::parse(e.out);
  for (const char* key : {"estimate_rms_m", "estimate_vel_rms_mps", "gps_rms_m"}) {
    EXPECT_TRUE(k.contains(key)) << key;
  }
  EXPECT_EQ(k["state"], "ekf");
  EXPECT_FALSE(k["crashed"].get<bool>());
}

TEST(FlyCli, EveryConfigMissionFlies) {
  // The tight zigzag among them, its corners taken slower than its 2.5 m/s.
  for (const auto& entry : std::filesystem::directory_iterator(source_path("config/missions"))) {
    const auto r = run_aerie("fly " + entry.path().string() + " --json");
    ASSERT_EQ(r.exit_code, 0) << entry.path() << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j["crashed"].get<bool>()) << entry.path();
    EXPECT_TRUE(j["mission_flown"].get<bool>()) << entry.path();
    EXPECT_LT(j["tracking_max_m"].get<double>(), 0.5) << entry.path();
  }
}

TEST(FlyCli, HumanReadableReport) {
  const auto r = run_aerie("fly " + source_path("config/missions/field-survey.yaml") +
                           " --set wind.mean_kmh=10 --set wind.turbulence=1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("tracking error"), std::string::npos);
  EXPECT_NE(r.out.find("crashed                 no"), std::string::npos) << r.out;
}

TEST(FlyCli, BadOverridesAndFilesFailWithOneSentence) {
  const std::string m = source_path("config/missions/field-survey.yaml");
  auto r = run_aerie("fly " + m + " --set wind.speed=3");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--set wind.speed: unknown key"), std::string::npos) << r.err;
  r = run_aerie("fly " + m + " --set gps.noise_scale=-1");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--set gps.noise_scale: expected a number in [0, 100]"), std::string::npos)
      << r.err;
  r = run_aerie("fly " + m + " --scenario /nonexistent/s.yaml");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent/s.yaml: cannot open the file for reading"), std::string::npos);
  r = run_aerie("fly /nonexistent/m.yaml");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

// A wind beyond what the vehicle can hold (about 35 km/h, docs/reliability.md):
// it lands where it is and says so, instead of drifting and calling it a
// landing (it touched down 48 m from home at 50 km/h, 512 m at 70).
TEST(FlyCli, AWindBeyondTheVehiclesLimitIsLandedInAndReported) {
  const std::string m = source_path("config/missions/field-survey.yaml");
  for (const int kmh : {50, 70}) {
    const auto r =
        run_aerie("fly " + m + " --set wind.mean_kmh=" + std::to_string(kmh) + " --json");
    SCOPED_TRACE(std::to_string(kmh) + " km/h");
    // Landed safely, but the mission asked for was not flown: a failed run.
    ASSERT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("the mission was not flown: could not hold its position"),
              std::string::npos)
        << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j["mission_flown"].get<bool>());
    EXPECT_FALSE(j["position_held"].get<bool>());
    EXPECT_NE(j["failure"].get<std::string>().find("could not hold its position"),
              std::string::npos);
    EXPECT_FALSE(j["crashed"].get<bool>());
    EXPECT_LT(j["touchdown_error_m"].get<double>(), 60.0);
  }
  const auto calm =
      run_aerie("fly " + m + " --set wind.mean_kmh=30 --set wind.turbulence=1 --json");
  ASSERT_EQ(calm.exit_code, 0) << calm.err;
  const auto c = nlohmann::json::parse(calm.out);
  EXPECT_TRUE(c["position_held"].get<bool>());
  EXPECT_TRUE(c["mission_flown"].get<bool>());
  EXPECT_FALSE(c.contains("failure"));
}

// The exit status tells the truth (docs/outputs.md): 2 with one line on
// stderr saying why, after the report, for a crash, a flight that never
// took off or landed, a mission not flown; the report is still printed.
TEST(FlyCli, AFailedFlightExitsTwoWithTheReason) {
  const std::string m = source_path("config/missions/survey-2min.yaml");
  struct Case {
    std::string args, reason;
  };
  const Case cases[] = {
      {"--set wind.mean_kmh=150 --set wind.turbulence=5", "aerie: the vehicle crashed ("},
      {"--set imu.noise_scale=100",
       "aerie: the flight did not end on the ground: did not take off in 3600 s"},
      // Fixes 100 times noisier: the mission is flown, the landing tens of
      // metres from home.
      {"--set gps.noise_scale=100", "aerie: it landed "},
      {"", ""},  // the control: the default scenario flies the mission
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const auto r = run_aerie("fly " + m + " " + c.args);
    EXPECT_NE(r.out.find("mission flown"), std::string::npos) << "no report: " << r.out;
    if (c.reason.empty()) {
      EXPECT_EQ(r.exit_code, 0) << r.err;
      continue;
    }
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err.rfind(c.reason, 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

// An estimate lost in the air to an injected fault: the emergency landing
// is the safe answer the scenario asks for, reported, and not a failure.
TEST(FlyCli, AnEmergencyLandingAnInjectedFaultAsksForIsNotAFailure) {
  const std::string m = source_path("config/missions/survey-2min.yaml");
  const auto injected = run_aerie(
      "fly " + m +
      " --json --set 'faults=[{type: sensor_dropout, sensor: imu, at_s: 20, duration_s: 1}]'");
  const auto ji = nlohmann::json::parse(injected.out);
  EXPECT_FALSE(ji["mission_flown"].get<bool>());
  EXPECT_NE(ji["failure"].get<std::string>().find("the state estimate became invalid"),
            std::string::npos);
  EXPECT_EQ(injected.exit_code, 0) << injected.err;
}

}  // namespace
