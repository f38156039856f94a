#include "aerie/autonomy/mission_autopilot.hpp"

namespace aerie::autonomy {

void MissionAutopilot::start(const MissionGoal& goal) {
  goal_ = goal;
  phase_ = Phase::kStart;
  mission_s_ = 0.0;
  last_t_.reset();
  begin("transfer");
}

void MissionAutopilot::step(const VehicleInputs& in, VehicleCommands& cmd) {
  if (!active()) return;
  switch (phase_) {
    case Phase::kStart:
      element_ = cmd.fly(planner_.transfer(in.reference, goal_.mission->front()),
                         guidance::ElementType::kSingle, "to mission");
      phase_ = Phase::kTransfer;
      return;
    case Phase::kTransfer:
      if (!finished(in, element_)) return;
      element_ = cmd.fly(goal_.mission,
                         goal_.cyclic ? guidance::ElementType::kCyclic
                                      : guidance::ElementType::kSingle,
                         "mission");
      phase_ = Phase::kMission;
      enter("mission");
      last_t_ = in.t;
      return;
    case Phase::kMission:
      if (last_t_) mission_s_ += (in.t - *last_t_).seconds();
      last_t_ = in.t;
      if (finished(in, element_)) {
        emit(Event::kMissionDone);
        succeed("mission flown");
      }
      return;
  }
}

}  // namespace aerie::autonomy
