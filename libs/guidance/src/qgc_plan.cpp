#include "aerie/guidance/qgc_plan.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "aerie/geometry/rotation.hpp"
#include "qgc_plan_commands.hpp"

namespace aerie::guidance {
namespace {

using detail::PlanCommand;
using nlohmann::json;

// A refusal, already one sentence without the file name.
struct Refusal {
  std::string message;
};
[[noreturn]] void refuse(std::string message) {
  throw Refusal{std::move(message)};
}

// QGroundControl's AltitudeMode values that follow the terrain.
constexpr int kAltitudeModeCalcAboveTerrain = 3, kAltitudeModeTerrainFrame = 4;
// MAV_FRAME values (common.xml) of the items' coordinates.
constexpr int kFrameGlobal = 0, kFrameGlobalRelativeAlt = 3, kFrameGlobalInt = 5,
              kFrameGlobalRelativeAltInt = 6, kFrameGlobalTerrainAlt = 10,
              kFrameGlobalTerrainAltInt = 11;
// A takeoff or landing position this far from home is noted as not used [m].
constexpr double kNotedOffsetM = 1.0;
// corner_tolerance_m when no waypoint gives an acceptance radius, and its
// largest value (as in a YAML mission) [m].
constexpr double kDefaultToleranceM = 1.0, kMaxToleranceM = 100.0;
// Bounds of a geofence: its zones, the points of a polygon, its reach [m].
constexpr size_t kMaxFenceZones = 100, kMaxFencePoints = 1000;
constexpr double kMaxFenceExtentM = 20000.0;
// Two items closer than this are one place: their holds add up [m].
constexpr double kSamePlaceM = 1e-3;

std::string describe(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "a list";
  return "an object";
}

const json& member(const json& object, const char* key, const std::string& where) {
  if (!object.is_object()) refuse(where + ": expected an object, got " + describe(object));
  const auto it = object.find(key);
  if (it == object.end()) {
    refuse((where.empty() ? "" : where + ": ") + "expected the key '" + key + "'");
  }
  return *it;
}

double number(const json& v, const std::string& where, const char* what) {
  if (!v.is_number() || !std::isfinite(v.get<double>())) {
    refuse(where + ": expected " + what + ", got " + describe(v));
  }
  return v.get<double>();
}

int integer(const json& v, const std::string& where, const char* what) {
  const double x = number(v, where, what);
  if (x != std::floor(x) || std::abs(x) > 1e6) refuse(where + ": expected " + what);
  return static_cast<int>(x);
}

// A parameter: a number, or NaN for null (QGroundControl writes NaN as null).
double param(const json& params, size_t k, const std::string& where) {
  const json& v = params.at(k);
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  return number(v, where + ".params[" + std::to_string(k) + "]", "a number or null");
}

class PlanReader {
 public:
  explicit PlanReader(const MissionContext& context) : context_(context) {}

  MissionSpec read(const json& root, const std::string& source_name) {
    read_header(root);
    const json& mission = member(root, "mission", "");
    read_home(mission);
    const json& items = member(mission, "items", "mission");
    if (!items.is_array()) refuse("mission.items: expected a list, got " + describe(items));
    for (size_t i = 0; i < items.size(); ++i) read_item(items[i], "mission.items", i);
    read_extras(root);
    return finish(source_name);
  }

 private:
  void read_header(const json& root) {
    if (!root.is_object()) refuse("expected a plan object, got " + describe(root));
    const json& type = member(root, "fileType", "");
    if (type != "Plan") refuse("fileType: expected \"Plan\", got " + type.dump());
    const int version = integer(member(root, "version", ""), "version", "a version number");
    if (version != 1) {
      refuse("version: expected 1 (the plan format QGroundControl writes), got " +
             std::to_string(version));
    }
  }

