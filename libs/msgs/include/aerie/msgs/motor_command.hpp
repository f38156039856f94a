#pragma once

#include <array>

#include "aerie/core/timestamp.hpp"

namespace aerie::msgs {

/// Rotor speed set-points for the electronic speed controllers [rad/s]. Zero on
/// every rotor means motors off.
struct MotorCommand {
  Timestamp t;
  std::array<double, 4> rotor_speed_radps{};

  [[nodiscard]] bool motors_off() const {
    for (const double w : rotor_speed_radps) {
      if (w > 0.0) return false;
    }
    return true;
  }
};

}  // namespace aerie::msgs
