#include "aerie/runtime/mission_check.hpp"

#include "aerie/guidance/mission_file.hpp"
#include "aerie/guidance/qgc_plan.hpp"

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
