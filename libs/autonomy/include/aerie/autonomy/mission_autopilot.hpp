#pragma once
/// Mission autopilot (paper §7.4): the data-acquisition trajectory, flown
/// once or re-flown continuously (a cyclic sequencer element) until the
/// master aborts it (low battery). It starts with a transfer from the hover
/// after takeoff to the mission's first point.

#include "aerie/autonomy/autopilot.hpp"

namespace aerie::autonomy {

struct MissionGoal {
  std::shared_ptr<const guidance::Trajectory> mission;  ///< in W (already placed at home)
  bool cyclic = false;
};

class MissionAutopilot final : public Autopilot {
 public:
  explicit MissionAutopilot(Planner planner) : planner_(std::move(planner)) {}

  void start(const MissionGoal& goal);
  void step(const VehicleInputs& in, VehicleCommands& cmd) override;
  /// Seconds of the mission trajectory flown (laps included).
  [[nodiscard]] double mission_s() const { return mission_s_; }
  /// True while the data trajectory itself is flown (not the transfer to it).
  [[nodiscard]] bool collecting() const { return active() && phase_ == Phase::kMission; }

 private:
  enum class Phase { kStart, kTransfer, kMission };
  Planner planner_;
  MissionGoal goal_;
  Phase phase_ = Phase::kStart;
  uint64_t element_ = 0;
  double mission_s_ = 0.0;
  std::optional<Timestamp> last_t_;
};

}  // namespace aerie::autonomy
