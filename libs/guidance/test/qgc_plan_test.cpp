// QGroundControl plan import and export (qgc_plan.hpp), against the real
// plans of ../shared/data/qgc-plans (QGroundControl's own test data) and
// against positions computed here independently of GeographicLib.
#include "aerie/guidance/qgc_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "aerie/geometry/rotation.hpp"
#include "aerie/guidance/mission_file.hpp"
#include "guidance_test_support.hpp"

namespace g = aerie::guidance;
namespace fs = std::filesystem;
using Eigen::Vector3d;
using nlohmann::json;

namespace {

fs::path plans_dir() {
  return fs::path(AERIE_SOURCE_DIR) / ".." / "shared" / "data" / "qgc-plans";
}

json read_json(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return json::parse(s.str());
}

// WGS-84 geodetic to ECEF, and ECEF to the ENU frame of an origin: the
// textbook formulas, written out here so the test does not check
// GeographicLib against itself.
Vector3d ecef(double lat_deg, double lon_deg, double h) {
  const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2.0 - f);
  const double lat = aerie::geometry::deg_to_rad(lat_deg),
               lon = aerie::geometry::deg_to_rad(lon_deg);
  const double n = a / std::sqrt(1.0 - e2 * std::sin(lat) * std::sin(lat));
  return {(n + h) * std::cos(lat) * std::cos(lon), (n + h) * std::cos(lat) * std::sin(lon),
          (n * (1.0 - e2) + h) * std::sin(lat)};
}

Vector3d enu(const g::GeoPoint& origin, double lat_deg, double lon_deg, double h) {
  const Vector3d d = ecef(lat_deg, lon_deg, h) - ecef(origin.lat_deg, origin.lon_deg, origin.alt_m);
  const double lat = aerie::geometry::deg_to_rad(origin.lat_deg);
  const double lon = aerie::geometry::deg_to_rad(origin.lon_deg);
  return {-std::sin(lon) * d.x() + std::cos(lon) * d.y(),
          -std::sin(lat) * std::cos(lon) * d.x() - std::sin(lat) * std::sin(lon) * d.y() +
              std::cos(lat) * d.z(),
          std::cos(lat) * std::cos(lon) * d.x() + std::cos(lat) * std::sin(lon) * d.y() +
              std::sin(lat) * d.z()};
}

g::MissionContext pelican() {
  g::MissionContext c;
  c.max_speed_mps = g::testing::pelican_limits().max_speed_mps;
  return c;
}

std::string import_error(const json& plan) {
  auto m = g::import_plan_text(plan.dump(), "t.plan", pelican());
  return m ? std::string("imported") : m.error().message;
}

