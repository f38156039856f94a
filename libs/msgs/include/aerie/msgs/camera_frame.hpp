#pragma once

#include <cstdint>
#include <vector>

#include "aerie/core/timestamp.hpp"

namespace aerie::msgs {

/// An 8-bit grayscale image: row-major, `width_px` bytes a row, no padding.
struct GrayImage {
  int width_px = 0, height_px = 0;
  std::vector<uint8_t> pixels;  ///< width_px * height_px
  [[nodiscard]] bool empty() const { return pixels.empty(); }
  /// The pixel in column `u`, row `v` (both in range).
  [[nodiscard]] uint8_t at(int u, int v) const {
    return pixels[static_cast<size_t>(v) * static_cast<size_t>(width_px) + static_cast<size_t>(u)];
  }
};

/// One raw (distorted) image from the navigation camera.
struct CameraFrame {
  Timestamp t;      ///< middle of the exposure
  GrayImage image;  ///< the camera's resolution
  double exposure_s = 0.0;
  double gain = 1.0;  ///< analog gain applied
};

}  // namespace aerie::msgs
