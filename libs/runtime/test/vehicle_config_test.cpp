#include "aerie/runtime/vehicle_config.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "aerie/geometry/rotation.hpp"

namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

// The pelican's file, its camera file made absolute so a copy elsewhere loads.
std::string pelican_text() {
  std::ifstream in(std::string(AERIE_SOURCE_DIR) + "/config/vehicles/pelican.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string rel = "file: ../cameras/downward.yaml";
  text.replace(text.find(rel), rel.size(),
               "file: " + std::string(AERIE_SOURCE_DIR) + "/config/cameras/downward.yaml");
  return text;
}

// The pelican with one value replaced.
std::string pelican_with(const std::string& from, const std::string& to) {
  std::string text = pelican_text();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(VehicleConfig, LoadsTheDefaultVehicle) {
  auto v = aerie::runtime::load_vehicle_config(std::string(AERIE_SOURCE_DIR) +
                                               "/config/vehicles/pelican.yaml");
  ASSERT_TRUE(v.ok()) << v.error().message;
  EXPECT_EQ(v->name, "pelican");
  EXPECT_NEAR(v->limits.max_tilt_rad, aerie::geometry::deg_to_rad(20.0), 1e-12);
}

TEST(VehicleConfig, BadVehicleFilesNameFileLineAndKey) {
  const std::string good_limits =
      "limits:\n  max_speed_mps: 5\n  max_accel_mps2: 3\n  max_jerk_mps3: 10\n"
      "  max_tilt_deg: 20\n  max_yaw_rate_dps: 45\n";
  const std::string p1 = write_temp(
      "aerie_v1.yaml", "name: x\n" + good_limits + "guidance:\n  nominal_accel_mps2: 4\n");
  auto v1 = aerie::runtime::load_vehicle_config(p1);
  ASSERT_FALSE(v1.ok());
  EXPECT_EQ(v1.error().message,
            p1 + ":9: guidance.nominal_accel_mps2: must not exceed limits.max_accel_mps2");

  const std::string p2 = write_temp("aerie_v2.yaml", "name: x\nlimits:\n  max_speed_mps: -5\n");
  auto v2 = aerie::runtime::load_vehicle_config(p2);
  ASSERT_FALSE(v2.ok());
  EXPECT_EQ(v2.error().message, p2 + ":3: limits.max_speed_mps: expected a number > 0, got '-5'");

  // An unknown top-level key in an otherwise complete vehicle file.
  const std::string p3 = write_temp("aerie_v3.yaml", pelican_text() + "propellers: 4\n");
  auto v3 = aerie::runtime::load_vehicle_config(p3);
  ASSERT_FALSE(v3.ok());
  EXPECT_NE(v3.error().message.find(": propellers: unknown key"), std::string::npos)
      << v3.error().message;

  // A broken section of the physical model.
  const std::string p4 = write_temp("aerie_v4.yaml", pelican_with("mass_kg: 1.65", "mass_kg: -1"));
  auto v4 = aerie::runtime::load_vehicle_config(p4);
  ASSERT_FALSE(v4.ok());
  EXPECT_NE(v4.error().message.find("airframe.mass_kg: expected a number > 0, got '-1'"),
            std::string::npos)
      << v4.error().message;
}

// A value that becomes a loop count or an allocation is bounded by what
// the hardware can be: an IMU at 1 MHz had been accepted and the run never
// finished; a camera file at /dev/zero had been read whole (14.9 GB).
TEST(VehicleConfig, RatesAndFilesAreBoundedByWhatTheHardwareCanBe) {
  const std::string p1 =
      write_temp("aerie_v5.yaml", pelican_with("rate_hz: 200", "rate_hz: 1000000"));
  auto v1 = aerie::runtime::load_vehicle_config(p1);
  ASSERT_FALSE(v1.ok());
  EXPECT_NE(v1.error().message.find("sensors.imu.rate_hz: expected a number in [1, 8000], got "
                                    "'1000000'"),
            std::string::npos)
      << v1.error().message;
  const std::string p2 = write_temp(
      "aerie_v6.yaml",
      pelican_with("file: " + std::string(AERIE_SOURCE_DIR) + "/config/cameras/downward.yaml",
                   "file: /dev/zero"));
  auto v2 = aerie::runtime::load_vehicle_config(p2);
  ASSERT_FALSE(v2.ok());
  EXPECT_NE(v2.error().message.find("/dev/zero: larger than 1 MiB"), std::string::npos)
      << v2.error().message;
}

TEST(VehicleConfig, ASearchThatCanNeverBePlannedIsRefusedWhenLoaded) {
  // A search faster than the vehicle can fly (its tight corners alone would
  // be taken slower, docs/mission-file.md "Corner speeds"). Found at load
  // time, not weeks later when the pad is missed.
  const std::string p = write_temp(
      "aerie_v7.yaml", pelican_with("search: {altitude_m: 6.0, overlap: 0.3, max_radius_m: 12.0, "
                                    "speed_mps: 1.0}",
                                    "search: {altitude_m: 6.0, overlap: 0.9, max_radius_m: 12.0, "
                                    "speed_mps: 6.0}"));
  auto v = aerie::runtime::load_vehicle_config(p);
  ASSERT_FALSE(v.ok());
  // The message names the line of `search:` in the file.
  const std::string text = pelican_text();
  const auto line =
      1 + std::count(text.begin(), text.begin() + text.find("search: {altitude_m"), '\n');
  std::string expected = ":";  // appended: GCC 12's -Wrestrict misfires on a + chain
  expected.append(std::to_string(line));
  expected.append(
      ": autonomy.landing.search: the spiral search cannot be planned within the "
      "vehicle's limits");
  EXPECT_NE(v.error().message.find(expected), std::string::npos) << v.error().message;
}

TEST(VehicleConfig, TheCameraIsPickedFromTheCamchainById) {
  const std::string p = write_temp(
      "aerie_v8.yaml",
      pelican_with("  sensor:\n    full_well_e", "  camera_id: cam1\n  sensor:\n    full_well_e"));
  auto v = aerie::runtime::load_vehicle_config(p);
  ASSERT_FALSE(v.ok());
  EXPECT_NE(v.error().message.find("camera 'cam1' is not in this camchain (it has cam0)"),
            std::string::npos)
      << v.error().message;
}

}  // namespace
