#pragma once
/// The enumerations a companion computer and an autopilot use to arm,
/// disarm, take off and change mode: the MAV_CMD, MAV_RESULT, MAV_MODE_FLAG,
/// MAV_STATE and MAV_AUTOPILOT values of the MAVLink message definitions
/// (common.xml, minimal.xml). The flight modes themselves are each
/// autopilot's own (flight_modes.hpp).

#include <cstdint>
#include <optional>

namespace aerie::mavlink {

/// MAV_CMD
enum class MavCmd : uint16_t {
  kNavTakeoff = 22,           ///< param7 altitude above home [m] (ArduCopter's GUIDED takeoff)
  kDoSetMode = 176,           ///< param1 base mode, param2 custom (main) mode, param3 sub mode
  kComponentArmDisarm = 400,  ///< param1 1 arm, 0 disarm; param2 21196 forces it
  kSetMessageInterval = 511   ///< param1 message id, param2 interval [us] (-1 off, 0 default)
};
inline constexpr float kForceArmDisarm = 21196.0f;

/// MAV_RESULT
enum class MavResult : uint8_t {
  kAccepted = 0,
  kTemporarilyRejected = 1,
  kDenied = 2,
  kUnsupported = 3,
  kFailed = 4,
  kInProgress = 5
};

/// MAV_RESULT's name in common.xml, less its prefix.
[[nodiscard]] constexpr const char* to_string(MavResult r) {
  switch (r) {
    case MavResult::kAccepted:
      return "ACCEPTED";
    case MavResult::kTemporarilyRejected:
      return "TEMPORARILY_REJECTED";
    case MavResult::kDenied:
      return "DENIED";
    case MavResult::kUnsupported:
      return "UNSUPPORTED";
    case MavResult::kFailed:
      return "FAILED";
    case MavResult::kInProgress:
      return "IN_PROGRESS";
  }
  return "?";
}

/// MAV_MODE_FLAG bits of HEARTBEAT's base_mode.
inline constexpr uint8_t kModeFlagCustomModeEnabled = 1;
inline constexpr uint8_t kModeFlagGuidedEnabled = 8;
inline constexpr uint8_t kModeFlagStabilizeEnabled = 16;
inline constexpr uint8_t kModeFlagSafetyArmed = 128;

/// MAV_STATE
enum class MavState : uint8_t {
  kBoot = 1,
  kStandby = 3,
  kActive = 4,
  kCritical = 5,
  kEmergency = 6
};

/// MAV_TYPE_QUADROTOR, MAV_AUTOPILOT_PX4, MAV_AUTOPILOT_ARDUPILOTMEGA,
/// MAV_AUTOPILOT_INVALID, MAV_TYPE_ONBOARD_CONTROLLER.
inline constexpr uint8_t kTypeQuadrotor = 2;
inline constexpr uint8_t kAutopilotPx4 = 12;
inline constexpr uint8_t kAutopilotArduPilot = 3;
inline constexpr uint8_t kAutopilotInvalid = 8;
inline constexpr uint8_t kTypeOnboardController = 18;

}  // namespace aerie::mavlink
