#pragma once
/// The companion computer's side of offboard control: PX4's OFFBOARD
/// (docs.px4.io, "Offboard Mode") or ArduCopter's GUIDED (ardupilot.org,
/// "Copter Commands in Guided Mode"). The setpoint stream, kept at
/// `setpoint_rate_hz` while there is a reference to fly, begins before the
/// mode switch (PX4 requires it; ArduPilot does not mind); after
/// `stream_before_offboard_s` of it the mode is asked for, then arming, and
/// with ArduPilot on the ground MAV_CMD_NAV_TAKEOFF to `takeoff_altitude_m`
/// (armed in GUIDED, ArduCopter stays down until told to take off; the
/// climb's setpoints take over from there). Each goes through the command
/// protocol (mavlink::CommandClient: resends, time-outs). A refusal is kept
/// with the autopilot's answer and what it said (STATUSTEXT), and asked
/// again after `retry_after_refusal_s`. Once engaged, the autopilot leaving
/// the mode or disarming (its failsafe, an operator) ends the session: it
/// is never asked back without `engage`.
///
/// A pure class: time (the autopilot's clock) is passed in, and the
/// messages to send are returned.

#include <optional>
#include <string>
#include <vector>

#include "aerie/companion/autopilot_view.hpp"
#include "aerie/mavlink/command_client.hpp"
#include "aerie/mavlink/flight_modes.hpp"
#include "aerie/msgs/trajectory_point.hpp"

namespace aerie::companion {

struct OffboardParams {
  friend bool operator==(const OffboardParams&, const OffboardParams&) = default;
  double setpoint_rate_hz = 20.0;         ///< PX4 asks for more than 2 Hz
  double stream_before_offboard_s = 1.5;  ///< PX4 asks for more than 1 s
  double retry_after_refusal_s = 2.0;
  /// An accepted mode or arming the autopilot's heartbeat does not show
  /// this long after the answer did not happen (3 heartbeats at PX4's 1 Hz).
  double confirm_timeout_s = 3.0;
  /// ArduPilot: MAV_CMD_NAV_TAKEOFF's altitude above home [m].
  double takeoff_altitude_m = 1.0;
  mavlink::CommandClientParams commands;
};

enum class OffboardPhase {
  kIdle,       ///< not asked to engage (setpoints still stream while there is a reference)
  kStreaming,  ///< proving the stream before the switch
  kSwitching,  ///< OFFBOARD (GUIDED) asked for
  kArming,     ///< arming asked for
  kTakingOff,  ///< ArduPilot: NAV_TAKEOFF asked for
  kEngaged,    ///< armed in OFFBOARD (GUIDED, taken off), flying the setpoints
  kRefused,    ///< the autopilot said no; asked again after a while
  kEnded,      ///< the autopilot left OFFBOARD or disarmed after engaging
};
[[nodiscard]] const char* to_string(OffboardPhase p);

class OffboardSession {
 public:
  /// `firmware`: whose rules; `self`: the companion's endpoint;
  /// `autopilot`: the one it controls.
  OffboardSession(OffboardParams p, mavlink::Autopilot firmware, mavlink::Endpoint self,
                  mavlink::Endpoint autopilot);

  /// The reference to stream from now on (the guidance group's, in ENU).
  void set_reference(const msgs::TrajectoryPoint& r) { reference_ = r; }
  /// Starts the entry sequence (stream, OFFBOARD, arm).
  void engage(Timestamp now);
  /// Asks for AUTO.LAND or LAND (the autopilot lands where it is).
  void land(Timestamp now);
  /// Asks to disarm; `force` also in the air (21196, PX4's and ArduPilot's).
  void disarm(Timestamp now, bool force = false);
  /// Stops the entry sequence where it is, asking nothing of the autopilot.
  void cancel() {
    if (phase_ != OffboardPhase::kEnded) phase_ = OffboardPhase::kIdle;
  }
  /// Stops streaming setpoints (the autopilot's offboard-loss failsafe follows).
  void stop_streaming() { reference_.reset(); }

  /// A COMMAND_ACK from `from`.
  void on_ack(Timestamp now, const mavlink::CommandAck& a, mavlink::Endpoint from) {
    commands_.on_ack(now, a, from);
  }
  /// Advances the sequence on what the autopilot reports; returns what to send.
  [[nodiscard]] std::vector<mavlink::Message> step(Timestamp now, const AutopilotView& view);

  [[nodiscard]] OffboardPhase phase() const { return phase_; }
  /// Why the autopilot said no, or why the session ended ("" if it did not).
  [[nodiscard]] const std::string& why() const { return why_; }
  [[nodiscard]] const mavlink::CommandClient& commands() const { return commands_; }

 private:
  void submit(Timestamp now, mavlink::MavCmd cmd, float p1, float p2 = 0, float p3 = 0,
              float p7 = 0);
  void ask_mode(Timestamp now, mavlink::FlightMode m);
  [[nodiscard]] const char* name(mavlink::FlightMode m) const {
    return mavlink::mode_name(firmware_, m);
  }
  void advance(Timestamp now, const AutopilotView& view);
  [[nodiscard]] std::optional<mavlink::CommandState> answer(mavlink::MavCmd cmd) const;
  void refused(Timestamp now, mavlink::MavCmd cmd, const char* what, const AutopilotView& view);
  /// True once `cmd` is accepted and `shown` (the heartbeat says it took
  /// effect); a refusal, no answer, or an accepted command not shown within
  /// confirm_timeout_s goes to kRefused.
  [[nodiscard]] bool confirmed(Timestamp now, mavlink::MavCmd cmd, const char* what, bool shown,
                               const AutopilotView& view);
  void to(OffboardPhase p, Timestamp now);

  OffboardParams p_;
  mavlink::Autopilot firmware_;
  mavlink::Endpoint self_, autopilot_;
  mavlink::CommandClient commands_;
  std::optional<msgs::TrajectoryPoint> reference_;
  OffboardPhase phase_ = OffboardPhase::kIdle;
  Timestamp phase_since_, next_setpoint_;
  std::optional<Timestamp> streaming_since_;
  std::string why_;
};

}  // namespace aerie::companion
