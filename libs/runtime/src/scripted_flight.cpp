#include "aerie/runtime/scripted_flight.hpp"

#include <cmath>
#include <cstdio>

#include "aerie/geometry/rotation.hpp"
#include "aerie/guidance/mission.hpp"
#include "aerie/guidance/transfer.hpp"

namespace aerie::runtime {

using Eigen::Vector3d;

const char* to_string(FlightPhase p) {
  switch (p) {
    case FlightPhase::kOnPad:
      return "on_pad";
    case FlightPhase::kClimb:
      return "climb";
    case FlightPhase::kToMission:
      return "to_mission";
    case FlightPhase::kMission:
      return "mission";
    case FlightPhase::kReturn:
      return "return";
    case FlightPhase::kDescent:
      return "descent";
    case FlightPhase::kLanded:
      return "landed";
    case FlightPhase::kEmergency:
      return "emergency";
  }
  return "?";
}

ScriptedFlight::ScriptedFlight(FlightStack& stack, const VehicleConfig& vehicle,
                               guidance::Trajectory mission, ScriptedFlightParams params)
    : stack_(stack),
      vehicle_(vehicle),
      mission_(std::move(mission)),
      p_(params),
      hold_(vehicle.autonomy.hold) {}

void ScriptedFlight::land_in_place() {
  position_held_ = false;
  char why[160];
  std::snprintf(why, sizeof why,
                "could not hold its position (tracking error up to %.1f m, not closing): a wind "
                "beyond the vehicle's limit? Landed where it was.",
                hold_.worst_m());
  failure_ = why;
  stack_.sequencer().clear();
  const Vector3d from = stack_.reference().p_WB;
  auto down = guidance::build_straight_line(from, Vector3d(from.x(), from.y(), home_.z() - 0.5),
                                            vehicle_.autonomy.emergency.wind_descent_speed_mps,
                                            yaw_, vehicle_.limits, vehicle_.planner);
  if (!down) return fail("could not hold its position, and the descent cannot be planned");
  start_segment(std::make_shared<const guidance::Trajectory>(std::move(down).value()),
                FlightPhase::kDescent);
}

void ScriptedFlight::start_segment(std::shared_ptr<const guidance::Trajectory> t,
                                   FlightPhase next) {
  segment_ =
      stack_.sequencer().append(std::move(t), guidance::ElementType::kSingle, to_string(next));
  phase_ = next;
}

bool ScriptedFlight::segment_done() const {
  const auto* cur = stack_.sequencer().current();
  return cur == nullptr || cur->id != segment_;
}

void ScriptedFlight::fail(const std::string& why) {
  failure_ = why;
  stack_.disarm();
  phase_ = FlightPhase::kLanded;
}

void ScriptedFlight::step(Timestamp t) {
  const msgs::StateEstimate s = stack_.state_source().estimate(t);
  const VehicleConfig& vehicle = vehicle_;
  if (phase_ != FlightPhase::kOnPad && phase_ != FlightPhase::kLanded &&
      phase_ != FlightPhase::kEmergency && !s.valid) {
    stack_.control().engage_emergency_landing(t, home_.z());
    if (failure_.empty()) {
      char why[128];
      std::snprintf(why, sizeof why,
                    "the state estimate became invalid %.1f s in (phase %s): emergency landing",
                    t.seconds(), to_string(phase_));
      failure_ = why;
    }
    phase_ = FlightPhase::kEmergency;
  }
  const bool tracking = phase_ == FlightPhase::kClimb || phase_ == FlightPhase::kToMission ||
                        phase_ == FlightPhase::kMission || phase_ == FlightPhase::kReturn;
  if (hold_.update(1.0 / kGuidanceRateHz, stack_.reference().p_WB.head<2>(), s.p_WB.head<2>(),
                   tracking && s.valid) &&
      position_held_) {
    land_in_place();
    return;
  }
  auto line_to = [&](const Vector3d& from, const Vector3d& to,
                     double speed) -> std::shared_ptr<const guidance::Trajectory> {
    auto traj =
        guidance::build_straight_line(from, to, speed, yaw_, vehicle.limits, vehicle.planner);
    if (!traj) return nullptr;
    return std::make_shared<const guidance::Trajectory>(std::move(traj).value());
  };
  auto transfer_to = [&](const msgs::TrajectoryPoint& goal) {
    const msgs::TrajectoryPoint from = stack_.reference();
    auto T = guidance::min_transfer_duration(from, goal, vehicle.limits);
    // Fly transfers at half the vehicle's capability, not at its limits.
    return std::make_shared<const guidance::Trajectory>(
        guidance::make_transfer(from, goal, 2.0 * (T ? *T : 10.0)));
  };

  switch (phase_) {
    case FlightPhase::kOnPad: {
      if (!s.valid) return;  // wait for the estimator to initialise on the pad
      if (!armed_at_) {
        home_ = s.p_WB;
        yaw_ = geometry::yaw_of(s.q_WB);
        stack_.arm_idle();
        armed_at_ = t;
        return;
      }
      if ((t - *armed_at_).seconds() < p_.arm_delay_s) return;
      stack_.arm(t);
      auto climb =
          line_to(home_, home_ + Vector3d(0, 0, p_.takeoff_altitude_m), p_.climb_speed_mps);
      if (!climb) return fail("the takeoff climb cannot be planned within the vehicle limits");
      start_segment(climb, FlightPhase::kClimb);
      return;
    }
    case FlightPhase::kClimb: {
      if (!segment_done()) return;
      msgs::TrajectoryPoint goal = mission_.front();
      goal.p_WB += home_;  // mission waypoints are relative to home
      start_segment(transfer_to(goal), FlightPhase::kToMission);
      return;
    }
    case FlightPhase::kToMission: {
      if (!segment_done()) return;
      // The mission is planned relative to home: fly it from where home is.
      start_segment(std::make_shared<const guidance::Trajectory>(mission_.translated(home_)),
                    FlightPhase::kMission);
      return;
    }
    case FlightPhase::kMission: {
      if (!segment_done()) return;
      mission_flown_ = true;
      msgs::TrajectoryPoint goal;
      goal.p_WB = home_ + Vector3d(0, 0, p_.approach_altitude_m);
      goal.yaw = yaw_;
      start_segment(transfer_to(goal), FlightPhase::kReturn);
      return;
    }
    case FlightPhase::kReturn: {
      if (!segment_done()) return;
      // Constant-velocity descent through the home position, ending below it
      // so the descent does not slow before the feet touch.
      const Vector3d top = home_ + Vector3d(0, 0, p_.approach_altitude_m);
      auto descent = line_to(top, home_ - Vector3d(0, 0, 0.5), p_.descent_speed_mps);
      if (!descent) return fail("the descent cannot be planned within the vehicle limits");
      start_segment(descent, FlightPhase::kDescent);
      return;
    }
    case FlightPhase::kDescent: {
      const ControlStatus c = stack_.control().status();
      if (land_detector_.update(1.0 / kGuidanceRateHz, s, home_.z(), c.thrust_mps2,
                                c.hover_thrust_mps2)) {
        stack_.disarm();
        phase_ = FlightPhase::kLanded;
      }
      return;
    }
    case FlightPhase::kEmergency:
      if (!stack_.control().status().armed) phase_ = FlightPhase::kLanded;
      return;
    case FlightPhase::kLanded:
      return;
  }
}

}  // namespace aerie::runtime
