// export_plan (qgc_plan.hpp): a mission as a QGroundControl plan, in the
// layout QGroundControl writes (plan version 1, mission version 2, items with
// seven params and the position in params 5-7).
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "aerie/geometry/rotation.hpp"
#include "aerie/guidance/qgc_plan.hpp"
#include "qgc_plan_commands.hpp"

namespace aerie::guidance {
namespace {

using detail::PlanCommand;
using nlohmann::json;

constexpr int kFrameMission = 2, kFrameGlobalRelativeAlt = 3;  // MAV_FRAME
constexpr int kAltitudeModeRelative = 1;                       // QGroundControl's
constexpr int kMavTypeQuadrotor = 2, kAutopilotGeneric = 0;
constexpr int kSpeedTypeGround = 1;

class PlanWriter {
 public:
  PlanWriter(const MissionSpec& m, const GeoPoint& home) : m_(m), frame_(home) {
    // The heading, as the waypoints' yaw param: compass degrees, or null.
    if (m.yaw_rad != 0.0) yaw_ = 90.0 - geometry::rad_to_deg(m.yaw_rad);
  }

  json items() {
    const auto& w = m_.waypoints;
    const bool cyclic = m_.repeat == Repeat::kCyclic;
    double speed = m_.cruise_speed_mps;
    int first = 0;
    for (size_t k = 0; k < w.size(); ++k) {
      const bool above_home = k == 0 && !cyclic && w[k].p_W.head<2>().norm() < 1e-6;
      if (above_home) {
        position_item(PlanCommand::kNavTakeoff, w[k].p_W, 0.0);
        if (w[k].hover_s > 0.0) position_item(PlanCommand::kNavWaypoint, w[k].p_W, w[k].hover_s);
      } else {
        position_item(PlanCommand::kNavWaypoint, w[k].p_W, w[k].hover_s);
      }
      if (k == 0) first = next_id_ - 1;
      const bool last = k + 1 == w.size();
      if (last && !cyclic) break;
      const double leaving = w[k].speed_mps.value_or(m_.cruise_speed_mps);
      // A cyclic lap comes back to waypoint 0 at the last segment's speed.
      const bool lap_start = cyclic && k == 0;
      if (leaving != speed || lap_start) {
        item(PlanCommand::kDoChangeSpeed, kFrameMission,
             {kSpeedTypeGround, leaving, -1.0, 0.0, 0.0, 0.0, 0.0});
        speed = leaving;
      }
    }
    if (cyclic) {
      item(PlanCommand::kDoJump, kFrameMission, {double(first), -1.0, 0.0, 0.0, 0.0, 0.0, 0.0});
    } else {
      item(PlanCommand::kNavReturnToLaunch, kFrameMission, {0, 0, 0, 0, 0, 0, 0});
    }
    return items_;
  }

 private:
  void position_item(PlanCommand command, const Eigen::Vector3d& p_W, double hold_s) {
    const GeoPoint g = frame_.to_geo(p_W);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const bool takeoff = command == PlanCommand::kNavTakeoff;
    json& it = item(command, kFrameGlobalRelativeAlt,
                    {takeoff ? 0.0 : hold_s, takeoff ? 0.0 : m_.corner_tolerance_m, 0.0,
                     yaw_.value_or(nan), g.lat_deg, g.lon_deg, g.alt_m});
    it["AltitudeMode"] = kAltitudeModeRelative;
    it["Altitude"] = g.alt_m;
    it["AMSLAltAboveTerrain"] = nullptr;
  }

  json& item(PlanCommand command, int frame, std::initializer_list<double> params) {
    json p = json::array();
    for (double v : params) p.push_back(std::isfinite(v) ? json(v) : json(nullptr));
    items_.push_back({{"type", "SimpleItem"},
                      {"autoContinue", true},
                      {"command", static_cast<int>(command)},
                      {"doJumpId", next_id_++},
                      {"frame", frame},
                      {"params", p}});
    return items_.back();
  }

  const MissionSpec& m_;
  HomeFrame frame_;
  std::optional<double> yaw_;
  json items_ = json::array();
  int next_id_ = 1;
};

// The fence as a version 2 geoFence.
json fence_json(const Geofence& fence, const GeoPoint& home) {
  const HomeFrame frame(home);
  auto point = [&](const Eigen::Vector2d& p) {
    const GeoPoint g = frame.to_geo(Eigen::Vector3d(p.x(), p.y(), 0.0));
    return json::array({g.lat_deg, g.lon_deg});
  };
  json polygons = json::array(), circles = json::array();
  for (const FencePolygon& poly : fence.polygons) {
    json points = json::array();
    for (const auto& v : poly.vertices_W) points.push_back(point(v));
    polygons.push_back({{"inclusion", poly.inclusion}, {"polygon", points}, {"version", 1}});
  }
  for (const FenceCircle& c : fence.circles) {
    circles.push_back({{"inclusion", c.inclusion},
                       {"circle", {{"center", point(c.center_W)}, {"radius", c.radius_m}}},
                       {"version", 1}});
  }
  return {{"circles", circles}, {"polygons", polygons}, {"version", 2}};
}

}  // namespace

std::string export_plan(const MissionSpec& mission, const GeoPoint& home) {
  PlanWriter writer(mission, home);
  const json plan = {{"fileType", "Plan"},
                     {"version", 1},
                     {"groundStation", "aerie"},
                     {"geoFence", fence_json(mission.geofence, home)},
                     {"rallyPoints", {{"points", json::array()}, {"version", 2}}},
                     {"mission",
                      {{"version", 2},
                       {"firmwareType", kAutopilotGeneric},
                       {"vehicleType", kMavTypeQuadrotor},
                       {"globalPlanAltitudeMode", kAltitudeModeRelative},
                       {"cruiseSpeed", mission.cruise_speed_mps},
                       {"hoverSpeed", mission.cruise_speed_mps},
                       {"plannedHomePosition", {home.lat_deg, home.lon_deg, home.alt_m}},
                       {"items", writer.items()}}}};
  return plan.dump(4) + "\n";
}

}  // namespace aerie::guidance
