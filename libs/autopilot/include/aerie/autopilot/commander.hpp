#pragma once
/// The mode and arming logic of the autopilot that `aerie sim --autopilot`
/// puts on the far side of a MAVLink link, after PX4's commander as its
/// documentation describes it (docs.px4.io, "Offboard Mode", "Safety"
/// and the parameters COM_OF_LOSS_T, COM_OBL_RC_ACT, COM_DISARM_LAND). A
/// test fixture for aerie's companion mode, not a replacement for PX4.
///
/// A pure class: time is passed in, nothing is sent. The link's side feeds
/// it the setpoints and commands that arrive and publishes what it says.
///   - OFFBOARD is entered only once setpoints have streamed for
///     `offboard_stream_s` with no gap longer than 1 / `offboard_min_rate_hz`;
///     arming in OFFBOARD needs the same.
///   - In OFFBOARD, no setpoint for `offboard_loss_timeout_s` is the
///     offboard-loss failsafe: the mode becomes `offboard_loss_action`.
///   - Arming is refused while the preflight checks fail, with their reason;
///     disarming in the air only when forced (param2 21196).
///   - Landed and armed for `disarm_after_land_s`: disarmed.

#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "aerie/core/params.hpp"
#include "aerie/core/timestamp.hpp"
#include "aerie/mavlink/messages.hpp"
#include "aerie/mavlink/px4_modes.hpp"

namespace aerie::autopilot {

struct CommanderParams {
  friend bool operator==(const CommanderParams&, const CommanderParams&) = default;
  double offboard_stream_s = 1.0;        ///< proof of life this long before OFFBOARD engages
  double offboard_min_rate_hz = 2.0;     ///< a longer gap between setpoints breaks the stream
  double offboard_loss_timeout_s = 1.0;  ///< COM_OF_LOSS_T
  mavlink::Px4Mode offboard_loss_action = mavlink::Px4Mode::kLand;  ///< COM_OBL_RC_ACT, no RC
  double disarm_after_land_s = 2.0;                                 ///< COM_DISARM_LAND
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

class Commander {
 public:
  explicit Commander(CommanderParams p);

  /// A SET_POSITION_TARGET_LOCAL_NED arrived (the proof of life).
  void setpoint_received(Timestamp t);
  /// MAV_CMD_COMPONENT_ARM_DISARM or MAV_CMD_DO_SET_MODE; anything else is
  /// unsupported.
  [[nodiscard]] CommandOutcome command(Timestamp t, const mavlink::CommandLong& c,
                                       const Preflight& preflight);
  /// Advances the failsafes: the offboard loss, the disarm after landing.
  void update(Timestamp t, bool landed);

  [[nodiscard]] mavlink::Px4Mode mode() const { return mode_; }
  [[nodiscard]] bool armed() const { return armed_; }
  /// True while setpoints stream fast enough and long enough for OFFBOARD.
  [[nodiscard]] bool stream_alive(Timestamp t) const;
  /// HEARTBEAT's fields for this state.
  [[nodiscard]] mavlink::Heartbeat heartbeat() const;
  /// The events since the last call, oldest first.
  [[nodiscard]] std::vector<CommanderEvent> take_events();

 private:
  CommandOutcome arm_disarm(Timestamp t, const mavlink::CommandLong& c, const Preflight& pre);
  CommandOutcome set_mode(Timestamp t, const mavlink::CommandLong& c);
  void say(Timestamp t, uint8_t severity, std::string text);

  CommanderParams p_;
  mavlink::Px4Mode mode_ = mavlink::Px4Mode::kPosition;
  bool armed_ = false;
  bool landed_ = true;
  std::optional<Timestamp> stream_since_, last_setpoint_, landed_since_;
  std::deque<CommanderEvent> events_;
};

}  // namespace aerie::autopilot
