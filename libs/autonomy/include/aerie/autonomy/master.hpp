#pragma once
/// The master state machine (paper §7.2): it performs no computation. It
/// reacts to events by changing state; each state names the autopilot (or
/// the charging supervisor) that runs in it. The whole behaviour is the table
/// `kTransitions` (master.cpp), also printed in docs/autonomy.md.

#include <optional>
#include <span>
#include <string_view>

namespace aerie::autonomy {

enum class MasterState {
  kIdle,              ///< on the pad, motors off, before the first flight
  kTakeoff,           ///< takeoff autopilot
  kMission,           ///< mission autopilot
  kLanding,           ///< landing autopilot (return, search, align, descend)
  kEmergencyLanding,  ///< emergency lander: critically low battery, land in place
  kEmergencyControl,  ///< state estimate lost: the emergency landing controller (-2 m/s)
  /// Companion mode: the autopilot flies on its own (its failsafe, an
  /// operator); nothing is commanded until it is down and disarmed.
  kAutopilotControl,
  kCharging,   ///< on the charging surface, charging
  kRelanding,  ///< no charge current: lift off and land again
  kStandby,    ///< on the pad, charging: a takeoff stopped by a transient fault waits to be retried
  kLandedAway,  ///< down away from the pad (after an emergency): waits for a human
  kGrounded,    ///< a check failed on the pad: no flight until a human looks
  kDone,        ///< mission-end command received on the pad (the last state)
};

enum class Event {
  kStart,            ///< the engine starts on the pad (or resumes)
  kResumedInFlight,  ///< restarted while the vehicle flies: go home and land
  kTakeoffDone,
  kLiftoff,           ///< the takeoff's climb begins: a flight starts
  kMotorCheckFailed,  ///< ten attempts failed (the takeoff is then aborted or fails)
  kTakeoffAborted,  ///< a pre-flight check failed on the pad: stay, charge, retry after a back-off
  kRetryTakeoff,    ///< the back-off is over
  kChargeNeeded,    ///< too little charge to take off: charge first
  kTakeoffFailed,   ///< the takeoff aborted so often that the fault is persistent
  kMissionDone,
  kBatteryLow,       ///< the energy left no longer covers return + search + landing + reserve
  kBatteryCritical,  ///< land now
  kPadFound,         ///< a tag of the bundle is in view (landing)
  kPadLost,          ///< no tag in view for too long while landing on it
  kPadNotFound,      ///< the spiral search ended without a tag
  kApproachAborted,  ///< lateral error too large below the decision height: climb, retry
  kLandingFailed,    ///< retries exhausted
  kTouchdown,
  kStateEstimateLost,
  kPositionNotHeld,  ///< the tracking error stays large: a wind beyond the vehicle's limit
  /// ... and the drift carries the vehicle away from home: a return would fly
  /// against the wind it cannot hold in, so it lands where it is
  kPositionNotHeldHomeUpwind,
  /// The estimate left the mission's geofence: from the mission, return and
  /// land; from a return or a landing (it cannot return inside), land in place
  kGeofenceBreach,
  kChargingComplete,
  kChargingFailed,  ///< no charge current after touchdown
  kChargeRetriesExhausted,
  kMissionEndCommand,
  kStorageFailed,  ///< a write to permanent storage failed (logged once per failure streak)
  /// Companion mode: the autopilot left the companion's mode in the air, or
  /// disarmed there (its failsafe, an operator): it is obeyed, not fought.
  kAutopilotTookOver,
};

[[nodiscard]] std::string_view to_string(MasterState s);
/// The state of that name (as to_string spells it), if there is one.
[[nodiscard]] std::optional<MasterState> master_state_named(std::string_view name);
[[nodiscard]] std::string_view to_string(Event e);

struct Transition {
  MasterState from;
  Event event;
  MasterState to;
};

/// Every transition of the machine. An event with no entry for the current
/// state changes nothing (it is still logged).
[[nodiscard]] std::span<const Transition> transitions();

class MasterStateMachine {
 public:
  explicit MasterStateMachine(MasterState initial = MasterState::kIdle) : state_(initial) {}

  /// The state after `e` (unchanged when the table has no entry).
  MasterState react(Event e);
  [[nodiscard]] MasterState state() const { return state_; }
  /// Whether the vehicle is (meant to be) in the air in this state.
  [[nodiscard]] static bool airborne(MasterState s);

 private:
  MasterState state_;
};

}  // namespace aerie::autonomy