  void read_home(const json& mission) {
    const int version =
        integer(member(mission, "version", "mission"), "mission.version", "a version number");
    if (version != 2) {
      refuse("mission.version: expected 2 (the mission format QGroundControl writes), got " +
             std::to_string(version));
    }
    if (mission.contains("vehicleType")) {
      // MAV_TYPE: quadrotor, coaxial, helicopter, hexarotor, octorotor, tricopter.
      const int type = integer(mission["vehicleType"], "mission.vehicleType", "a MAV_TYPE");
      if (type != 2 && type != 3 && type != 4 && type != 13 && type != 14 && type != 15) {
        refuse("mission.vehicleType: the plan is for MAV_TYPE " + std::to_string(type) +
               ", not a multirotor; plan it for a multirotor");
      }
    }
    const json& home = member(mission, "plannedHomePosition", "mission");
    if (!home.is_array() || home.size() != 3) {
      refuse("mission.plannedHomePosition: expected [latitude, longitude, altitude]");
    }
    const GeoPoint planned{number(home[0], "mission.plannedHomePosition[0]", "a latitude"),
                           number(home[1], "mission.plannedHomePosition[1]", "a longitude"),
                           number(home[2], "mission.plannedHomePosition[2]", "an altitude")};
    check_lat_lon(planned.lat_deg, planned.lon_deg, "mission.plannedHomePosition");
    home_amsl_m_ = planned.alt_m;
    if (context_.origin) {
      frame_.emplace(*context_.origin);
    } else {
      frame_.emplace(GeoPoint{planned.lat_deg, planned.lon_deg, planned.alt_m});
      char note[160];
      std::snprintf(note, sizeof note,
                    "converted around the plan's planned home (%.7f, %.7f): no station origin "
                    "was given",
                    planned.lat_deg, planned.lon_deg);
      notes_.push_back(note);
    }
    const double hover = number(member(mission, "hoverSpeed", "mission"), "mission.hoverSpeed",
                                "the hover speed in m/s");
    if (!(hover >= kMinSpeedMps)) refuse("mission.hoverSpeed: expected at least 0.1 m/s");
    spec_.cruise_speed_mps = capped(hover, "mission.hoverSpeed");
  }

  static void check_lat_lon(double lat, double lon, const std::string& where) {
    if (!(std::abs(lat) <= 90.0)) {
      refuse(where + ": latitude " + std::to_string(lat) + " is outside [-90, 90] degrees");
    }
    if (!(std::abs(lon) <= 180.0)) {
      refuse(where + ": longitude " + std::to_string(lon) + " is outside [-180, 180] degrees");
    }
  }

  // A speed capped at the vehicle's limit, with a note when it is.
  double capped(double speed, const std::string& where) {
    const double limit = std::min(context_.max_speed_mps, kMaxSpeedMps);
    if (speed <= limit) return speed;
    char note[160];
    std::snprintf(note, sizeof note, "%s: %.2f m/s capped at the vehicle's limit of %.2f m/s",
                  where.c_str(), speed, limit);
    notes_.push_back(note);
    return limit;
  }

  void read_item(const json& item, const std::string& list, size_t i) {
    const std::string where = list + "[" + std::to_string(i) + "]";
    const json& type = member(item, "type", where);
    if (type == "SimpleItem") return read_simple(item, where);
    if (type != "ComplexItem") {
      refuse(where + ".type: expected \"SimpleItem\" or \"ComplexItem\", got " + type.dump());
    }
    const json& kind = member(item, "complexItemType", where);
    if (kind != "survey" && kind != "CorridorScan") {
      refuse(where + ": a " + kind.dump() +
             " complex item is not converted (surveys and corridor scans are): generate its "
             "waypoints as simple items");
    }
    const std::string inner = where + ".TransectStyleComplexItem";
    const json& items = member(member(item, "TransectStyleComplexItem", where), "Items", inner);
    if (!items.is_array()) refuse(inner + ".Items: expected a list, got " + describe(items));
    for (size_t j = 0; j < items.size(); ++j) read_item(items[j], inner + ".Items", j);
  }

  void read_simple(const json& item, const std::string& where) {
    if (++items_ > kMaxWaypoints) {
      refuse(where + ": a plan may hold at most " + std::to_string(kMaxWaypoints) + " items");
    }
    const int command =
        integer(member(item, "command", where), where + ".command", "a MAVLink command number");
    std::string label = where;
    if (item.contains("doJumpId")) {
      label += " (doJumpId " +
               std::to_string(integer(item["doJumpId"], where + ".doJumpId", "an item number")) +
               ",";
    } else {
      label += " (";
    }
    const char* name = detail::command_name(command);
    label += " command " + std::to_string(command) + (*name ? std::string(" ") + name : "") + ")";
    if (ended_) {
      refuse(label +
             ": comes after the mission's return or landing; aerie ends every mission with its "
             "own return and precision landing, so remove the items after it");
    }
    const json& params = member(item, "params", where);
    const bool old_layout = item.contains("coordinate");
    if (!params.is_array() || params.size() != (old_layout ? 4u : 7u)) {
      refuse(where + ".params: expected a list of " + (old_layout ? "4" : "7") + " parameters");
    }
    switch (static_cast<PlanCommand>(command)) {
      case PlanCommand::kNavWaypoint:
        return waypoint(item, params, where, label);
      case PlanCommand::kNavLoiterTime:
        return loiter(item, params, where, label);
      case PlanCommand::kNavTakeoff:
        return takeoff(item, params, where, label);
      case PlanCommand::kDoChangeSpeed:
        return change_speed(params, where, label);
      case PlanCommand::kNavReturnToLaunch:
        ended_ = true;
        return;
      case PlanCommand::kNavLand:
        return land(item, where, label);
      case PlanCommand::kDoJump:
        return jump(params, where, label);
    }
    refuse(label + ": " + detail::refusal(command));
  }

