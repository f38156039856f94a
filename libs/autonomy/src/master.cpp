#include "aerie/autonomy/master.hpp"

#include <array>

namespace aerie::autonomy {

namespace {

using S = MasterState;
using E = Event;

// The paper's master state machine (§7.2, its figure of the master state
// machine), plus the robustness paths this implementation adds: relanding
// on a dirty pad, a bounded search ending in a landing in place, the
// estimate-loss controller, a standby on the pad after a takeoff that a
// transient fault stopped, charging before a takeoff when the charge is
// short, the autopilot taking over beside a companion computer, and the
// terminal states that wait for a human.
constexpr std::array kTable{
    Transition{S::kIdle, E::kStart, S::kTakeoff},
    Transition{S::kIdle, E::kChargeNeeded, S::kCharging},
    Transition{S::kIdle, E::kMissionEndCommand, S::kDone},
    Transition{S::kIdle, E::kResumedInFlight, S::kLanding},
    Transition{S::kTakeoff, E::kTakeoffDone, S::kMission},
    Transition{S::kTakeoff, E::kTakeoffAborted, S::kStandby},
    Transition{S::kTakeoff, E::kTakeoffFailed, S::kGrounded},
    Transition{S::kTakeoff, E::kBatteryCritical, S::kEmergencyLanding},
    Transition{S::kTakeoff, E::kStateEstimateLost, S::kEmergencyControl},
    Transition{S::kTakeoff, E::kPositionNotHeld, S::kEmergencyLanding},
    Transition{S::kTakeoff, E::kPositionNotHeldHomeUpwind, S::kEmergencyLanding},
    Transition{S::kTakeoff, E::kGeofenceBreach, S::kEmergencyLanding},
    Transition{S::kMission, E::kMissionDone, S::kLanding},
    Transition{S::kMission, E::kBatteryLow, S::kLanding},
    Transition{S::kMission, E::kBatteryCritical, S::kEmergencyLanding},
    Transition{S::kMission, E::kStateEstimateLost, S::kEmergencyControl},
    Transition{S::kMission, E::kPositionNotHeld, S::kLanding},
    Transition{S::kMission, E::kPositionNotHeldHomeUpwind, S::kEmergencyLanding},
    Transition{S::kMission, E::kGeofenceBreach, S::kLanding},
    Transition{S::kLanding, E::kTouchdown, S::kCharging},
    Transition{S::kLanding, E::kPadNotFound, S::kEmergencyLanding},
    Transition{S::kLanding, E::kLandingFailed, S::kEmergencyLanding},
    Transition{S::kLanding, E::kBatteryCritical, S::kEmergencyLanding},
    Transition{S::kLanding, E::kStateEstimateLost, S::kEmergencyControl},
    Transition{S::kLanding, E::kPositionNotHeld, S::kEmergencyLanding},
    Transition{S::kLanding, E::kPositionNotHeldHomeUpwind, S::kEmergencyLanding},
    Transition{S::kLanding, E::kGeofenceBreach, S::kEmergencyLanding},
    Transition{S::kRelanding, E::kTouchdown, S::kCharging},
    Transition{S::kRelanding, E::kBatteryCritical, S::kEmergencyLanding},
    Transition{S::kRelanding, E::kStateEstimateLost, S::kEmergencyControl},
    Transition{S::kRelanding, E::kLandingFailed, S::kEmergencyLanding},
    Transition{S::kRelanding, E::kPositionNotHeld, S::kEmergencyLanding},
    Transition{S::kRelanding, E::kPositionNotHeldHomeUpwind, S::kEmergencyLanding},
    Transition{S::kRelanding, E::kGeofenceBreach, S::kEmergencyLanding},
    Transition{S::kEmergencyLanding, E::kTouchdown, S::kLandedAway},
    Transition{S::kEmergencyLanding, E::kStateEstimateLost, S::kEmergencyControl},
    Transition{S::kEmergencyControl, E::kTouchdown, S::kLandedAway},
    Transition{S::kTakeoff, E::kAutopilotTookOver, S::kAutopilotControl},
    Transition{S::kMission, E::kAutopilotTookOver, S::kAutopilotControl},
    Transition{S::kLanding, E::kAutopilotTookOver, S::kAutopilotControl},
    Transition{S::kRelanding, E::kAutopilotTookOver, S::kAutopilotControl},
    Transition{S::kEmergencyLanding, E::kAutopilotTookOver, S::kAutopilotControl},
    Transition{S::kAutopilotControl, E::kTouchdown, S::kLandedAway},
    Transition{S::kCharging, E::kChargingComplete, S::kTakeoff},
    Transition{S::kCharging, E::kChargingFailed, S::kRelanding},
    Transition{S::kCharging, E::kChargeRetriesExhausted, S::kGrounded},
    Transition{S::kCharging, E::kMissionEndCommand, S::kDone},
    Transition{S::kStandby, E::kRetryTakeoff, S::kTakeoff},
    Transition{S::kStandby, E::kChargeNeeded, S::kCharging},
    Transition{S::kStandby, E::kMissionEndCommand, S::kDone},
    Transition{S::kGrounded, E::kMissionEndCommand, S::kDone},
};

}  // namespace

std::span<const Transition> transitions() {
  return kTable;
}

MasterState MasterStateMachine::react(Event e) {
  for (const Transition& t : kTable) {
    if (t.from == state_ && t.event == e) {
      state_ = t.to;
      break;
    }
  }
  return state_;
}

bool MasterStateMachine::airborne(MasterState s) {
  switch (s) {
    case S::kTakeoff:
    case S::kMission:
    case S::kLanding:
    case S::kEmergencyLanding:
    case S::kEmergencyControl:
    case S::kAutopilotControl:
    case S::kRelanding:
      return true;
    default:
      return false;
  }
}

std::string_view to_string(MasterState s) {
  switch (s) {
    case S::kIdle:
      return "idle";
    case S::kTakeoff:
      return "takeoff";
    case S::kMission:
      return "mission";
    case S::kLanding:
      return "landing";
    case S::kEmergencyLanding:
      return "emergency_landing";
    case S::kEmergencyControl:
      return "emergency_control";
    case S::kAutopilotControl:
      return "autopilot_control";
    case S::kCharging:
      return "charging";
    case S::kRelanding:
      return "relanding";
    case S::kStandby:
      return "standby";
    case S::kLandedAway:
      return "landed_away";
    case S::kGrounded:
      return "grounded";
    case S::kDone:
      return "done";
  }
  return "?";
}

std::optional<MasterState> master_state_named(std::string_view name) {
  for (int i = 0; i <= static_cast<int>(S::kDone); ++i) {  // kDone is the last state
    if (to_string(static_cast<S>(i)) == name) return static_cast<S>(i);
  }
  return std::nullopt;
}

std::string_view to_string(Event e) {
  switch (e) {
    case E::kStart:
      return "start";
    case E::kResumedInFlight:
      return "resumed_in_flight";
    case E::kTakeoffDone:
      return "takeoff_done";
    case E::kLiftoff:
      return "liftoff";
    case E::kMotorCheckFailed:
      return "motor_check_failed";
    case E::kTakeoffAborted:
      return "takeoff_aborted";
    case E::kRetryTakeoff:
      return "retry_takeoff";
    case E::kChargeNeeded:
      return "charge_needed";
    case E::kTakeoffFailed:
      return "takeoff_failed";
    case E::kMissionDone:
      return "mission_done";
    case E::kBatteryLow:
      return "battery_low";
    case E::kBatteryCritical:
      return "battery_critical";
    case E::kPadFound:
      return "pad_found";
    case E::kPadLost:
      return "pad_lost";
    case E::kPadNotFound:
      return "pad_not_found";
    case E::kApproachAborted:
      return "approach_aborted";
    case E::kLandingFailed:
      return "landing_failed";
    case E::kTouchdown:
      return "touchdown";
    case E::kPositionNotHeld:
      return "position_not_held";
    case E::kPositionNotHeldHomeUpwind:
      return "position_not_held_home_upwind";
    case E::kStateEstimateLost:
      return "state_estimate_lost";
    case E::kAutopilotTookOver:
      return "autopilot_took_over";
    case E::kGeofenceBreach:
      return "geofence_breach";
    case E::kChargingComplete:
      return "charging_complete";
    case E::kChargingFailed:
      return "charging_failed";
    case E::kChargeRetriesExhausted:
      return "charge_retries_exhausted";
    case E::kMissionEndCommand:
      return "mission_end_command";
    case E::kStorageFailed:
      return "storage_failed";
  }
  return "?";
}

}  // namespace aerie::autonomy
