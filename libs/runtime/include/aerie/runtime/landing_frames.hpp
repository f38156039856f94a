#pragma once
/// A scripted final approach rendered by the simulated camera: the frames a
/// landing gives the vision pipeline, without flying one. The vehicle holds
/// over the pad, then descends to just above it while it sways in the wind
/// (position and tilt) and turns slowly, one frame at the camera's rate. For
/// benchmarks and tests of the vision pipeline on a realistic sequence.

#include <opencv2/core.hpp>
#include <vector>

#include "aerie/core/timestamp.hpp"
#include "aerie/geometry/pose.hpp"
#include "aerie/runtime/vehicle_config.hpp"
#include "aerie/vision/tag_bundle.hpp"

namespace aerie::runtime {

struct LandingFrame {
  Timestamp t;
  geometry::Pose T_WB;  ///< the true vehicle pose at the exposure (pad at W's origin)
  cv::Mat raw;          ///< the distorted frame the camera delivers
};

struct LandingFramesParams {
  int frames = 150;             ///< at the camera's rate
  double start_height_m = 6.0;  ///< of the camera above the pad
  double end_height_m = 0.5;
  double hold_fraction = 0.2;  ///< of the frames held at the start height
  double sway_m = 0.3;         ///< amplitude of the horizontal sway
  double tilt_deg = 4.0;       ///< amplitude of roll and pitch
  double yaw_rate_degps = 3.0;
  uint64_t seed = 1;
};

[[nodiscard]] std::vector<LandingFrame> render_landing_frames(const VehicleConfig& vehicle,
                                                              const vision::TagBundle& bundle,
                                                              const LandingFramesParams& params);

}  // namespace aerie::runtime