  // The item's position in ENU metres from home.
  // `horizontal_optional`: a null latitude and longitude stand for home's.
  Eigen::Vector3d position(const json& item, const std::string& where, const std::string& label,
                           bool horizontal_optional = false) {
    if (item.contains("AltitudeMode")) {
      const int mode = integer(item["AltitudeMode"], where + ".AltitudeMode", "an altitude mode");
      if (mode == kAltitudeModeCalcAboveTerrain || mode == kAltitudeModeTerrainFrame) {
        refuse(label + ": its altitude follows the terrain (AltitudeMode " + std::to_string(mode) +
               "); aerie flies heights above home: set the altitude mode to relative");
      }
    }
    const bool old_layout = item.contains("coordinate");
    const json& c = old_layout ? item["coordinate"] : member(item, "params", where);
    if (!c.is_array() || (old_layout && c.size() != 3)) {
      refuse(where + ".coordinate: expected [latitude, longitude, altitude]");
    }
    const size_t at = old_layout ? 0 : 4;
    const std::string key = old_layout ? where + ".coordinate" : where + ".params";
    const bool no_horizontal = c[at].is_null() && c[at + 1].is_null() && horizontal_optional;
    if (!no_horizontal && (c[at].is_null() || c[at + 1].is_null())) {
      refuse(label + ": null coordinates; give the waypoint a latitude and longitude");
    }
    if (c[at + 2].is_null()) {
      refuse(label +
             ": no altitude (null), as for a terrain-following waypoint; give an "
             "altitude relative to home");
    }
    const GeoPoint& home = frame_->home();
    const double lat = no_horizontal
                           ? home.lat_deg
                           : number(c[at], key + "[" + std::to_string(at) + "]", "a latitude");
    const double lon =
        no_horizontal ? home.lon_deg
                      : number(c[at + 1], key + "[" + std::to_string(at + 1) + "]", "a longitude");
    const double alt = number(c[at + 2], key + "[" + std::to_string(at + 2) + "]", "an altitude");
    check_lat_lon(lat, lon, label);
    const int frame = integer(member(item, "frame", where), where + ".frame", "a MAV_FRAME");
    double above_home = alt;
    if (frame == kFrameGlobal || frame == kFrameGlobalInt) {
      above_home = alt - home_amsl_m_;  // above mean sea level: less home's altitude
    } else if (frame == kFrameGlobalTerrainAlt || frame == kFrameGlobalTerrainAltInt) {
      refuse(label + ": its altitude is above the terrain (frame " + std::to_string(frame) +
             "); aerie flies heights above home: use frame 3 (relative altitude)");
    } else if (frame != kFrameGlobalRelativeAlt && frame != kFrameGlobalRelativeAltInt) {
      refuse(label + ": frame " + std::to_string(frame) +
             " is not a global frame; use frame 3 (relative altitude) or 0 (above sea level)");
    }
    const Eigen::Vector3d p = frame_->to_enu({lat, lon, above_home});
    if (!(p.cwiseAbs().maxCoeff() <= kMaxExtentM)) {
      char why[200];
      std::snprintf(why, sizeof why,
                    ": the position is %.1f km from the station origin; a mission stays within "
                    "10 km of home",
                    p.norm() / 1000.0);
      refuse(label + why);
    }
    return p;
  }

