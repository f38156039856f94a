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

// One source of defaults: the parameter structs' defaults are the reference
// vehicle's, so that a struct built in code (a unit test, a tool) flies what
// the vehicle file says. Loading config/vehicles/pelican.yaml gives exactly
// the default-constructed parameters, section by section; a value changed in
// one place and not the other fails here, naming the section.
TEST(VehicleConfig, ThePelicanFileRestatesTheParameterDefaults) {
  namespace a = aerie;
  auto v = a::runtime::load_vehicle_config(std::string(AERIE_SOURCE_DIR) +
                                           "/config/vehicles/pelican.yaml");
  ASSERT_TRUE(v.ok()) << v.error().message;
  const auto differs = [](const char* section, const char* type) {
    return std::string("pelican.yaml's ") + section + " differs from " + type +
           "'s defaults: change both, or neither";
  };
  EXPECT_TRUE(v->limits == a::guidance::VehicleLimits{}) << differs("limits", "VehicleLimits");
  EXPECT_TRUE(v->planner == a::guidance::PlannerParams{}) << differs("guidance", "PlannerParams");
  EXPECT_TRUE(v->control.plant == a::control::PlantModel{})
      << differs("airframe, rotors and aero", "PlantModel");
  EXPECT_TRUE(v->control == a::control::ControlParams{}) << differs("control", "ControlParams");
  const a::estimation::EstimatorParams e;
  EXPECT_TRUE(v->estimator.process == e.process)
      << differs("sensors.imu and estimator.gps/baro", "ProcessNoise");
  EXPECT_TRUE(v->estimator.still == e.still) << differs("estimator.init", "StillnessParams");
  EXPECT_TRUE(v->estimator.accel_consistency == e.accel_consistency)
      << differs("estimator.accel_consistency", "AccelConsistencyParams");
  EXPECT_TRUE(v->estimator.vibration == e.vibration)
      << differs("estimator.vibration", "VibrationParams");
  EXPECT_TRUE(v->estimator == e) << differs("estimator", "EstimatorParams");
  const a::sim::SimVehicle s;
  EXPECT_TRUE(v->sim.model == s.model)
      << differs("airframe, rotors, aero and contact", "VehicleModel");
  EXPECT_TRUE(v->sim.battery == s.battery) << differs("battery", "BatteryParams");
  EXPECT_TRUE(v->sim.charger == s.charger) << differs("charger", "ChargerParams");
  EXPECT_TRUE(v->sim.sensors.imu == s.sensors.imu) << differs("sensors.imu", "ImuParams");
  EXPECT_TRUE(v->sim.sensors.gps == s.sensors.gps) << differs("sensors.gps", "GpsParams");
  EXPECT_TRUE(v->sim.sensors.baro == s.sensors.baro) << differs("sensors.baro", "BaroParams");
  EXPECT_TRUE(v->sim.sensors.mag == s.sensors.mag) << differs("sensors.mag", "MagParams");
  EXPECT_TRUE(v->sim.sensors.rpm == s.sensors.rpm) << differs("sensors.rpm", "RpmParams");
  EXPECT_TRUE(v->sim.sensors.power == s.sensors.power)
      << differs("sensors.power", "PowerSensorParams");
  EXPECT_TRUE(v->sim.camera_sensor == s.camera_sensor)
      << differs("camera.sensor", "CameraSensorParams");
  a::sim::SimVehicle with_its_camera = s;
  with_its_camera.camera_file = "../cameras/downward.yaml";  // a path, not a tunable
  EXPECT_TRUE(v->sim == with_its_camera) << differs("the physical sections", "SimVehicle");
  const a::vision::LandingVisionParams lv;
  EXPECT_TRUE(v->vision.detector == lv.detector) << differs("vision.detector", "DetectorParams");
  EXPECT_TRUE(v->vision.pose == lv.pose) << differs("vision.pose", "BundlePoseParams");
  EXPECT_TRUE(v->vision.filter == lv.filter) << differs("vision.filter", "PadFilterParams");
  EXPECT_TRUE(v->vision.tracking == lv.tracking) << differs("vision.tracking", "TrackingParams");
  EXPECT_TRUE(v->vision == lv) << differs("vision", "LandingVisionParams");
  a::autonomy::AutonomyParams au;
  // The battery policy's copy of the pack's OCV table (autonomy does not
  // depend on the simulator): the battery section's, flattened.
  for (const auto& [soc, volts] : s.battery.ocv_per_cell) {
    au.battery.ocv_per_cell.push_back(soc);
    au.battery.ocv_per_cell.push_back(volts);
  }
  EXPECT_TRUE(v->autonomy.takeoff == au.takeoff) << differs("autonomy.takeoff", "TakeoffParams");
  EXPECT_TRUE(v->autonomy.landing.search == au.landing.search)
      << differs("autonomy.landing.search", "SpiralSearchParams");
  EXPECT_TRUE(v->autonomy.landing == au.landing) << differs("autonomy.landing", "LandingParams");
  EXPECT_TRUE(v->autonomy.battery == au.battery)
      << differs("autonomy.battery", "BatteryPolicyParams");
  EXPECT_TRUE(v->autonomy == au) << differs("autonomy", "AutonomyParams");
  ASSERT_TRUE(v->payload.has_value());
  EXPECT_TRUE(*v->payload == a::runtime::PayloadParams{}) << differs("payload", "PayloadParams");
  ASSERT_TRUE(v->companion.has_value());
  EXPECT_TRUE(v->companion->offboard == a::companion::OffboardParams{})
      << differs("companion", "OffboardParams");
  EXPECT_TRUE(*v->companion == a::companion::CompanionParams{})
      << differs("companion", "CompanionParams");

  // And the comparison sees a value changed in the file alone (the first
  // `noise_m: 0.15` is the barometer's, sensors.baro).
  const std::string changed =
      write_temp("aerie_v_changed.yaml", pelican_with("noise_m: 0.15", "noise_m: 0.16"));
  auto w = a::runtime::load_vehicle_config(changed);
  ASSERT_TRUE(w.ok()) << w.error().message;
  EXPECT_FALSE(w->sim.sensors.baro == s.sensors.baro);
  EXPECT_FALSE(w->sim == with_its_camera);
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
