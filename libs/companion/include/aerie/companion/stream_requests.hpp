#pragma once
/// Asks the autopilot for the telemetry the companion reads, at the rates it
/// needs, with MAV_CMD_SET_MESSAGE_INTERVAL (common.xml: param1 the message
/// id, param2 the interval in microseconds). ArduPilot's stream groups
/// (SRn_*) do not carry ATTITUDE_QUATERNION or HIGHRES_IMU unless asked;
/// PX4's onboard link streams them and accepts the same request. One request
/// at a time (the command protocol has one command of each id in flight); a
/// refusal or no answer is kept and not asked again: the autopilot's own
/// rate stands, and an estimate that never comes keeps the vehicle on the
/// ground with that reason.
///
/// A pure class: time is passed in, and the commands to send are returned.

#include <string>
#include <vector>

#include "aerie/mavlink/command_client.hpp"

namespace aerie::companion {

/// One message and the rate it is wanted at.
struct StreamRate {
  uint32_t message_id = 0;
  double rate_hz = 0.0;
};

/// What the autopilot said to one request.
struct StreamAnswer {
  StreamRate asked;
  mavlink::CommandState state = mavlink::CommandState::kPending;
  mavlink::MavResult result = mavlink::MavResult::kAccepted;
};

class StreamRequests {
 public:
  StreamRequests(std::vector<StreamRate> rates, mavlink::CommandClientParams p,
                 mavlink::Endpoint self, mavlink::Endpoint autopilot);

  void on_ack(Timestamp now, const mavlink::CommandAck& a, mavlink::Endpoint from) {
    commands_.on_ack(now, a, from);
  }
  /// The request due now, once the one before has its answer.
  [[nodiscard]] std::vector<mavlink::CommandLong> step(Timestamp now);

  /// Every request answered (or given up on).
  [[nodiscard]] bool done() const { return next_ >= rates_.size() && !in_flight_; }
  [[nodiscard]] const std::vector<StreamAnswer>& answers() const { return answers_; }
  /// "ATTITUDE_QUATERNION (31) at 50 Hz: UNSUPPORTED" for each request not
  /// accepted, joined by "; " ("" when all were).
  [[nodiscard]] std::string refusals() const;

 private:
  std::vector<StreamRate> rates_;
  mavlink::Endpoint autopilot_;
  mavlink::CommandClient commands_;
  std::vector<StreamAnswer> answers_;
  size_t next_ = 0;
  bool in_flight_ = false;
};

}  // namespace aerie::companion