bool has_note(const g::MissionSpec& m, const std::string& text) {
  for (const auto& n : m.notes) {
    if (n.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(QgcPlan, RealPlansAreRefusedAtTheFirstItemAerieCannotHonour) {
  if (!fs::exists(plans_dir())) GTEST_SKIP() << "no ../shared/data/qgc-plans beside the clone";
  auto ardupilot =
      g::import_plan_file((plans_dir() / "ArduPilotSITL-ArduCopter.plan").string(), pelican());
  ASSERT_FALSE(ardupilot.ok());
  EXPECT_NE(ardupilot.error().message.find(
                "ArduPilotSITL-ArduCopter.plan: mission.items[4] (doJumpId 5, command 201 "
                "DO_SET_ROI): aerie holds one heading"),
            std::string::npos)
      << ardupilot.error().message;
  auto section = g::import_plan_file((plans_dir() / "SectionTest.plan").string(), pelican());
  ASSERT_FALSE(section.ok());
  EXPECT_NE(section.error().message.find(
                "SectionTest.plan: mission.items[3] (doJumpId 4, command 205 DO_MOUNT_CONTROL): "
                "aerie's cameras are fixed"),
            std::string::npos)
      << section.error().message;
}

TEST(QgcPlan, EachItemThatCannotBeHonouredIsNamed) {
  if (!fs::exists(plans_dir())) GTEST_SKIP() << "no ../shared/data/qgc-plans beside the clone";
  // The ArduPilot plan's refused items, one at a time, each with what to change.
  const json full = read_json(plans_dir() / "ArduPilotSITL-ArduCopter.plan");
  struct Case {
    size_t item;
    std::string expected;
  } cases[] = {
      {4, "mission.items[4] (doJumpId 5, command 201 DO_SET_ROI)"},
      {5,
       "mission.items[5] (doJumpId 6, command 16 NAV_WAYPOINT): its altitude follows the "
       "terrain (AltitudeMode 3)"},
      {7,
       "mission.items[7] (doJumpId 8, command 16 NAV_WAYPOINT): its altitude follows the "
       "terrain (AltitudeMode 4)"},
      {8,
       "mission.items[8] (doJumpId 9, command 82 NAV_SPLINE_WAYPOINT): aerie flies straight "
       "segments"},
  };
  for (const Case& c : cases) {
    json plan = full;
    auto& items = plan["mission"]["items"];
    json kept = json::array();
    for (size_t i = 0; i < items.size(); ++i) {
      if (i == c.item || (i != 4 && i != 5 && i != 7 && i != 8)) kept.push_back(items[i]);
    }
    items = kept;
    // Indices shift once the earlier refused items are gone; the doJumpId does not.
    const std::string error = import_error(plan);
    const std::string tail = c.expected.substr(c.expected.find(" ("));
    EXPECT_NE(error.find(tail), std::string::npos) << error;
  }
}

TEST(QgcPlan, TheArduPilotPlanConvertsItemByItemToHandComputedPositions) {
  if (!fs::exists(plans_dir())) GTEST_SKIP() << "no ../shared/data/qgc-plans beside the clone";
  json plan = read_json(plans_dir() / "ArduPilotSITL-ArduCopter.plan");
  // Without the items aerie refuses (ROI, two terrain-following waypoints, a spline).
  json kept = json::array();
  const auto& items = plan["mission"]["items"];
  for (size_t i = 0; i < items.size(); ++i) {
    if (i != 4 && i != 5 && i != 7 && i != 8) kept.push_back(items[i]);
  }
  plan["mission"]["items"] = kept;
  auto m = g::import_plan_text(plan.dump(), "ardupilot.plan", pelican());
  ASSERT_TRUE(m.ok()) << m.error().message;
  // Around the planned home (-35.363261, 149.16523, 584 m).
  const g::GeoPoint home{-35.363261, 149.16523, 584.0};
  auto at = [&](double lat, double lon, double above_home) {
    return enu(home, lat, lon, home.alt_m + above_home);
  };
  const std::vector<Vector3d> expected = {
      at(home.lat_deg, home.lon_deg, 30.0),        // items[0] takeoff: straight up to 30 m
      at(-35.3497863, 149.1817532, 60.0),          // items[1] relative altitude (frame 3)
      at(-35.363261, 149.1982764, 734.0 - 584.0),  // items[3] 734 m above sea level (frame 0)
      at(-35.3902103, 149.16523, 100.0),           // items[6] loiter 30 s
      at(-35.3408032, 149.143199, 15.0),           // items[9]
  };
  ASSERT_EQ(m->waypoints.size(), expected.size());
  for (size_t k = 0; k < expected.size(); ++k) {
    EXPECT_LT((m->waypoints[k].p_W - expected[k]).norm(), 0.01)
        << "waypoint " << k << ": " << m->waypoints[k].p_W.transpose() << " against "
        << expected[k].transpose();
  }
  // The earth's curvature is kept: 3 km out, 150 m up is 149.3 m above home's plane.
  EXPECT_LT(m->waypoints[2].p_W.z(), 149.5);
  EXPECT_DOUBLE_EQ(m->waypoints[3].hover_s, 30.0);
  // hoverSpeed 5 m/s is the cruise speed; DO_CHANGE_SPEED 10 m/s after
  // items[1] is capped at the Pelican's 5 m/s, and says so.
  EXPECT_DOUBLE_EQ(m->cruise_speed_mps, 5.0);
  EXPECT_EQ(m->waypoints[1].speed_mps.value_or(-1), 5.0);
  EXPECT_EQ(m->waypoints[2].speed_mps.value_or(-1), 5.0);
  EXPECT_FALSE(m->waypoints.back().speed_mps.has_value());
  EXPECT_TRUE(has_note(*m, "10.00 m/s capped at the vehicle's limit of 5.00 m/s"));
  EXPECT_TRUE(has_note(*m, "the takeoff climbs straight up from home"));
  EXPECT_TRUE(has_note(*m, "does not circle the 50 m loiter radius"));
  EXPECT_TRUE(has_note(*m, "lands on its station's pad"));
  EXPECT_EQ(m->repeat, g::Repeat::kOnce);
}

TEST(QgcPlan, TheOlderCoordinateLayoutConverts) {
  if (!fs::exists(plans_dir())) GTEST_SKIP() << "no ../shared/data/qgc-plans beside the clone";
  json plan = read_json(plans_dir() / "SectionTest.plan");
  json& items = plan["mission"]["items"];
  items.erase(items.begin() + 3);  // DO_MOUNT_CONTROL
  auto m = g::import_plan_text(plan.dump(), "section.plan", pelican());
  ASSERT_TRUE(m.ok()) << m.error().message;
  const g::GeoPoint home{47.633389756176875, -122.09076300000001, 20.0};
  auto at = [&](double lat, double lon) { return enu(home, lat, lon, home.alt_m + 20.0); };
  const std::vector<Vector3d> expected = {
      at(home.lat_deg, home.lon_deg), at(47.63369112, -122.08925023),
      at(47.63345253, -122.08725467), at(47.63261386, -122.08661094)};
  ASSERT_EQ(m->waypoints.size(), expected.size());
  for (size_t k = 0; k < expected.size(); ++k) {
    EXPECT_LT((m->waypoints[k].p_W - expected[k]).norm(), 0.01) << "waypoint " << k;
  }
  EXPECT_TRUE(has_note(*m, "does not end with a return or a landing"));
}

// A small plan of this file's own, in QGroundControl's current layout.
json small_plan() {
  auto wp = [](int id, int command, double lat, double lon, double alt) {
    return json{{"type", "SimpleItem"}, {"command", command},
                {"doJumpId", id},       {"frame", 3},
                {"autoContinue", true}, {"AltitudeMode", 1},
                {"Altitude", alt},      {"params", {0, 0, 0, nullptr, lat, lon, alt}}};
  };
  return json{
      {"fileType", "Plan"},
      {"version", 1},
      {"geoFence", {{"circles", json::array()}, {"polygons", json::array()}, {"version", 2}}},
      {"rallyPoints", {{"points", json::array()}, {"version", 2}}},
      {"mission",
       {{"version", 2},
        {"hoverSpeed", 2},
        {"vehicleType", 2},
        {"plannedHomePosition", {34.2013, -118.1714, 350}},
        {"items",
         {wp(1, 22, 34.2013, -118.1714, 10), wp(2, 16, 34.2014, -118.1714, 10),
          wp(3, 16, 34.2014, -118.1712, 12)}}}}};
}

TEST(QgcPlan, BadPlanInvalidJson) {
  auto m = g::import_plan_text("{\"fileType\": \"Plan\",", "t.plan", pelican());
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().message.rfind("t.plan: not valid JSON: parse error at line 1", 0), 0u)
      << m.error().message;
}

// Found by the `plan` fuzz target (fuzz/regressions/plan/): a number beyond
// a double is not a parse error to the JSON library but out_of_range.
TEST(QgcPlan, BadPlanNumberBeyondADouble) {
  auto m = g::import_plan_text("{\"fileType\": \"Plan\", \"version\": 1e999}", "t.plan", pelican());
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().message, "t.plan: not valid JSON: number overflow parsing '1e999'")
      << m.error().message;
}

TEST(QgcPlan, BadPlanWrongFileType) {
  json p = small_plan();
  p["fileType"] = "GeoFence";
  EXPECT_EQ(import_error(p), "t.plan: fileType: expected \"Plan\", got \"GeoFence\"");
}

TEST(QgcPlan, BadPlanWrongVersion) {
  json p = small_plan();
  p["version"] = 7;
  EXPECT_EQ(import_error(p),
            "t.plan: version: expected 1 (the plan format QGroundControl writes), got 7");
  p = small_plan();
  p["mission"]["version"] = 1;
  EXPECT_EQ(import_error(p),
            "t.plan: mission.version: expected 2 (the mission format QGroundControl writes), "
            "got 1");
}

TEST(QgcPlan, BadPlanMissingMission) {
  json p = small_plan();
  p.erase("mission");
  EXPECT_EQ(import_error(p), "t.plan: expected the key 'mission'");
}

TEST(QgcPlan, BadPlanMissingItems) {
  json p = small_plan();
  p["mission"].erase("items");
  EXPECT_EQ(import_error(p), "t.plan: mission: expected the key 'items'");
}

TEST(QgcPlan, BadPlanNonNumericParams) {
  json p = small_plan();
  p["mission"]["items"][1]["params"][0] = "five";
  EXPECT_EQ(import_error(p),
            "t.plan: mission.items[1].params[0]: expected a number or null, got a string");
}

TEST(QgcPlan, BadPlanLatitudeOutOfRange) {
  json p = small_plan();
  p["mission"]["items"][2]["params"][4] = 91.5;
  EXPECT_NE(import_error(p).find("t.plan: mission.items[2] (doJumpId 3, command 16 "
                                 "NAV_WAYPOINT): latitude 91.5"),
            std::string::npos)
      << import_error(p);
}

TEST(QgcPlan, BadPlanNullCoordinates) {
  json p = small_plan();
  p["mission"]["items"][1]["params"][4] = nullptr;
  p["mission"]["items"][1]["params"][5] = nullptr;
  EXPECT_EQ(import_error(p),
            "t.plan: mission.items[1] (doJumpId 2, command 16 NAV_WAYPOINT): null coordinates; "
            "give the waypoint a latitude and longitude");
}

TEST(QgcPlan, BadPlanJumpsAndTerrainFramesAreRefusedNamingTheItem) {
  json p = small_plan();
  p["mission"]["items"].push_back({{"type", "SimpleItem"},
                                   {"command", 177},
                                   {"doJumpId", 4},
                                   {"frame", 2},
                                   {"params", {2, 3, 0, 0, 0, 0, 0}}});
  EXPECT_NE(import_error(p).find("mission.items[3] (doJumpId 4, command 177 DO_JUMP): aerie "
                                 "flies a mission once or cyclically"),
            std::string::npos)
      << import_error(p);
  p = small_plan();
  p["mission"]["items"][2]["frame"] = 10;
  EXPECT_NE(import_error(p).find("mission.items[2] (doJumpId 3, command 16 NAV_WAYPOINT): its "
                                 "altitude is above the terrain (frame 10)"),
            std::string::npos)
      << import_error(p);
}

TEST(QgcPlan, ASurveyComplexItemConvertsToItsGeneratedItems) {
  auto m = g::load_mission_file(std::string(AERIE_SOURCE_DIR) + "/config/missions/survey-qgc.plan",
                                pelican());
  ASSERT_TRUE(m.ok()) << m.error().message;
  // The takeoff above home, then the survey's 8 transect ends.
  ASSERT_EQ(m->waypoints.size(), 9u);
  EXPECT_LT((m->waypoints[0].p_W - Vector3d(0, 0, 10)).norm(), 1e-9);
  EXPECT_LT((m->waypoints[1].p_W - Vector3d(4, 4, 10)).norm(), 0.01);
  EXPECT_LT((m->waypoints[8].p_W - Vector3d(4, 40, 10)).norm(), 0.01);
  EXPECT_DOUBLE_EQ(m->cruise_speed_mps, 2.0);
}

TEST(QgcPlan, ExportThenImportGivesTheSameMissionWithinAMillimetre) {
  const g::GeoPoint station{34.2013, -118.1714, 350.0};
  g::MissionContext context = pelican();
  context.origin = station;
  std::vector<g::MissionSpec> missions{g::testing::field_survey(), g::testing::tight_zigzag()};
  for (const char* name : {"field-survey", "outdoor-minute", "survey-2min", "survey-5min"}) {
    auto m =
        g::load_mission_file(std::string(AERIE_SOURCE_DIR) + "/config/missions/" + name + ".yaml");
    ASSERT_TRUE(m.ok()) << m.error().message;
    missions.push_back(*m);
  }
  g::MissionSpec cyclic = g::testing::field_survey();
  cyclic.repeat = g::Repeat::kCyclic;
  cyclic.waypoints[3].speed_mps = 1.2;  // the closing segment's speed
  cyclic.yaw_rad = aerie::geometry::deg_to_rad(30.0);
  cyclic.corner_tolerance_m = 0.5;
  missions.push_back(cyclic);
  g::MissionSpec above_home = g::testing::field_survey();  // becomes a takeoff and a hold
  above_home.waypoints[0].p_W = Vector3d(0, 0, 8);
  missions.push_back(above_home);
  for (const g::MissionSpec& m : missions) {
    SCOPED_TRACE(m.name);
    auto back = g::import_plan_text(g::export_plan(m, station), m.name + ".plan", context);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->repeat, m.repeat);
    EXPECT_NEAR(back->cruise_speed_mps, m.cruise_speed_mps, 1e-9);
    EXPECT_NEAR(back->corner_tolerance_m, m.corner_tolerance_m, 1e-9);
    EXPECT_NEAR(back->yaw_rad, m.yaw_rad, 1e-9);
    ASSERT_EQ(back->waypoints.size(), m.waypoints.size());
    for (size_t k = 0; k < m.waypoints.size(); ++k) {
      const g::Waypoint &a = m.waypoints[k], &b = back->waypoints[k];
      EXPECT_LT((a.p_W - b.p_W).norm(), 1e-3) << "waypoint " << k;
      EXPECT_NEAR(a.hover_s, b.hover_s, 1e-9) << "waypoint " << k;
      const bool last = k + 1 == m.waypoints.size() && m.repeat == g::Repeat::kOnce;
      if (!last) {
        EXPECT_NEAR(a.speed_mps.value_or(m.cruise_speed_mps),
                    b.speed_mps.value_or(back->cruise_speed_mps), 1e-9)
            << "waypoint " << k;
      }
    }
  }
}

