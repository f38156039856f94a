#pragma once
/// The flight modes aerie uses, and how each autopilot numbers and names
/// them. A companion computer and the autopilot fixture speak of a mode as a
/// FlightMode; on the wire it is the autopilot's own number:
///   - PX4: HEARTBEAT's `custom_mode` is main mode << 16 | sub mode << 24
///     (PX4's px4_custom_mode.h); DO_SET_MODE carries the main mode in
///     param2 and the sub mode in param3;
///   - ArduPilot (ArduCopter): `custom_mode` is the mode's number
///     (ArduCopter's Mode::Number, ardupilotmega.xml COPTER_MODE); DO_SET_MODE
///     carries it in param2.
/// In both, DO_SET_MODE's param1 has MAV_MODE_FLAG_CUSTOM_MODE_ENABLED set.

#include <cstdint>
#include <optional>

namespace aerie::mavlink {

/// Which autopilot firmware is on the other side of the link.
enum class Autopilot : uint8_t { kPx4, kArduPilot };
[[nodiscard]] const char* to_string(Autopilot a);  ///< "px4", "ardupilot"
/// HEARTBEAT's `autopilot` (MAV_AUTOPILOT) for each.
[[nodiscard]] uint8_t mav_autopilot(Autopilot a);
/// The firmware a HEARTBEAT's `autopilot` names, if aerie knows it.
[[nodiscard]] std::optional<Autopilot> autopilot_of(uint8_t mav_autopilot);

/// A flight mode as aerie knows it, whatever the autopilot.
enum class FlightMode : uint8_t {
  kPosition,  ///< the pilot's position mode: PX4 POSCTL, ArduCopter LOITER
  kOffboard,  ///< the companion flies: PX4 OFFBOARD, ArduCopter GUIDED
  kHold,      ///< hold where it is: PX4 AUTO.LOITER, ArduCopter BRAKE
  kLand,      ///< land where it is: PX4 AUTO.LAND, ArduCopter LAND
  kReturn,    ///< home and land there: PX4 AUTO.RTL, ArduCopter RTL
};
inline constexpr FlightMode kFlightModes[] = {FlightMode::kPosition, FlightMode::kOffboard,
                                              FlightMode::kHold, FlightMode::kLand,
                                              FlightMode::kReturn};

/// PX4's main modes and the AUTO sub-modes aerie uses.
enum class Px4Main : uint8_t {
  kManual = 1,
  kAltitude = 2,
  kPosition = 3,
  kAuto = 4,
  kOffboard = 6
};
enum class Px4AutoSub : uint8_t { kLoiter = 3, kMission = 4, kReturn = 5, kLand = 6 };

/// ArduCopter's mode numbers that aerie uses.
enum class CopterMode : uint8_t {
  kStabilize = 0,
  kGuided = 4,
  kLoiter = 5,
  kRtl = 6,
  kLand = 9,
  kBrake = 17
};

/// HEARTBEAT's `custom_mode` for `m` on autopilot `a`.
[[nodiscard]] uint32_t custom_mode(Autopilot a, FlightMode m);
/// The mode of a HEARTBEAT's `custom_mode`; empty for one aerie does not know.
[[nodiscard]] std::optional<FlightMode> flight_mode_of(Autopilot a, uint32_t custom_mode);

/// DO_SET_MODE's param1-param3 asking autopilot `a` for mode `m`.
struct SetModeParams {
  float base = 0, custom = 0, sub = 0;
};
[[nodiscard]] SetModeParams set_mode_params(Autopilot a, FlightMode m);
/// The mode a DO_SET_MODE asks autopilot `a` for; empty when param1 lacks
/// the custom-mode flag, a parameter is no byte, or the mode is unknown.
[[nodiscard]] std::optional<FlightMode> requested_mode(Autopilot a, float param1, float param2,
                                                       float param3);

/// The mode's name as the autopilot's ground stations show it.
[[nodiscard]] const char* mode_name(Autopilot a, FlightMode m);

}  // namespace aerie::mavlink