  void add(const Eigen::Vector3d& p, double hold_s, const std::string& label) {
    if (!(hold_s >= 0.0 && hold_s <= kMaxHoverS)) {
      refuse(label + ": hold time expected in [0, 3600] s");
    }
    if (!spec_.waypoints.empty() && (spec_.waypoints.back().p_W - p).norm() < kSamePlaceM) {
      spec_.waypoints.back().hover_s =
          std::min(kMaxHoverS, spec_.waypoints.back().hover_s + hold_s);
      return;  // the same place again: one stop, the holds added
    }
    Waypoint w;
    w.p_W = p;
    w.hover_s = hold_s;
    w.speed_mps = speed_;
    spec_.waypoints.push_back(w);
    labels_.push_back(label);
    if (first_jump_id_ < 0) first_jump_id_ = jump_id_of_last_;
  }

  // NAV_WAYPOINT: param 1 hold [s], 2 acceptance radius [m], 3 pass radius
  // [m], 4 yaw [deg].
  void waypoint(const json& item, const json& params, const std::string& where,
                const std::string& label) {
    remember_jump_id(item, where);
    const double hold = param(params, 0, where);
    const double accept = param(params, 1, where);
    const double pass = param(params, 2, where);
    const double yaw = param(params, 3, where);
    if (std::isfinite(pass) && pass != 0.0) {
      refuse(label +
             ": a pass radius (param 3) orbits the waypoint, which aerie does not; set it "
             "to 0");
    }
    if (std::isfinite(accept) && accept > 0.0) {
      if (!(accept <= kMaxToleranceM)) refuse(label + ": acceptance radius (param 2) over 100 m");
      tolerance_ = std::min(tolerance_.value_or(accept), accept);
    }
    heading(yaw, label);
    add(position(item, where, label), std::isfinite(hold) ? hold : 0.0, label);
  }

  // NAV_LOITER_TIME: param 1 time [s], 3 radius [m].
  void loiter(const json& item, const json& params, const std::string& where,
              const std::string& label) {
    remember_jump_id(item, where);
    const double time = param(params, 0, where);
    const double radius = param(params, 2, where);
    if (!std::isfinite(time)) refuse(label + ": expected the loiter time in param 1");
    if (std::isfinite(radius) && radius != 0.0) {
      notes_.push_back(label + ": hovers on the point; a multirotor does not circle the " +
                       std::to_string(static_cast<int>(radius)) + " m loiter radius");
    }
    add(position(item, where, label), time, label);
  }

  // NAV_TAKEOFF: aerie's takeoff autopilot climbs straight up from the pad,
  // as ArduPilot and PX4 multirotors do; the mission starts above home.
  void takeoff(const json& item, const json& params, const std::string& where,
               const std::string& label) {
    remember_jump_id(item, where);
    if (!spec_.waypoints.empty()) {
      refuse(label + ": a takeoff after the first waypoint; aerie takes off once, from its pad");
    }
    heading(param(params, 3, where), label);
    const Eigen::Vector3d p = position(item, where, label, true);
    note_not_flown_to(label, p, "the takeoff climbs straight up from home");
    add(Eigen::Vector3d(0.0, 0.0, p.z()), 0.0, label);
  }

  // DO_CHANGE_SPEED: param 1 speed type, 2 speed [m/s] (-1: no change).
  void change_speed(const json& params, const std::string& where, const std::string& label) {
    const double type = param(params, 0, where);
    const double speed = param(params, 1, where);
    if (type == 2.0 || type == 3.0) {
      refuse(label +
             ": a climb or descent speed; aerie climbs and descends at the segment's "
             "speed: change the ground speed (speed type 1) instead");
    }
    if (std::isfinite(type) && type != 0.0 && type != 1.0) {
      refuse(label + ": speed type (param 1) expected 0 (airspeed) or 1 (ground speed)");
    }
    if (speed == -1.0) return;  // "no change"
    if (!(speed >= kMinSpeedMps)) {
      refuse(label + ": speed (param 2) expected at least 0.1 m/s, or -1 for no change");
    }
    speed_ = capped(speed, label);
    // It takes effect at once: from the last waypoint reached.
    if (!spec_.waypoints.empty()) spec_.waypoints.back().speed_mps = speed_;
  }

  void land(const json& item, const std::string& where, const std::string& label) {
    note_not_flown_to(label, position(item, where, label),
                      "aerie returns and lands on its station's pad");
    ended_ = true;
  }

