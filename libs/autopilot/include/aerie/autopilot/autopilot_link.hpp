#pragma once
/// The autopilot fixture's side of the MAVLink link: what arrives goes to
/// the Commander (setpoints, arming, modes; every COMMAND_LONG answered
/// with a COMMAND_ACK), and the autopilot's state goes out at fixed rates,
/// as PX4's onboard link streams it to a companion computer (HEARTBEAT,
/// ATTITUDE_QUATERNION, LOCAL_POSITION_NED, EXTENDED_SYS_STATE, BATTERY_STATUS,
/// STATUSTEXT for the commander's events), each message's rate as
/// MAV_CMD_SET_MESSAGE_INTERVAL last set it. It talks to whoever sent last
/// (the transport's udpin:// behaviour) and keeps no state of its own
/// beyond the latest setpoint and what is due when.

#include <optional>
#include <vector>

#include "aerie/autopilot/commander.hpp"
#include "aerie/mavlink/local_ned.hpp"
#include "aerie/mavlink/transport.hpp"
#include "aerie/msgs/state_estimate.hpp"

namespace aerie::autopilot {

struct AutopilotLinkParams {
  mavlink::Endpoint self{1, 1};  ///< PX4's autopilot: system 1, component 1
  double heartbeat_hz = 1.0;
  double state_hz = 50.0;  ///< attitude, local position and raw IMU, until asked otherwise
  double status_hz = 1.0;  ///< landed state and battery, until asked otherwise
};

/// What the autopilot reports at one instant.
struct AutopilotTelemetry {
  msgs::StateEstimate estimate;
  bool landed = true;
  double battery_v = 0.0;
  double battery_a = 0.0;
  double battery_remaining = -1.0;     ///< fraction, -1: unknown
  bool charging = false;               ///< on the charger, being charged
  std::optional<msgs::ImuSample> imu;  ///< the latest raw IMU sample (HIGHRES_IMU)
};

struct AutopilotLinkStats {
  uint64_t setpoints = 0;
  uint64_t setpoints_refused = 0;  ///< frames or combinations the fixture does not follow
  uint64_t commands = 0;
  uint64_t heartbeats_in = 0;
  uint64_t landing_targets =
      0;  ///< LANDING_TARGET heard (not flown: the fixture has no precision landing)
};

class AutopilotLink {
 public:
  AutopilotLink(mavlink::Transport& transport, Commander& commander, AutopilotLinkParams p);

  /// Reads what has arrived (waiting at most `timeout_ms`) and hands it on.
  /// `hold_yaw` is the heading a setpoint without yaw keeps.
  void receive(Timestamp now, const Preflight& preflight, double hold_yaw, int timeout_ms = 0);
  /// Sends what is due at `now`; returns the commander's events it
  /// announced (as STATUSTEXT).
  std::vector<CommanderEvent> send_due(Timestamp now, const AutopilotTelemetry& telemetry);

  /// The latest setpoint that could be followed.
  [[nodiscard]] const std::optional<msgs::TrajectoryPoint>& setpoint() const { return setpoint_; }
  [[nodiscard]] const AutopilotLinkStats& stats() const { return stats_; }
  [[nodiscard]] const mavlink::Parser& parser() const { return parser_; }

 private:
  // One periodic message and when it is next due (off: no period).
  struct Stream {
    uint32_t id;
    Duration default_period;
    std::optional<Duration> period;
    Timestamp next;
  };
  void handle(Timestamp now, const mavlink::Frame& f, const Preflight& preflight, double hold_yaw);
  [[nodiscard]] CommandOutcome set_interval(const mavlink::CommandLong& c);
  void send_stream(uint32_t id, uint32_t boot_ms, const AutopilotTelemetry& tm);
  void send(const mavlink::Message& m);
  [[nodiscard]] static uint32_t boot_ms(Timestamp now);

  mavlink::Transport& transport_;
  Commander& commander_;
  AutopilotLinkParams p_;
  mavlink::Parser parser_;
  uint8_t sequence_ = 0;
  std::optional<msgs::TrajectoryPoint> setpoint_;
  Timestamp next_heartbeat_;
  std::vector<Stream> streams_;
  AutopilotLinkStats stats_;
};

}  // namespace aerie::autopilot