TEST(QgcPlan, GeodeticWaypointsInYamlNeedTheOrigin) {
  const std::string yaml =
      "name: g\ncruise_speed_mps: 2\nrepeat: once\nwaypoints:\n"
      "  - {p: [0, 0, 10]}\n  - {geo: [34.2014, -118.1713, 12]}\n";
  auto none = g::load_mission_text(yaml, "g.yaml");
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("g.yaml:6: waypoints[1].geo: a geodetic waypoint needs the "
                                      "station origin"),
            std::string::npos)
      << none.error().message;
  g::MissionContext c;
  c.origin = g::GeoPoint{34.2013, -118.1714, 350.0};
  auto m = g::load_mission_text(yaml, "g.yaml", c);
  ASSERT_TRUE(m.ok()) << m.error().message;
  const Vector3d expected = enu(*c.origin, 34.2014, -118.1713, 362.0);
  EXPECT_LT((m->waypoints[1].p_W - expected).norm(), 0.01);
  auto both = g::load_mission_text(
      "name: g\ncruise_speed_mps: 2\nrepeat: once\nwaypoints:\n"
      "  - {p: [0, 0, 10]}\n  - {p: [1, 1, 1], geo: [34.2014, -118.1713, 12]}\n",
      "g.yaml", c);
  ASSERT_FALSE(both.ok());
  EXPECT_NE(both.error().message.find("give the waypoint either p or geo, not both"),
            std::string::npos);
  auto far = g::load_mission_text(
      "name: g\ncruise_speed_mps: 2\nrepeat: once\nwaypoints:\n"
      "  - {p: [0, 0, 10]}\n  - {geo: [35.2014, -118.1713, 12]}\n",
      "g.yaml", c);
  ASSERT_FALSE(far.ok());
  EXPECT_NE(far.error().message.find("km from the station origin"), std::string::npos);
}

}  // namespace
