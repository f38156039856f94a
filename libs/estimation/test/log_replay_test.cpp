#include "aerie/estimation/log_replay.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace e = aerie::estimation;
namespace fs = std::filesystem;

namespace {

TEST(LogReplay, MalformedAndTruncatedLogsNameFileAndLine) {
  const fs::path d = fs::temp_directory_path() / "aerie_bad_log";
  fs::create_directories(d);
  std::ofstream(d / "IMU.txt") << "0 0 0 0 0 0 0 -9.8\n25 25 0 0 0 0 0\n";
  std::ofstream(d / "GPS.txt") << "0 3 0 0 0 0 39.8 -105.2 1800 1800 0 0 0 0\n";
  std::ofstream(d / "MAG.txt") << "0 0 300 -90 300 0 0 0\n";
  auto r = e::read_inertialnav_log(d.string());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            (d / "IMU.txt").string() + ":2: expected at least 8 columns, got 7 (truncated row?)");
  std::ofstream(d / "IMU.txt") << "0 0 0 0 0 0 0 -9.8\n25 25 0 x 0 0 0 -9.8\n";
  r = e::read_inertialnav_log(d.string());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, (d / "IMU.txt").string() + ":2: 'x' is not a number");
  r = e::read_inertialnav_log((d / "nothing").string());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("not a directory"), std::string::npos);
}

}  // namespace

// The replay's parameter file and ReplayProfile's defaults are one source:
// loading config/replay/inertialnav.yaml gives exactly the defaults, and
// the noise replaces only the sensor parts of the vehicle's model.
TEST(ReplayProfile, TheShippedFileRestatesTheDefaults) {
  const auto p = aerie::estimation::ReplayProfile::load(std::string(AERIE_SOURCE_DIR) +
                                                        "/config/replay/inertialnav.yaml");
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_TRUE(p->noise == aerie::estimation::ReplayNoise{})
      << "inertialnav.yaml's noise differs from ReplayNoise's defaults: change both, or neither";
  EXPECT_TRUE(p->options == aerie::estimation::ReplayOptions{})
      << "inertialnav.yaml's replay differs from ReplayOptions's defaults: change both, or neither";

  aerie::estimation::EstimatorParams vehicle;
  const aerie::estimation::EstimatorParams replayed = p->noise.applied_to(vehicle);
  EXPECT_EQ(replayed.process.gyro_noise, p->noise.gyro_noise);
  EXPECT_EQ(replayed.gps_noise_h_m, p->noise.gps_noise_h_m);
  EXPECT_EQ(replayed.gate_3dof, vehicle.gate_3dof) << "the gates are the vehicle's";
  EXPECT_EQ(replayed.still_s, vehicle.still_s);
}

TEST(ReplayProfile, ABadFileNamesItsLineAndKey) {
  const std::string path = testing::TempDir() + "aerie_replay_bad.yaml";
  std::ifstream in(std::string(AERIE_SOURCE_DIR) + "/config/replay/inertialnav.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string from = "gps_noise_h_m: 1.0";
  ASSERT_NE(s.find(from), std::string::npos);
  s.replace(s.find(from), from.size(), "gps_noise_h_m: -1.0");
  std::ofstream(path) << s;
  const auto p = aerie::estimation::ReplayProfile::load(path);
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().message.find("aerie_replay_bad.yaml:"), std::string::npos)
      << p.error().message;
  EXPECT_NE(p.error().message.find("noise.gps_noise_h_m"), std::string::npos) << p.error().message;
}
