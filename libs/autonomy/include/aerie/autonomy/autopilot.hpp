#pragma once
/// The action interface of the autopilots (paper §7.1: each mission phase is
/// a state machine activated through an action interface): started with a
/// goal, stepped at 20 Hz, it gives feedback (its phase) while active and a
/// result when it ends; the master can abort it at any time. Autopilots also
/// report the events they observe (pad found, approach aborted, ...), which
/// the engine passes to the master.

#include <memory>
#include <string>
#include <vector>

#include "aerie/autonomy/master.hpp"
#include "aerie/autonomy/vehicle_io.hpp"
#include "aerie/guidance/limits.hpp"
#include "aerie/guidance/trajectory.hpp"

namespace aerie::autonomy {

enum class ActionStatus { kInactive, kActive, kSucceeded, kFailed, kAborted };

class Autopilot {
 public:
  virtual ~Autopilot() = default;

  virtual void step(const VehicleInputs& in, VehicleCommands& cmd) = 0;
  /// Stops what the autopilot commanded (trajectories stop, the reference holds).
  virtual void abort(VehicleCommands& cmd);

  [[nodiscard]] ActionStatus status() const { return status_; }
  [[nodiscard]] bool active() const { return status_ == ActionStatus::kActive; }
  /// The current phase (feedback while active).
  [[nodiscard]] const std::string& phase() const { return phase_; }
  /// Why it failed, or what it achieved.
  [[nodiscard]] const std::string& result() const { return result_; }
  /// Events observed since the last call.
  [[nodiscard]] std::vector<Event> take_events();

 protected:
  void begin(std::string phase);
  void enter(std::string phase) { phase_ = std::move(phase); }
  void succeed(std::string result = "");
  void fail(std::string result);
  void emit(Event e) { events_.push_back(e); }

 private:
  ActionStatus status_ = ActionStatus::kInactive;
  std::string phase_, result_;
  std::vector<Event> events_;
};

/// The planners the autopilots share (guidance, within the vehicle's limits).
struct Planner {
  guidance::VehicleLimits limits;
  guidance::PlannerParams planner;

  /// Rest-to-rest straight line; null when it cannot be planned.
  [[nodiscard]] std::shared_ptr<const guidance::Trajectory> line(const Eigen::Vector3d& from,
                                                                 const Eigen::Vector3d& to,
                                                                 double speed_mps,
                                                                 double yaw) const;
  /// From the current reference to `goal` at half the vehicle's capability.
  [[nodiscard]] std::shared_ptr<const guidance::Trajectory> transfer(
      const msgs::TrajectoryPoint& from, const msgs::TrajectoryPoint& goal) const;
};

/// Whether the element `id` has finished playing.
[[nodiscard]] inline bool finished(const VehicleInputs& in, uint64_t id) {
  // Sequencer ids increase: an element queued behind others is not finished
  // while those play.
  return !in.playing || *in.playing > id;
}

}  // namespace aerie::autonomy
