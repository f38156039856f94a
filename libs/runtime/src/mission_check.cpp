#include "aerie/runtime/mission_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "aerie/guidance/mission_file.hpp"
#include "aerie/guidance/qgc_plan.hpp"

namespace aerie::runtime {
namespace {

// Sampling step of the geofence check [s]: 5 cm apart at 1 m/s.
constexpr double kFenceCheckDtS = 0.05;

std::string at(const Eigen::Vector2d& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.1f, %.1f) m from home", p.x(), p.y());
  return buf;
}

// Why the plan leaves the mission's geofence (home, the trajectory, the
// straight return from its end to home), if it does.
std::optional<std::string> leaves_geofence(const CheckedMission& m) {
  const guidance::Geofence& fence = m.spec.geofence;
  if (fence.empty()) return std::nullopt;
  if (!fence.contains(Eigen::Vector2d::Zero())) {
    return std::string("home (the landing station) is outside the mission's geofence");
  }
  if (auto t = guidance::first_exit(fence, m.trajectory, kFenceCheckDtS)) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "the planned trajectory leaves the geofence %.1f s in, at ", *t);
    return buf + at(m.trajectory.sample(*t).p_WB.head<2>());
  }
  const Eigen::Vector2d end = m.trajectory.back().p_WB.head<2>();
  const int steps = static_cast<int>(std::ceil(end.norm() / 0.05));
  for (int k = 0; k <= steps; ++k) {
    const Eigen::Vector2d p = end * (1.0 - static_cast<double>(k) / std::max(1, steps));
    if (!fence.contains(p))
      return "the return from the mission's end to home leaves the geofence at " + at(p);
  }
  return std::nullopt;
}

}  // namespace

Result<CheckedMission> check_mission(const guidance::MissionSpec& spec,
                                     const VehicleConfig& vehicle) {
  std::vector<guidance::SlowedWaypoint> slowed;
  auto traj = guidance::build_mission_trajectory(spec, vehicle.limits, vehicle.planner, &slowed);
  if (!traj) return traj.error();  // names the file and line
  CheckedMission m{spec, std::move(traj).value(), {}, std::move(slowed)};
  if (auto outside = leaves_geofence(m)) return Error{spec.source + ": " + *outside};
  m.stats = guidance::measure(m.trajectory, 0.005);
  if (Status st = guidance::check_limits(m.stats, vehicle.limits); !st) {
    return Error{spec.source +
                 ": the planned trajectory breaks a vehicle limit: " + st.error().message};
  }
  return m;
}

std::optional<MissionFormat> mission_format(const std::string& name) {
  if (name == "yaml") return MissionFormat::kYaml;
  if (name == "plan") return MissionFormat::kPlan;
  return std::nullopt;
}

Result<CheckedMission> check_mission_text(const std::string& text, const std::string& source_name,
                                          const VehicleConfig& vehicle, MissionFormat format,
                                          guidance::MissionContext context) {
  context.max_speed_mps = vehicle.limits.max_speed_mps;
  auto spec = format == MissionFormat::kPlan
                  ? guidance::import_plan_text(text, source_name, context)
                  : guidance::load_mission_text(text, source_name, context);
  if (!spec) return spec.error();
  return check_mission(*spec, vehicle);
}

}  // namespace aerie::runtime