  // Notes what aerie does instead when an item's position `p_W` is not
  // above home (takeoff, landing).
  void note_not_flown_to(const std::string& label, const Eigen::Vector3d& p_W,
                         const char* instead) {
    const double away_m = p_W.head<2>().norm();
    if (away_m <= kNotedOffsetM) return;
    char away[64];
    std::snprintf(away, sizeof away, ", not at the item's position (%.1f m away)", away_m);
    notes_.push_back(label + ": " + instead + away);
  }

  // DO_JUMP: param 1 target doJumpId, 2 repeat count; only "back to the
  // first waypoint, forever" (-1) is a cyclic mission.
  void jump(const json& params, const std::string& where, const std::string& label) {
    const double target = param(params, 0, where);
    const double repeat = param(params, 1, where);
    if (target != static_cast<double>(first_jump_id_) || repeat != -1.0) {
      refuse(label + ": " + detail::refusal(static_cast<int>(PlanCommand::kDoJump)));
    }
    cyclic_ = true;
    ended_ = true;
  }

  void remember_jump_id(const json& item, const std::string& where) {
    jump_id_of_last_ = item.contains("doJumpId")
                           ? integer(item["doJumpId"], where + ".doJumpId", "an item number")
                           : -1;
  }

  // The heading param (compass degrees, clockwise from north; null: none).
  void heading(double yaw_deg, const std::string& label) {
    if (!std::isfinite(yaw_deg)) return;
    if (heading_deg_ && std::abs(*heading_deg_ - yaw_deg) > 1e-6) {
      refuse(label + ": a heading of " + std::to_string(yaw_deg) + " deg where an earlier item " +
             "asked for " + std::to_string(*heading_deg_) +
             " deg; aerie holds one heading for a whole mission");
    }
    heading_deg_ = yaw_deg;
  }

  // A fence point [lat, lon] to ENU metres from home.
  Eigen::Vector2d fence_point(const json& v, const std::string& where) {
    if (!v.is_array() || v.size() < 2) refuse(where + ": expected [latitude, longitude]");
    const double lat = number(v[0], where + "[0]", "a latitude");
    const double lon = number(v[1], where + "[1]", "a longitude");
    check_lat_lon(lat, lon, where);
    const Eigen::Vector3d p = frame_->to_enu({lat, lon, 0.0});
    if (!(p.head<2>().cwiseAbs().maxCoeff() <= kMaxFenceExtentM)) {
      refuse(where + ": the fence point is farther than 20 km from the station origin");
    }
    return p.head<2>();
  }

  FencePolygon fence_polygon(const json& points, bool inclusion, const std::string& where) {
    if (!points.is_array() || points.size() < 3 || points.size() > kMaxFencePoints) {
      refuse(where + ": expected a list of 3 to " + std::to_string(kMaxFencePoints) +
             " [latitude, longitude] points");
    }
    FencePolygon poly;
    poly.inclusion = inclusion;
    for (size_t i = 0; i < points.size(); ++i) {
      poly.vertices_W.push_back(fence_point(points[i], where + "[" + std::to_string(i) + "]"));
    }
    return poly;
  }

  // geoFence: version 2 (polygons and circles, each inclusion or exclusion)
  // or version 1 (one inclusion polygon).
  void read_fence(const json& fence) {
    const int version =
        integer(member(fence, "version", "geoFence"), "geoFence.version", "a version number");
    Geofence& g = spec_.geofence;
    if (version == 1) {
      if (fence.contains("polygon") && !fence["polygon"].empty()) {
        g.polygons.push_back(fence_polygon(fence["polygon"], true, "geoFence.polygon"));
      }
      return;
    }
    if (version != 2) refuse("geoFence.version: expected 1 or 2, got " + std::to_string(version));
    const json empty = json::array();
    const json& polygons = fence.contains("polygons") ? fence["polygons"] : empty;
    const json& circles = fence.contains("circles") ? fence["circles"] : empty;
    if (!polygons.is_array()) refuse("geoFence.polygons: expected a list");
    if (!circles.is_array()) refuse("geoFence.circles: expected a list");
    if (polygons.size() + circles.size() > kMaxFenceZones) {
      refuse("geoFence: expected at most " + std::to_string(kMaxFenceZones) + " zones");
    }
    for (size_t i = 0; i < polygons.size(); ++i) {
      const std::string where = "geoFence.polygons[" + std::to_string(i) + "]";
      const json& inclusion = member(polygons[i], "inclusion", where);
      if (!inclusion.is_boolean()) refuse(where + ".inclusion: expected true or false");
      g.polygons.push_back(fence_polygon(member(polygons[i], "polygon", where),
                                         inclusion.get<bool>(), where + ".polygon"));
    }
    for (size_t i = 0; i < circles.size(); ++i) {
      const std::string where = "geoFence.circles[" + std::to_string(i) + "]";
      const json& inclusion = member(circles[i], "inclusion", where);
      if (!inclusion.is_boolean()) refuse(where + ".inclusion: expected true or false");
      const json& circle = member(circles[i], "circle", where);
      FenceCircle c;
      c.inclusion = inclusion.get<bool>();
      c.center_W =
          fence_point(member(circle, "center", where + ".circle"), where + ".circle.center");
      c.radius_m = number(member(circle, "radius", where + ".circle"), where + ".circle.radius",
                          "a radius in metres");
      if (!(c.radius_m > 0.0 && c.radius_m <= kMaxFenceExtentM)) {
        refuse(where + ".circle.radius: expected a radius in (0, 20000] m");
      }
      g.circles.push_back(c);
    }
  }

