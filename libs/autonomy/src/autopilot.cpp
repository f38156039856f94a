#include "aerie/autonomy/autopilot.hpp"

#include "aerie/guidance/mission.hpp"
#include "aerie/guidance/transfer.hpp"

namespace aerie::autonomy {

void Autopilot::abort(VehicleCommands& cmd) {
  if (status_ != ActionStatus::kActive) return;
  cmd.stop_trajectories();
  status_ = ActionStatus::kAborted;
  result_ = "aborted in " + phase_;
}

std::vector<Event> Autopilot::take_events() {
  std::vector<Event> out;
  out.swap(events_);
  return out;
}

void Autopilot::begin(std::string phase) {
  status_ = ActionStatus::kActive;
  phase_ = std::move(phase);
  result_.clear();
  events_.clear();
}

void Autopilot::succeed(std::string result) {
  status_ = ActionStatus::kSucceeded;
  result_ = std::move(result);
}

void Autopilot::fail(std::string result) {
  status_ = ActionStatus::kFailed;
  result_ = std::move(result);
}

std::shared_ptr<const guidance::Trajectory> Planner::line(const Eigen::Vector3d& from,
                                                          const Eigen::Vector3d& to,
                                                          double speed_mps, double yaw) const {
  auto t = guidance::build_straight_line(from, to, speed_mps, yaw, limits, planner);
  if (!t) return nullptr;
  return std::make_shared<const guidance::Trajectory>(std::move(t).value());
}

std::shared_ptr<const guidance::Trajectory> Planner::transfer(
    const msgs::TrajectoryPoint& from, const msgs::TrajectoryPoint& goal) const {
  const auto T = guidance::min_transfer_duration(from, goal, limits);
  // Half the vehicle's capability: transfers are not where margins are spent.
  return std::make_shared<const guidance::Trajectory>(
      guidance::make_transfer(from, goal, std::max(1.0, 2.0 * (T ? *T : 10.0))));
}

}  // namespace aerie::autonomy
