#pragma once
/// The vehicle file's `companion` section (docs/companion.md): how `aerie
/// vehicle` flies beside an autopilot. Which autopilot (PX4 under OFFBOARD;
/// ArduPilot under GUIDED), who it is on the link, and the timing of the
/// offboard entry and of the command protocol.

#include <cstdint>

#include "aerie/companion/offboard_session.hpp"
#include "aerie/core/params.hpp"

namespace aerie::companion {

struct CompanionParams {
  friend bool operator==(const CompanionParams&, const CompanionParams&) = default;
  mavlink::Autopilot autopilot = mavlink::Autopilot::kPx4;
  uint8_t autopilot_system_id = 1;     ///< MAV_SYS_ID
  uint8_t autopilot_component_id = 1;  ///< MAV_COMP_ID_AUTOPILOT1
  uint8_t own_component_id = 191;      ///< MAV_COMP_ID_ONBOARD_COMPUTER
  double heartbeat_hz = 1.0;           ///< the companion's own HEARTBEAT
  /// No heartbeat from the autopilot this long [s]: at the start, the
  /// autopilot was never found; later, it has gone silent. Either ends
  /// `aerie vehicle` with a failure (its clock has stopped with it).
  double connect_timeout_s = 60.0;
  double link_timeout_s = 10.0;
  /// The autopilot's estimate older than this [s] on its clock is invalid
  /// (PX4 stops sending LOCAL_POSITION_NED when its estimate fails).
  double estimate_timeout_s = 0.5;
  /// The companion's own pre-arm check: a navigation camera that has
  /// delivered no frame this long [s] keeps the vehicle on the ground.
  double camera_timeout_s = 2.0;
  /// The takeoff fails when the autopilot has not armed under offboard
  /// control this long after it was asked.
  double arm_timeout_s = 20.0;
  /// The telemetry rates asked of the autopilot (stream_requests.hpp), once
  /// it is heard: its estimate and raw IMU, and its landed state and battery.
  bool ask_rates = true;
  double state_rate_hz = 50.0;
  double status_rate_hz = 1.0;
  OffboardParams offboard;

  [[nodiscard]] static CompanionParams read(const params::Reader& section);
};

}  // namespace aerie::companion
