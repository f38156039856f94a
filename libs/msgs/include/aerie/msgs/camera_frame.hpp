#pragma once

#include <opencv2/core.hpp>

#include "aerie/core/timestamp.hpp"

namespace aerie::msgs {

/// One raw (distorted) 8-bit grayscale image from the navigation camera.
struct CameraFrame {
  Timestamp t;    ///< middle of the exposure
  cv::Mat image;  ///< CV_8UC1, the camera's resolution
  double exposure_s = 0.0;
  double gain = 1.0;  ///< analog gain applied
};

}  // namespace aerie::msgs
