#include "aerie/guidance/mission_file.hpp"

#include <gtest/gtest.h>

#include <string>

namespace g = aerie::guidance;
using aerie::params::ConfigError;
using aerie::params::Reader;

namespace {

std::string error_of(const std::string& yaml) {
  try {
    (void)g::read_mission(Reader::from_string(yaml, "m.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "ok";
}

const std::string kHead = "name: t\ncruise_speed_mps: 2.0\nrepeat: once\nwaypoints:\n";

TEST(MissionFile, LoadsTheExampleMission) {
  auto m =
      g::load_mission_file(std::string(AERIE_SOURCE_DIR) + "/config/missions/field-survey.yaml");
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->name, "field-survey");
  ASSERT_EQ(m->waypoints.size(), 4u);
  EXPECT_DOUBLE_EQ(m->waypoints[0].hover_s, 5.0);
  EXPECT_DOUBLE_EQ(*m->waypoints[2].speed_mps, 1.5);
  EXPECT_FALSE(m->waypoints[1].speed_mps.has_value());
  EXPECT_DOUBLE_EQ(m->corner_tolerance_m, 1.0);
  EXPECT_EQ(m->repeat, g::Repeat::kOnce);
}

TEST(MissionFile, FewerThanTwoWaypoints) {
  EXPECT_EQ(error_of(kHead + "  - {p: [0, 0, 10]}\n"),
            "m.yaml:4: waypoints: a mission needs at least 2 waypoints, got 1");
}

TEST(MissionFile, RepeatedConsecutiveWaypoint) {
  EXPECT_EQ(error_of(kHead + "  - {p: [0, 0, 10]}\n  - {p: [5, 0, 10]}\n  - {p: [5, 0, 10]}\n"),
            "m.yaml:7: waypoints[2].p: waypoint repeats the one before it");
}

TEST(MissionFile, SpeedsOutsideTheirBounds) {
  EXPECT_EQ(error_of("name: t\ncruise_speed_mps: 0\nrepeat: once\nwaypoints: []\n"),
            "m.yaml:2: cruise_speed_mps: expected a number in [0.1, 100], got '0'");
  // Positive, but so slow the plan filled with NaN.
  EXPECT_EQ(error_of("name: t\ncruise_speed_mps: 1e-300\nrepeat: once\nwaypoints: []\n"),
            "m.yaml:2: cruise_speed_mps: expected a number in [0.1, 100], got '1e-300'");
  EXPECT_EQ(error_of(kHead + "  - {p: [0, 0, 10], speed_mps: -1}\n  - {p: [5, 0, 10]}\n"),
            "m.yaml:5: waypoints[0].speed_mps: expected a number in [0.1, 100], got '-1'");
}

// Every value that becomes an allocation or a loop count is bounded: an
// hour of hover, 10 km from home (1e6 s of hover had taken 7.9 GB).
TEST(MissionFile, HoverAndExtentAreBounded) {
  EXPECT_EQ(error_of(kHead + "  - {p: [0, 0, 10], hover_s: 1e6}\n  - {p: [5, 0, 10]}\n"),
            "m.yaml:5: waypoints[0].hover_s: expected a number in [0, 3600], got '1e6'");
  EXPECT_EQ(error_of(kHead + "  - {p: [0, 0, 10]}\n  - {p: [1e300, 0, 10]}\n"),
            "m.yaml:6: waypoints[1].p: expected numbers in [-10000, 10000], got '1e300'");
  // Each value within its bounds, together a pass of 28 h: 20 km at 0.2 m/s.
  EXPECT_EQ(error_of(kHead + "  - {p: [-10000, 0, 10], speed_mps: 0.2}\n  - {p: [10000, 0, 10]}\n"),
            "m.yaml:4: waypoints: one pass of the mission takes at least 27.8 h at its "
            "speeds, over the 4 h that any flight could last");
}

TEST(MissionFile, WaypointBelowHalfAMetre) {
  EXPECT_EQ(error_of(kHead + "  - {p: [0, 0, 10]}\n  - {p: [5, 0, 0.4]}\n"),
            "m.yaml:6: waypoints[1].p: waypoint altitude 0.4 m is below the minimum of 0.5 m");
}

TEST(MissionFile, UnknownMissingAndMistypedKeys) {
  EXPECT_EQ(error_of(kHead + "  - {p: [0, 0, 10], hover: 3}\n  - {p: [5, 0, 10]}\n"),
            "m.yaml:5: waypoints[0].hover: unknown key (expected one of: hover_s, p, speed_mps)");
  EXPECT_EQ(error_of("name: t\nrepeat: once\nwaypoints: []\n"),
            "m.yaml:1: missing required key 'cruise_speed_mps' in the top level");
  EXPECT_EQ(error_of("name: t\ncruise_speed_mps: 2\nrepeat: twice\nwaypoints: []\n"),
            "m.yaml:3: repeat: expected one of once, cyclic, got 'twice'");
  EXPECT_EQ(error_of(kHead + "  - {p: [0, 0]}\n  - {p: [5, 0, 10]}\n"),
            "m.yaml:5: waypoints[0].p: expected a list of 3 numbers, got a list");
  EXPECT_EQ(error_of(kHead + "  - {p: [0, 0, 10]}\n  - {p: [5, 0, 10]}\ncorner_tolerance_m: -1\n"),
            "m.yaml:7: corner_tolerance_m: expected a number in (0, 100], got '-1'");
}

TEST(MissionFile, SpeedOnLastWaypointOfOnceMission) {
  EXPECT_EQ(error_of(kHead + "  - {p: [0, 0, 10]}\n  - {p: [5, 0, 10], speed_mps: 1}\n"),
            "m.yaml:6: waypoints[1].speed_mps: no segment leaves the last waypoint of a mission "
            "flown once");
}

TEST(MissionFile, MissingFile) {
  auto m = g::load_mission_file("/nonexistent/mission.yaml");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(
      m.error().message,
      "/nonexistent/mission.yaml: cannot open the file for reading (No such file or directory)");
}

}  // namespace
