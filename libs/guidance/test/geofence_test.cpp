// The geofence (geofence.hpp), and how mission files and QGroundControl
// plans carry it.
#include "aerie/guidance/geofence.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "aerie/guidance/mission_file.hpp"
#include "aerie/guidance/qgc_plan.hpp"
#include "guidance_test_support.hpp"

namespace g = aerie::guidance;
using Eigen::Vector2d;
using nlohmann::json;

namespace {

g::Geofence square_with_hole() {
  g::Geofence f;
  f.polygons.push_back({true, {{-5, -5}, {25, -5}, {25, 25}, {-5, 25}}});
  f.circles.push_back({false, {10, 10}, 3.0});
  return f;
}

TEST(Geofence, InsideAnInclusionAndOutsideEveryExclusion) {
  const g::Geofence f = square_with_hole();
  EXPECT_TRUE(f.contains({0, 0}));
  EXPECT_TRUE(f.contains({24.9, 24.9}));
  EXPECT_FALSE(f.contains({25.1, 0}));
  EXPECT_FALSE(f.contains({0, -5.1}));
  EXPECT_FALSE(f.contains({10, 12}));  // in the exclusion circle
  EXPECT_TRUE(f.contains({10, 13.1}));
  EXPECT_TRUE(g::Geofence{}.contains({1e4, 1e4}));  // no fence: anywhere
}

TEST(Geofence, ConcavePolygonsAndTheUnionOfInclusions) {
  g::Geofence f;
  // An L: the notch (15, 15) is outside.
  f.polygons.push_back({true, {{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}}});
  EXPECT_TRUE(f.contains({5, 15}));
  EXPECT_TRUE(f.contains({15, 5}));
  EXPECT_FALSE(f.contains({15, 15}));
  // A second inclusion adds to the first.
  f.circles.push_back({true, {15, 15}, 2.0});
  EXPECT_TRUE(f.contains({15, 15}));
  EXPECT_FALSE(f.contains({30, 30}));
}

TEST(Geofence, TheFirstExitOfATrajectory) {
  g::MissionSpec m = g::testing::field_survey();  // the square 0..20 m
  auto t = g::build_mission_trajectory(m, g::testing::pelican_limits(), g::testing::planner());
  ASSERT_TRUE(t.ok());
  EXPECT_FALSE(g::first_exit(square_with_hole(), *t, 0.05));
  g::Geofence tight;
  tight.polygons.push_back({true, {{-1, -1}, {15, -1}, {15, 25}, {-1, 25}}});
  const auto exit = g::first_exit(tight, *t, 0.05);
  ASSERT_TRUE(exit);
  EXPECT_NEAR(t->sample(*exit).p_WB.x(), 15.0, 0.2);
}

TEST(Geofence, MissionYamlCarriesItAndWritesItBack) {
  const std::string yaml =
      "name: f\ncruise_speed_mps: 2\nrepeat: once\nwaypoints:\n"
      "  - {p: [0, 0, 10]}\n  - {p: [20, 0, 10]}\n"
      "geofence:\n"
      "  polygons:\n    - {inclusion: true, vertices: [[-5, -5], [25, -5], [25, 25], [-5, 25]]}\n"
      "  circles:\n    - {inclusion: false, center: [10, 10], radius_m: 3}\n";
  auto m = g::load_mission_text(yaml, "f.yaml");
  ASSERT_TRUE(m.ok()) << m.error().message;
  ASSERT_EQ(m->geofence.polygons.size(), 1u);
  ASSERT_EQ(m->geofence.circles.size(), 1u);
  EXPECT_FALSE(m->geofence.circles[0].inclusion);
  auto back = g::load_mission_text(g::to_yaml(*m), "back.yaml");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->geofence.polygons[0].vertices_W, m->geofence.polygons[0].vertices_W);
  EXPECT_EQ(back->geofence.circles[0].radius_m, 3.0);
  // A polygon needs 3 vertices; an unknown key is refused.
  auto two = g::load_mission_text(
      "name: f\ncruise_speed_mps: 2\nrepeat: once\nwaypoints:\n  - {p: [0, 0, 10]}\n"
      "  - {p: [20, 0, 10]}\ngeofence:\n  polygons:\n    - {inclusion: true, vertices: [[0, 0], "
      "[1, 1]]}\n",
      "f.yaml");
  ASSERT_FALSE(two.ok());
  EXPECT_NE(two.error().message.find("f.yaml:9: geofence.polygons[0].vertices"), std::string::npos)
      << two.error().message;
}

TEST(Geofence, PlansKeepTheirFencesBothWays) {
  const g::GeoPoint station{34.2013, -118.1714, 350.0};
  g::MissionContext c;
  c.origin = station;
  g::MissionSpec m = g::testing::field_survey();
  m.geofence = square_with_hole();
  const json plan = json::parse(g::export_plan(m, station));
  EXPECT_EQ(plan["geoFence"]["version"], 2);
  EXPECT_EQ(plan["geoFence"]["polygons"][0]["inclusion"], true);
  EXPECT_EQ(plan["geoFence"]["circles"][0]["inclusion"], false);
  auto back = g::import_plan_text(plan.dump(), "fenced.plan", c);
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_EQ(back->geofence.polygons.size(), 1u);
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_LT(
        (back->geofence.polygons[0].vertices_W[k] - m.geofence.polygons[0].vertices_W[k]).norm(),
        1e-3);
  }
  EXPECT_LT((back->geofence.circles[0].center_W - Vector2d(10, 10)).norm(), 1e-3);
  EXPECT_DOUBLE_EQ(back->geofence.circles[0].radius_m, 3.0);
  // QGroundControl's version 1 fence: one inclusion polygon.
  json v1 = plan;
  v1["geoFence"] = {{"version", 1}, {"polygon", plan["geoFence"]["polygons"][0]["polygon"]}};
  auto old = g::import_plan_text(v1.dump(), "v1.plan", c);
  ASSERT_TRUE(old.ok()) << old.error().message;
  EXPECT_EQ(old->geofence.polygons.size(), 1u);
  EXPECT_TRUE(old->geofence.circles.empty());
  // A malformed fence is refused, naming where.
  json bad = plan;
  bad["geoFence"]["circles"][0]["circle"]["radius"] = -1;
  auto refused = g::import_plan_text(bad.dump(), "bad.plan", c);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message,
            "bad.plan: geoFence.circles[0].circle.radius: expected a radius in (0, 20000] m");
}

}  // namespace