  void read_extras(const json& root) {
    if (root.contains("geoFence")) read_fence(root["geoFence"]);
    if (root.contains("rallyPoints")) {
      const json& rally = root["rallyPoints"];
      if (rally.is_object() && rally.contains("points") && rally["points"].is_array() &&
          !rally["points"].empty()) {
        notes_.push_back("rallyPoints: not used; aerie always returns to its station");
      }
    }
  }

  MissionSpec finish(const std::string& source_name) {
    if (!ended_) {
      notes_.push_back(
          "the plan does not end with a return or a landing: aerie returns to its station and "
          "lands after the last waypoint, as after every mission");
    }
    spec_.name = std::filesystem::path(source_name).stem().string();
    spec_.source = source_name;
    spec_.repeat = cyclic_ ? Repeat::kCyclic : Repeat::kOnce;
    spec_.corner_tolerance_m = tolerance_.value_or(kDefaultToleranceM);
    if (heading_deg_) spec_.yaw_rad = geometry::deg_to_rad(90.0 - *heading_deg_);
    if (!cyclic_ && !spec_.waypoints.empty()) spec_.waypoints.back().speed_mps.reset();
    if (auto problem = find_problem(spec_)) {
      const std::string at = problem->waypoint >= 0
                                 ? labels_[static_cast<size_t>(problem->waypoint)]
                                 : std::string("mission.items");
      refuse(at + ": " + problem->message);
    }
    if (auto why = lap_too_long(spec_)) refuse("mission.items: " + *why);
    spec_.notes = notes_;
    return spec_;
  }

  const MissionContext& context_;
  std::optional<HomeFrame> frame_;
  double home_amsl_m_ = 0.0;
  MissionSpec spec_;
  std::vector<std::string> labels_;  // per waypoint: the item it came from
  std::vector<std::string> notes_;
  std::optional<double> speed_;
  std::optional<double> heading_deg_;
  // corner_tolerance_m: the smallest acceptance radius given, if any.
  std::optional<double> tolerance_;
  size_t items_ = 0;
  int jump_id_of_last_ = -1, first_jump_id_ = -1;
  bool ended_ = false, cyclic_ = false;
};

}  // namespace

Result<MissionSpec> import_plan_text(const std::string& text, const std::string& source_name,
                                     const MissionContext& context) {
  if (text.size() > kMaxPlanBytes) {
    return Error{source_name + ": larger than a plan file can be (8 MiB)"};
  }
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    // A syntax error (parse_error), or a number beyond a double
    // (out_of_range.406, "number overflow parsing '1e999'").
    std::string why = e.what();  // "[json.exception.parse_error.101] parse error at ..."
    if (const auto close = why.find("] "); close != std::string::npos) why = why.substr(close + 2);
    return Error{source_name + ": not valid JSON: " + why};
  }
  try {
    return PlanReader(context).read(root, source_name);
  } catch (const Refusal& r) {
    return Error{source_name + ": " + r.message};
  }
}

Result<MissionSpec> import_plan_file(const std::string& path, const MissionContext& context) {
  std::string text;
  try {
    text = params::Reader::read_text_file(path, "a QGroundControl plan file", kMaxPlanBytes);
  } catch (const params::ConfigError& e) {
    return Error{e.what()};
  }
  return import_plan_text(text, path, context);
}

}  // namespace aerie::guidance
