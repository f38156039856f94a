#pragma once
/// The mode and arming logic of the autopilot that `aerie sim --autopilot`
/// puts on the far side of a MAVLink link, with two personalities. A test
/// fixture for aerie's companion mode, not a replacement for either.
///
/// PX4's commander as its documentation describes it (docs.px4.io,
/// "Offboard Mode", "Safety"; COM_OF_LOSS_T, COM_OBL_RC_ACT, COM_DISARM_LAND):
///   - OFFBOARD is entered only once setpoints have streamed for
///     `offboard_stream_s` with no gap longer than 1 / `offboard_min_rate_hz`;
///     arming in OFFBOARD needs the same;
///   - in OFFBOARD, no setpoint for `offboard_loss_timeout_s` is the
///     offboard-loss failsafe: the mode becomes `offboard_loss_action`.
///
/// ArduCopter's as its documentation describes it (ardupilot.org, "Copter
/// Commands in Guided Mode", "Ground Control Station Failsafe"; FS_GCS_ENABLE,
/// FS_GCS_TIMEOUT):
///   - GUIDED needs no stream before the switch, only a position estimate;
///   - armed in GUIDED it stays on the ground, motors at idle, until
///     MAV_CMD_NAV_TAKEOFF (param7: the altitude above home); from there it
///     is in the air until its land detector, having said "in the air" for
///     `airborne_confirm_s`, says it has landed again;
///   - a stream that stops is no failsafe of its own (GUIDED holds the last
///     target, autopilot_sitl.hpp); the companion's heartbeat missing for
///     `gcs_failsafe_timeout_s`, once one has been heard, is the GCS
///     failsafe: the mode becomes `gcs_failsafe_action`, or it disarms on
///     the ground.
///
/// Both: arming is refused while the preflight checks fail, with their
/// reason; disarming in the air only when forced (param2 21196); landed and
/// armed for `disarm_after_land_s`: disarmed.
///
/// A pure class: time is passed in, nothing is sent. The link's side feeds
/// it the setpoints, heartbeats and commands that arrive and publishes what
/// it says.

#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "aerie/core/params.hpp"
#include "aerie/core/timestamp.hpp"
#include "aerie/mavlink/commands.hpp"
#include "aerie/mavlink/flight_modes.hpp"
#include "aerie/mavlink/messages.hpp"

namespace aerie::autopilot {

struct CommanderParams {
  friend bool operator==(const CommanderParams&, const CommanderParams&) = default;
  mavlink::Autopilot autopilot = mavlink::Autopilot::kPx4;  ///< whose rules, numbers and names
  double offboard_stream_s = 1.0;        ///< PX4: proof of life this long before OFFBOARD engages
  double offboard_min_rate_hz = 2.0;     ///< PX4: a longer gap between setpoints breaks the stream
  double offboard_loss_timeout_s = 1.0;  ///< PX4: COM_OF_LOSS_T
  mavlink::FlightMode offboard_loss_action = mavlink::FlightMode::kLand;  ///< COM_OBL_RC_ACT, no RC
  double gcs_failsafe_timeout_s = 5.0;  ///< ArduPilot: FS_GCS_TIMEOUT
  mavlink::FlightMode gcs_failsafe_action = mavlink::FlightMode::kLand;  ///< FS_GCS_ENABLE 5
  double disarm_after_land_s = 2.0;  ///< PX4's COM_DISARM_LAND; ArduPilot's DISARM_DELAY
  /// ArduPilot: after a takeoff, the land detector must say "in the air"
  /// this long before its "landed" ends the flight (a detector reset at
  /// arming, or a still vehicle's noise, is no flight).
  double airborne_confirm_s = 1.0;
  [[nodiscard]] static CommanderParams read(const params::Reader& r);
};

/// What the autopilot's own checks say before arming.
struct Preflight {
  bool ok = false;
  std::string reason;  ///< why not, when not ok
};

/// The answer to one COMMAND_LONG (its COMMAND_ACK), and why.
struct CommandOutcome {
  mavlink::MavResult result = mavlink::MavResult::kUnsupported;
  std::string reason;
};

/// Something the operator should hear (a STATUSTEXT).
struct CommanderEvent {
  Timestamp t;
  uint8_t severity = 6;  ///< MAV_SEVERITY: 4 warning, 6 info
  std::string text;
};

/// An ArduCopter takeoff under way: when it was asked for, and to what
/// altitude above home.
struct Takeoff {
  Timestamp t;
  double altitude_m = 0.0;
};

class Commander {
 public:
  explicit Commander(CommanderParams p);

