#pragma once
/// What a companion computer knows of the autopilot beside it, read from its
/// telemetry (docs/mavlink.md, "Messages"): who it is (the first HEARTBEAT
/// from an autopilot), its mode and arming (HEARTBEAT), its estimate
/// (ODOMETRY once it has come, else LOCAL_POSITION_NED with
/// ATTITUDE_QUATERNION, back in ENU/FLU), its raw IMU (HIGHRES_IMU) and GPS
/// fix (GPS_RAW_INT), landed or not (EXTENDED_SYS_STATE), its battery
/// (BATTERY_STATUS) and what it says (STATUSTEXT). Its clock, the companion's
/// clock, is the latest `time_boot_ms`; the link's health is judged by the
/// wall clock, since a silent autopilot's clock stops too.

#include <optional>
#include <string>
#include <vector>

#include "aerie/core/timestamp.hpp"
#include "aerie/mavlink/codec.hpp"
#include "aerie/mavlink/commands.hpp"
#include "aerie/mavlink/flight_modes.hpp"
#include "aerie/mavlink/messages.hpp"
#include "aerie/msgs/sensors.hpp"
#include "aerie/msgs/state_estimate.hpp"

namespace aerie::companion {

struct AutopilotView {
  std::optional<mavlink::Endpoint> autopilot;  ///< whose heartbeats are followed
  /// Whose firmware its heartbeat says it runs (none: neither PX4 nor ArduPilot).
  std::optional<mavlink::Autopilot> firmware;
  std::optional<mavlink::FlightMode> mode;  ///< none: a mode this view does not know
  bool armed = false;
  std::optional<bool> landed;
  /// The autopilot's clock: its latest time_boot_ms.
  std::optional<Timestamp> clock;
  /// Valid once position and attitude have arrived; stamped with the older
  /// of the two (an autopilot whose estimate fails stops sending it).
  msgs::StateEstimate estimate;
  /// The latest raw IMU sample (HIGHRES_IMU, in FLU), if the autopilot sends it.
  std::optional<msgs::ImuSample> imu;
  /// GPS_RAW_INT's fix type (GPS_FIX_TYPE) and satellites, if it sends them.
  std::optional<uint8_t> gps_fix_type;
  std::optional<int> gps_satellites;
  std::optional<double> battery_v, battery_a, battery_remaining;
  bool charging = false;
  std::vector<std::string> texts;  ///< STATUSTEXT since the last `take_texts`
  uint64_t heartbeats = 0;
  std::optional<double> last_heartbeat_wall_s;
};

/// Folds the autopilot's messages into an AutopilotView.
class TelemetryReader {
 public:
  /// `wall_s`: the companion's monotonic wall clock when the message was read.
  void on_message(const mavlink::Message& m, mavlink::Endpoint from, double wall_s);
  [[nodiscard]] const AutopilotView& view() const { return view_; }
  /// No heartbeat for `timeout_s` of wall time (or none yet).
  [[nodiscard]] bool link_lost(double wall_s, double timeout_s) const;
  [[nodiscard]] std::vector<std::string> take_texts();

 private:
  void clock_to(uint32_t time_boot_ms);
  AutopilotView view_;
  std::optional<mavlink::LocalPositionNed> position_;
  std::optional<mavlink::AttitudeQuaternion> attitude_;
  bool odometry_ = false;  // an ODOMETRY has come: it is the estimate
};

}  // namespace aerie::companion
