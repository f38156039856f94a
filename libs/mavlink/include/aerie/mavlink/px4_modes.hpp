#pragma once
/// The enumerations a companion computer and a PX4 autopilot use to arm,
/// disarm and change mode: the MAV_CMD, MAV_RESULT, MAV_MODE_FLAG and
/// MAV_STATE values of the MAVLink message definitions (common.xml,
/// minimal.xml), and PX4's own flight modes, which travel in HEARTBEAT's
/// `custom_mode` as main mode << 16 | sub mode << 24 (PX4's
/// px4_custom_mode.h; the same in DO_SET_MODE's param2 and param3).

#include <cstdint>
#include <optional>

namespace aerie::mavlink {

/// MAV_CMD
enum class MavCmd : uint16_t {
  kDoSetMode = 176,          ///< param1 base mode, param2 custom main mode, param3 sub mode
  kComponentArmDisarm = 400  ///< param1 1 arm, 0 disarm; param2 21196 forces it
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

/// MAV_TYPE_QUADROTOR, MAV_AUTOPILOT_PX4, MAV_TYPE_ONBOARD_CONTROLLER.
inline constexpr uint8_t kTypeQuadrotor = 2;
inline constexpr uint8_t kAutopilotPx4 = 12;
inline constexpr uint8_t kAutopilotInvalid = 8;
inline constexpr uint8_t kTypeOnboardController = 18;

/// PX4's main modes and the AUTO sub-modes aerie uses.
enum class Px4Main : uint8_t {
  kManual = 1,
  kAltitude = 2,
  kPosition = 3,
  kAuto = 4,
  kOffboard = 6
};
enum class Px4AutoSub : uint8_t { kLoiter = 3, kMission = 4, kReturn = 5, kLand = 6 };

/// A PX4 flight mode as aerie knows it.
enum class Px4Mode : uint8_t { kPosition, kOffboard, kHold, kLand, kReturn };

[[nodiscard]] constexpr uint32_t px4_custom_mode(Px4Mode m) {
  const auto pack = [](Px4Main main, uint8_t sub) {
    return static_cast<uint32_t>(main) << 16 | static_cast<uint32_t>(sub) << 24;
  };
  switch (m) {
    case Px4Mode::kPosition:
      return pack(Px4Main::kPosition, 0);
    case Px4Mode::kOffboard:
      return pack(Px4Main::kOffboard, 0);
    case Px4Mode::kHold:
      return pack(Px4Main::kAuto, static_cast<uint8_t>(Px4AutoSub::kLoiter));
    case Px4Mode::kLand:
      return pack(Px4Main::kAuto, static_cast<uint8_t>(Px4AutoSub::kLand));
    case Px4Mode::kReturn:
      return pack(Px4Main::kAuto, static_cast<uint8_t>(Px4AutoSub::kReturn));
  }
  return 0;
}

/// The mode of a main and sub mode (HEARTBEAT or DO_SET_MODE); empty for
/// one aerie does not know.
[[nodiscard]] constexpr std::optional<Px4Mode> px4_mode_of(uint8_t main, uint8_t sub) {
  for (Px4Mode m :
       {Px4Mode::kPosition, Px4Mode::kOffboard, Px4Mode::kHold, Px4Mode::kLand, Px4Mode::kReturn}) {
    const uint32_t c = px4_custom_mode(m);
    if (((c >> 16) & 0xFF) == main && ((c >> 24) & 0xFF) == sub) return m;
  }
  return std::nullopt;
}
[[nodiscard]] constexpr std::optional<Px4Mode> px4_mode_of(uint32_t custom_mode) {
  return px4_mode_of(static_cast<uint8_t>(custom_mode >> 16),
                     static_cast<uint8_t>(custom_mode >> 24));
}

[[nodiscard]] constexpr const char* to_string(Px4Mode m) {
  switch (m) {
    case Px4Mode::kPosition:
      return "POSCTL";
    case Px4Mode::kOffboard:
      return "OFFBOARD";
    case Px4Mode::kHold:
      return "AUTO.LOITER";
    case Px4Mode::kLand:
      return "AUTO.LAND";
    case Px4Mode::kReturn:
      return "AUTO.RTL";
  }
  return "?";
}

}  // namespace aerie::mavlink
