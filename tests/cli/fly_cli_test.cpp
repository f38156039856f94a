#include <gtest/gtest.h>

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
  EXPECT_NE(r.err.find("--set gps.noise_scale: expected a number >= 0"), std::string::npos)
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
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    SCOPED_TRACE(std::to_string(kmh) + " km/h");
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
  EXPECT_FALSE(c.contains("failure"));
}

}  // namespace
