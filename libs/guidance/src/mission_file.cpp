#include "aerie/guidance/mission_file.hpp"

#include "aerie/geometry/rotation.hpp"

namespace aerie::guidance {

using params::Bounds;

MissionSpec read_mission(const params::Reader& r) {
  MissionSpec spec;
  spec.name = r.text("name");
  spec.cruise_speed_mps = r.number("cruise_speed_mps", Bounds::positive());
  spec.repeat =
      r.choice("repeat", {"once", "cyclic"}) == "cyclic" ? Repeat::kCyclic : Repeat::kOnce;
  spec.corner_tolerance_m = r.number_or("corner_tolerance_m", 1.0, Bounds::positive());
  spec.yaw_rad = geometry::deg_to_rad(r.number_or("yaw_deg", 0.0, Bounds::closed(-360, 360)));
  const std::vector<params::Reader> items = r.list("waypoints");
  for (const auto& item : items) {
    Waypoint wp;
    const auto p = item.numbers("p", 3);
    wp.p_W = Eigen::Vector3d(p[0], p[1], p[2]);
    wp.hover_s = item.number_or("hover_s", 0.0, Bounds::non_negative());
    wp.speed_mps = item.optional_number("speed_mps", Bounds::positive());
    item.finish();
    spec.waypoints.push_back(wp);
  }
  r.finish();
  if (auto problem = find_problem(spec)) {
    if (problem->waypoint >= 0) items[problem->waypoint].fail(problem->key, problem->message);
    r.fail(problem->key, problem->message);
  }
  return spec;
}

Result<MissionSpec> load_mission_file(const std::string& path) {
  return params::load<MissionSpec>(path, [](params::Reader& r) { return read_mission(r); });
}

}  // namespace aerie::guidance
