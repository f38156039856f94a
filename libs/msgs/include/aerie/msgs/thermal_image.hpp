#pragma once

#include <cstdint>
#include <vector>

#include "aerie/core/timestamp.hpp"

namespace aerie::msgs {

/// One radiometric image from the payload's thermal camera, in the linear
/// temperature format of FLIR's A-series ("TLinear", high resolution): each
/// count is 0.01 K, so a pixel's temperature is counts / 100 kelvin.
struct ThermalImage {
  Timestamp t;  ///< the moment of capture
  int width_px = 0, height_px = 0;
  std::vector<uint16_t> counts;  ///< row-major, width_px * height_px
};

inline constexpr double kThermalKelvinPerCount = 0.01;

}  // namespace aerie::msgs