  /// A SET_POSITION_TARGET_LOCAL_NED arrived (the proof of life).
  void setpoint_received(Timestamp t);
  /// A HEARTBEAT arrived from someone else (the companion, a ground station).
  void heartbeat_received(Timestamp t) { heartbeat_heard_ = t; }
  /// MAV_CMD_COMPONENT_ARM_DISARM, MAV_CMD_DO_SET_MODE, and with ArduPilot's
  /// rules MAV_CMD_NAV_TAKEOFF; anything else is unsupported.
  [[nodiscard]] CommandOutcome command(Timestamp t, const mavlink::CommandLong& c,
                                       const Preflight& preflight);
  /// Advances the failsafes and the landed state; `landed` is the land
  /// detector's.
  void update(Timestamp t, bool landed);

  [[nodiscard]] mavlink::Autopilot autopilot() const { return p_.autopilot; }
  [[nodiscard]] mavlink::FlightMode mode() const { return mode_; }
  [[nodiscard]] bool armed() const { return armed_; }
  /// ArduCopter's "land complete": armed on the ground, the motors at idle
  /// whatever GUIDED is told, until a takeoff. PX4's: the land detector's.
  [[nodiscard]] bool on_ground() const {
    return p_.autopilot == mavlink::Autopilot::kPx4 ? landed_ : land_complete_;
  }
  /// The ArduCopter takeoff under way, if any.
  [[nodiscard]] const std::optional<Takeoff>& takeoff() const { return takeoff_; }
  /// True while setpoints stream fast enough and long enough for OFFBOARD.
  [[nodiscard]] bool stream_alive(Timestamp t) const;
  /// HEARTBEAT's fields for this state.
  [[nodiscard]] mavlink::Heartbeat heartbeat() const;
  /// The events since the last call, oldest first.
  [[nodiscard]] std::vector<CommanderEvent> take_events();

 private:
  [[nodiscard]] bool px4() const { return p_.autopilot == mavlink::Autopilot::kPx4; }
  [[nodiscard]] const char* name(mavlink::FlightMode m) const {
    return mavlink::mode_name(p_.autopilot, m);
  }
  CommandOutcome arm_disarm(Timestamp t, const mavlink::CommandLong& c, const Preflight& pre);
  CommandOutcome set_mode(Timestamp t, const mavlink::CommandLong& c, const Preflight& pre);
  CommandOutcome take_off(Timestamp t, const mavlink::CommandLong& c);
  void change_mode(Timestamp t, mavlink::FlightMode m);
  void disarm(Timestamp t, const char* text);
  void offboard_loss(Timestamp t);
  void gcs_failsafe(Timestamp t);
  void track_ground(Timestamp t, bool landed);
  void say(Timestamp t, uint8_t severity, std::string text);

  CommanderParams p_;
  mavlink::FlightMode mode_ = mavlink::FlightMode::kPosition;
  bool armed_ = false;
  bool landed_ = true;
  bool land_complete_ = true, left_ground_ = false;  // ArduCopter's landed state
  bool gcs_failsafe_ = false;
  std::optional<Takeoff> takeoff_;
  std::optional<Timestamp> stream_since_, last_setpoint_, landed_since_, heartbeat_heard_;
  std::optional<Timestamp> airborne_since_;
  std::deque<CommanderEvent> events_;
};

}  // namespace aerie::autopilot
