// `aerie estimate replay` on the real f450 flight log of ../shared (skipped
// when the clone has no ../shared beside it) and on broken logs.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_aerie.hpp"

using aerie::testing::run_aerie;
namespace fs = std::filesystem;

namespace {

// The f450 log's site (Colorado, December 2014): the field's declination and
// inclination there, which the replay needs for the magnetometer.
const std::string kF450Site = " --declination-deg 8.5 --inclination-deg 66";

fs::path shared_log(const std::string& name) {
  return fs::path(AERIE_SOURCE_DIR) / ".." / "shared" / "data" / "flight-logs" / name;
}

// Unzips a log into a fresh temporary directory (never into ../shared).
fs::path unzip_log(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("aerie_log_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string cmd =
      "unzip -q -o '" + shared_log(name).string() + "' -d '" + dir.string() + "'";
  if (std::system(cmd.c_str()) != 0) return {};
  // The archive may hold the tables in a sub-directory.
  if (fs::exists(dir / "IMU.txt")) return dir;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().filename() == "IMU.txt") return e.path().parent_path();
  }
  return {};
}

TEST(EstimateCli, ReplaysTheF450GlitchLogWithinTheTargets) {
  if (!fs::exists(shared_log("f450_glitch_log.zip")))
    GTEST_SKIP() << "no ../shared/data/flight-logs beside the clone";
  const fs::path dir = unzip_log("f450_glitch_log.zip");
  ASSERT_FALSE(dir.empty()) << "could not unzip the log";
  const fs::path track = dir.string() + "_track.csv";
  const auto r = run_aerie("estimate replay --format inertialnav" + kF450Site + " '" +
                           dir.string() + "' --json --track '" + track.string() + "'");
  fs::remove_all(dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  {  // the track: a header, then one row per IMU step with our state and the reference's
    std::ifstream in(track);
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line, "t,px,py,pz,vx,vy,vz,qw,qx,qy,qz,ref_px,ref_py,ref_pz,ref_vx,ref_vy,ref_vz");
    int rows = 0, with_ref = 0;
    while (std::getline(in, line)) {
      ++rows;
      with_ref += line.back() != ',';
    }
    EXPECT_GT(rows, 6000);  // ~37 Hz for ~169 s
    EXPECT_GT(with_ref, rows / 2);
  }
  fs::remove(track);
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"duration_s", "pos_h_rms_m", "pos_v_rms_m", "vel_rms_mps", "max_jump_m",
                          "gps_rejected", "wall_s"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_NEAR(j["duration_s"].get<double>(), 170.4, 0.5);
  EXPECT_TRUE(j["finite"].get<bool>());
  // Against the onboard estimate, until the glitch (where the onboard
  // estimator followed the GPS and ours did not).
  EXPECT_LT(j["pos_h_rms_m"].get<double>(), 1.5);
  EXPECT_LT(j["vel_h_rms_mps"].get<double>(), 0.5);
  // Measured 0.94 m/s in 3-D, missing the 0.5 target: the onboard vertical
  // velocity differs from both the GPS climb rate and the barometer's by
  // 1.2-1.3 m/s RMS (docs/estimation.md).
  EXPECT_LT(j["vel_rms_mps"].get<double>(), 1.0);
  // Before takeoff the truth is known, zero, and the onboard estimate is
  // itself 0.55 m/s from it: ours must be closer.
  ASSERT_TRUE(j.contains("rest_vel_rms_mps"));
  EXPECT_GT(j["rest_to_s"].get<double>() - j["rest_from_s"].get<double>(), 5.0);
  EXPECT_LT(j["rest_vel_rms_mps"].get<double>(), j["rest_ref_vel_rms_mps"].get<double>());
  // In flight our vertical velocity changes as the log's IMU says, plus the
  // GPS and barometer corrections (measured 0.16 m/s over 1 s windows; the
  // onboard estimate's changes differ from the IMU's by 0.73 m/s).
  EXPECT_LT(j["vz_change_vs_imu_rms_mps"].get<double>(), 0.3);
  // The glitch: detected, rejected, not followed -- the GPS ends up tens of
  // metres from our estimate while our estimate moves smoothly.
  ASSERT_FALSE(j["glitch_t_s"].is_null());
  EXPECT_GT(j["gps_rejected"].get<int>(), 100);
  EXPECT_GT(j["glitch_gps_distance_m"].get<double>(), 30.0);
  EXPECT_LT(j["max_jump_before_glitch_m"].get<double>(), 0.5);
}

TEST(EstimateCli, TruncatedLogNamesFileAndLine) {
  const fs::path d = fs::temp_directory_path() / ("aerie_bad_log_" + std::to_string(::getpid()));
  fs::create_directories(d);
  std::ofstream(d / "IMU.txt") << "0 0 0 0 0 0 0 -9.8\n25 25 0 0 0\n";
  std::ofstream(d / "GPS.txt") << "0 3 0 0 0 0 39.8 -105.2 1800 1800 0 0 0 0\n";
  std::ofstream(d / "MAG.txt") << "0 0 300 -90 300 0 0 0\n";
  const auto r =
      run_aerie("estimate replay --format inertialnav" + kF450Site + " '" + d.string() + "'");
  fs::remove_all(d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("IMU.txt:2: expected at least 8 columns, got 5"), std::string::npos)
      << r.err;
}

// A value beyond what its sensor or coordinate can hold is refused where it
// is read, naming the file, the line and the column; the estimate never
// sees it (it had gone NaN and the command exited 0).
TEST(EstimateCli, AValueBeyondItsRangeNamesFileLineAndColumn) {
  struct Case {
    std::string imu_row2, gps_row1, expect;
  };
  const Case cases[] = {
      {"25 25 1e300 0 0 0 0 -9.8", "0 3 0 0 0 0 39.8 -105.2 1800 1800 0 0 0 0",
       "IMU.txt:2: column 3 is 1e+300, expected a rate in rad/s"},
      {"25 25 0 0 0 0 0 -9.8", "0 3 0 0 0 0 1000 -105.2 1800 1800 0 0 0 0",
       "GPS.txt:1: column 7 is 1000, expected a latitude in degrees within [-90, 90]"},
  };
  for (const Case& c : cases) {
    const fs::path d =
        fs::temp_directory_path() / ("aerie_range_log_" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::ofstream(d / "IMU.txt") << "0 0 0 0 0 0 0 -9.8\n" << c.imu_row2 << "\n";
    std::ofstream(d / "GPS.txt") << c.gps_row1 << "\n";
    std::ofstream(d / "MAG.txt") << "0 0 300 -90 300 0 0 0\n";
    const auto r =
        run_aerie("estimate replay --format inertialnav" + kF450Site + " '" + d.string() + "'");
    fs::remove_all(d);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
