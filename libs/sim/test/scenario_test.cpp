#include "aerie/sim/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "sim_test_support.hpp"

namespace {

using aerie::sim::FaultTimeline;
using aerie::sim::FaultType;
using aerie::sim::load_scenario;
using aerie::sim::testing::config;

std::string write_temp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}

std::string error_of(const std::string& path, const std::vector<std::string>& overrides = {}) {
  auto s = load_scenario(path, overrides);
  return s.ok() ? "ok" : s.error().message;
}

TEST(Scenario, LoadsTheDefaultAndResolvesPaths) {
  auto s = load_scenario(config("scenarios/default.yaml"));
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->seed, 1u);
  EXPECT_TRUE(std::filesystem::exists(s->vehicle_path)) << s->vehicle_path;
  EXPECT_TRUE(std::filesystem::exists(s->mission_path)) << s->mission_path;
  EXPECT_DOUBLE_EQ(s->pad.size_m, 0.9);
  EXPECT_NE(s->effective_yaml.find("mean_kmh"), std::string::npos);
}

TEST(Scenario, RequiredOverrideKeysExist) {
  auto s = load_scenario(config("scenarios/default.yaml"),
                         {"seed=42", "mission=/tmp/m.yaml", "wind.mean_kmh=30", "wind.turbulence=1",
                          "pad.x=1.5", "pad.y=-2", "pad.yaw_deg=90", "gps.noise_scale=0.1"});
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->seed, 42u);
  EXPECT_EQ(s->mission_path, "/tmp/m.yaml");
  EXPECT_NEAR(s->wind.mean_speed_mps, 30.0 / 3.6, 1e-12);
  EXPECT_DOUBLE_EQ(s->wind.turbulence, 1.0);
  EXPECT_DOUBLE_EQ(s->pad.x_m, 1.5);
  EXPECT_DOUBLE_EQ(s->pad.y_m, -2.0);
  EXPECT_NEAR(s->pad.yaw_rad, M_PI / 2, 1e-12);
  EXPECT_DOUBLE_EQ(s->gps_noise_scale, 0.1);
  EXPECT_NE(s->effective_yaml.find("noise_scale: 0.1"), std::string::npos);
}

TEST(Scenario, BadOverridesAreCheckedAsStrictlyAsTheFile) {
  const std::string d = config("scenarios/default.yaml");
  EXPECT_EQ(error_of(d, {"wind.mean_kph=30"}),
            "--set wind.mean_kph: unknown key (expected one of: direction_deg, "
            "direction_walk_deg_per_sqrt_s, mean_kmh, schedule, turbulence)");
  EXPECT_EQ(error_of(d, {"wind.mean_kmh=-3"}),
            "--set wind.mean_kmh: expected a number in [0, 150], got '-3'");
  EXPECT_EQ(error_of(d, {"seed=abc"}), "--set seed: expected an integer, got 'abc'");
  EXPECT_EQ(error_of(d, {"gps.noise_scale"}),
            "--set gps.noise_scale: expected KEY=VALUE with a dotted KEY");
}

TEST(Scenario, BadFilesNameFileLineAndKey) {
  const std::string head =
      "name: t\nseed: 1\nvehicle: v.yaml\nmission: m.yaml\nbundle: b.yaml\npad: {x: 0, y: 0, "
      "yaw_deg: 0}\n"
      "wind: {mean_kmh: 0, turbulence: 0}\n";
  const std::string a = write_temp("aerie_s1.yaml", head + "duration: 4 hours\n");
  EXPECT_EQ(error_of(a), a + ":8: duration: '4 hours' is not a duration (expected e.g. 90s, "
                             "15m, 4h or 250ms)");
  const std::string b = write_temp("aerie_s2.yaml", head + "faults:\n  - {type: gps_outage}\n");
  EXPECT_EQ(error_of(b), b + ":9: missing required key 'faults[0].at_s' in 'faults[0]'");
  const std::string c = write_temp(
      "aerie_s3.yaml",
      head + "faults:\n  - {type: motor_degradation, at_s: 1, motor: 4, efficiency: 0.5}\n");
  EXPECT_EQ(error_of(c), c + ":9: faults[0].motor: expected an integer in [0, 3], got '4'");
  const std::string e = write_temp("aerie_s4.yaml", head + "pad_x: 3\n");
  EXPECT_NE(error_of(e).find(e + ":8: pad_x: unknown key"), std::string::npos);
  const std::string f = write_temp("aerie_s5.yaml", "name: t\nseed: 1\n");
  EXPECT_EQ(error_of(f), f + ":1: missing required key 'vehicle' in the top level");
  const std::string g =
      write_temp("aerie_s6.yaml", head + "faults:\n  - {type: meteor, at_s: 1}\n");
  EXPECT_NE(error_of(g).find(g + ":9: faults[0].type: expected one of gps_outage"),
            std::string::npos);
  // A folder where a file belongs is named by the key that points there.
  EXPECT_EQ(error_of(config("scenarios/default.yaml"), {"vehicle=" + config("vehicles")}),
            "--set vehicle: '" + config("vehicles") + "' is a directory; expected a file");
}

TEST(Scenario, FaultsCanCountFromALiftoff) {
  const std::string head =
      "name: t\nseed: 1\nvehicle: v.yaml\nmission: m.yaml\nbundle: b.yaml\npad: {x: 0, y: 0, "
      "yaw_deg: 0}\nwind: {mean_kmh: 0, turbulence: 0}\n";
  const std::string a = write_temp(
      "aerie_s7.yaml", head + "faults:\n  - {type: power_drain, after_liftoff: 2, at_s: 5, "
                              "duration_s: 10, power_w: 100}\n  - {type: computer_reset, at_s: 50}\n");
  auto s = load_scenario(a);
  ASSERT_TRUE(s) << s.error().message;
  FaultTimeline timeline(s->faults);
  using aerie::Timestamp;
  const auto active = [&](double t) {
    return timeline.active(FaultType::kPowerDrain, Timestamp::from_seconds(t)) != nullptr;
  };
  EXPECT_TRUE(std::isinf(timeline.faults()[0].start_s()));  // not before its liftoff
  EXPECT_EQ(timeline.faults()[1].start_s(), 50.0);
  timeline.on_liftoff(1, Timestamp::from_seconds(100.0));
  EXPECT_FALSE(active(106.0));
  timeline.on_liftoff(2, Timestamp::from_seconds(700.0));
  EXPECT_FALSE(active(704.9));
  EXPECT_TRUE(active(705.0));
  EXPECT_TRUE(active(714.9));
  EXPECT_FALSE(active(715.0));
  const std::string b = write_temp(
      "aerie_s8.yaml", head + "faults:\n  - {type: wind_gust, after_liftoff: -1, at_s: 5, "
                              "velocity_mps: [1, 0, 0]}\n");
  EXPECT_NE(error_of(b).find(b + ":9: faults[0].after_liftoff: expected an integer in [0, "),
            std::string::npos)
      << error_of(b);
}

}  // namespace
