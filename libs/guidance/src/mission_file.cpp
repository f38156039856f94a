#include "aerie/guidance/mission_file.hpp"

#include <cstdio>

#include "aerie/geometry/rotation.hpp"

namespace aerie::guidance {

using params::Bounds;

// The limits of a mission file (docs/guidance.md, "Mission files"): what a
// rotorcraft mission can be, so that no accepted file makes the planner loop
// or allocate without bound. The vehicle's own limits (speed, endurance) are
// checked against the plan afterwards.
constexpr double kMinSpeedMps = 0.1, kMaxSpeedMps = 100.0;
constexpr double kMaxHoverS = 3600.0;    // an hour: beyond any battery here
constexpr double kMaxExtentM = 10000.0;  // waypoints within 10 km of home
constexpr size_t kMaxWaypoints = 10000;
constexpr double kMaxLapS = 4.0 * 3600.0;  // one pass (a lap if cyclic): 4 h at most

// One pass of the mission at its speeds, hovers included (a lower bound of
// the planned duration: the plan adds the accelerations).
double nominal_lap_s(const MissionSpec& spec) {
  const auto& w = spec.waypoints;
  const size_t n = w.size();
  const size_t legs = spec.repeat == Repeat::kCyclic ? n : n - 1;
  double t = 0.0;
  for (size_t k = 0; k < n; ++k) t += w[k].hover_s;
  for (size_t k = 0; k < legs; ++k) {
    t += (w[(k + 1) % n].p_W - w[k].p_W).norm() / w[k].speed_mps.value_or(spec.cruise_speed_mps);
  }
  return t;
}

MissionSpec read_mission(const params::Reader& r) {
  MissionSpec spec;
  spec.name = r.text("name");
  spec.cruise_speed_mps = r.number("cruise_speed_mps", Bounds::closed(kMinSpeedMps, kMaxSpeedMps));
  spec.repeat =
      r.choice("repeat", {"once", "cyclic"}) == "cyclic" ? Repeat::kCyclic : Repeat::kOnce;
  spec.corner_tolerance_m = r.number_or("corner_tolerance_m", 1.0, Bounds::open_closed(0, 100));
  spec.yaw_rad = geometry::deg_to_rad(r.number_or("yaw_deg", 0.0, Bounds::closed(-360, 360)));
  const std::vector<params::Reader> items = r.list("waypoints");
  if (items.size() > kMaxWaypoints) {
    r.fail("waypoints", "expected at most " + std::to_string(kMaxWaypoints) + " waypoints, got " +
                            std::to_string(items.size()));
  }
  for (const auto& item : items) {
    Waypoint wp;
    const auto p = item.numbers("p", 3, Bounds::closed(-kMaxExtentM, kMaxExtentM));
    wp.p_W = Eigen::Vector3d(p[0], p[1], p[2]);
    wp.hover_s = item.number_or("hover_s", 0.0, Bounds::closed(0, kMaxHoverS));
    wp.speed_mps = item.optional_number("speed_mps", Bounds::closed(kMinSpeedMps, kMaxSpeedMps));
    wp.line = item.line();
    item.finish();
    spec.waypoints.push_back(wp);
  }
  r.finish();
  if (auto problem = find_problem(spec)) {
    if (problem->waypoint >= 0) items[problem->waypoint].fail(problem->key, problem->message);
    r.fail(problem->key, problem->message);
  }
  // Bounds the planner's and `mission check`'s work, which grows with it.
  if (const double lap = nominal_lap_s(spec); lap > kMaxLapS) {
    char why[160];
    std::snprintf(why, sizeof why,
                  "one pass of the mission takes at least %.1f h at its speeds, over the %.0f h "
                  "that any flight could last",
                  lap / 3600.0, kMaxLapS / 3600.0);
    r.fail("waypoints", why);
  }
  return spec;
}

Result<MissionSpec> load_mission_file(const std::string& path) {
  return params::load<MissionSpec>(path, [&](params::Reader& r) {
    MissionSpec spec = read_mission(r);
    spec.source = path;
    return spec;
  });
}

Result<MissionSpec> load_mission_text(const std::string& text, const std::string& source_name) {
  if (text.size() > params::Reader::kMaxFileBytes)
    return Error{source_name + ": larger than a mission file can be (1 MiB)"};
  try {
    params::Reader r = params::Reader::from_string(text, source_name);
    MissionSpec spec = read_mission(r);
    spec.source = source_name;
    return spec;
  } catch (const params::ConfigError& e) {
    return Error{e.what()};
  }
}

}  // namespace aerie::guidance
