#include "aerie/runtime/mission_check.hpp"

#include "aerie/guidance/mission_file.hpp"

namespace aerie::runtime {

Result<CheckedMission> check_mission(const guidance::MissionSpec& spec,
                                     const VehicleConfig& vehicle) {
  std::vector<guidance::SlowedWaypoint> slowed;
  auto traj = guidance::build_mission_trajectory(spec, vehicle.limits, vehicle.planner, &slowed);
  if (!traj) return traj.error();  // names the file and line
  CheckedMission m{spec, std::move(traj).value(), {}, std::move(slowed)};
  m.stats = guidance::measure(m.trajectory, 0.005);
  if (Status st = guidance::check_limits(m.stats, vehicle.limits); !st) {
    return Error{spec.source +
                 ": the planned trajectory breaks a vehicle limit: " + st.error().message};
  }
  return m;
}

Result<CheckedMission> check_mission_text(const std::string& text, const std::string& source_name,
                                          const VehicleConfig& vehicle) {
  auto spec = guidance::load_mission_text(text, source_name);
  if (!spec) return spec.error();
  return check_mission(*spec, vehicle);
}

}  // namespace aerie::runtime
