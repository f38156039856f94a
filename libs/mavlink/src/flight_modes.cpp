#include "aerie/mavlink/flight_modes.hpp"

#include <cmath>

#include "aerie/mavlink/commands.hpp"

namespace aerie::mavlink {

const char* to_string(Autopilot a) {
  return a == Autopilot::kPx4 ? "px4" : "ardupilot";
}

uint8_t mav_autopilot(Autopilot a) {
  return a == Autopilot::kPx4 ? kAutopilotPx4 : kAutopilotArduPilot;
}

std::optional<Autopilot> autopilot_of(uint8_t mav) {
  if (mav == kAutopilotPx4) return Autopilot::kPx4;
  if (mav == kAutopilotArduPilot) return Autopilot::kArduPilot;
  return std::nullopt;
}

namespace {

uint32_t px4_custom_mode(FlightMode m) {
  const auto pack = [](Px4Main main, Px4AutoSub sub) {
    return static_cast<uint32_t>(main) << 16 | static_cast<uint32_t>(sub) << 24;
  };
  switch (m) {
    case FlightMode::kPosition:
      return static_cast<uint32_t>(Px4Main::kPosition) << 16;
    case FlightMode::kOffboard:
      return static_cast<uint32_t>(Px4Main::kOffboard) << 16;
    case FlightMode::kHold:
      return pack(Px4Main::kAuto, Px4AutoSub::kLoiter);
    case FlightMode::kLand:
      return pack(Px4Main::kAuto, Px4AutoSub::kLand);
    case FlightMode::kReturn:
      return pack(Px4Main::kAuto, Px4AutoSub::kReturn);
  }
  return 0;
}

CopterMode copter_mode(FlightMode m) {
  switch (m) {
    case FlightMode::kPosition:
      return CopterMode::kLoiter;
    case FlightMode::kOffboard:
      return CopterMode::kGuided;
    case FlightMode::kHold:
      return CopterMode::kBrake;
    case FlightMode::kLand:
      return CopterMode::kLand;
    case FlightMode::kReturn:
      return CopterMode::kRtl;
  }
  return CopterMode::kStabilize;
}

// A float parameter from the wire as a byte; anything else is none.
std::optional<uint8_t> as_byte(float v) {
  if (!std::isfinite(v) || v < 0.0f || v > 255.0f || v != std::floor(v)) return std::nullopt;
  return static_cast<uint8_t>(v);
}

}  // namespace

uint32_t custom_mode(Autopilot a, FlightMode m) {
  return a == Autopilot::kPx4 ? px4_custom_mode(m) : static_cast<uint32_t>(copter_mode(m));
}

std::optional<FlightMode> flight_mode_of(Autopilot a, uint32_t c) {
  for (FlightMode m : kFlightModes)
    if (custom_mode(a, m) == c) return m;
  return std::nullopt;
}

SetModeParams set_mode_params(Autopilot a, FlightMode m) {
  const uint32_t c = custom_mode(a, m);
  const auto base = static_cast<float>(kModeFlagCustomModeEnabled);
  if (a == Autopilot::kArduPilot) return {base, static_cast<float>(c), 0.0f};
  return {base, static_cast<float>((c >> 16) & 0xFF), static_cast<float>((c >> 24) & 0xFF)};
}

std::optional<FlightMode> requested_mode(Autopilot a, float param1, float param2, float param3) {
  const auto base = as_byte(param1), custom = as_byte(param2);
  if (!base || !custom || (*base & kModeFlagCustomModeEnabled) == 0) return std::nullopt;
  if (a == Autopilot::kArduPilot) return flight_mode_of(a, *custom);
  const auto sub = as_byte(param3);
  if (!sub) return std::nullopt;
  return flight_mode_of(a, uint32_t{*custom} << 16 | uint32_t{*sub} << 24);
}

const char* mode_name(Autopilot a, FlightMode m) {
  const bool px4 = a == Autopilot::kPx4;
  switch (m) {
    case FlightMode::kPosition:
      return px4 ? "POSCTL" : "LOITER";
    case FlightMode::kOffboard:
      return px4 ? "OFFBOARD" : "GUIDED";
    case FlightMode::kHold:
      return px4 ? "AUTO.LOITER" : "BRAKE";
    case FlightMode::kLand:
      return px4 ? "AUTO.LAND" : "LAND";
    case FlightMode::kReturn:
      return px4 ? "AUTO.RTL" : "RTL";
  }
  return "?";
}

}  // namespace aerie::mavlink
