#pragma once
/// Camera files in the Kalibr camchain format (cam0 is used):
///
///   cam0:
///     camera_model: pinhole
///     distortion_model: fov            # fov | radtan | equidistant | none
///     distortion_coeffs: [0.92]
///     intrinsics: [fu, fv, pu, pv]
///     resolution: [752, 480]
///     T_cam_imu:                       # maps points of the IMU (= body) frame into C
///       - [r11, r12, r13, tx]
///       - [r21, r22, r23, ty]
///       - [r31, r32, r33, tz]
///       - [0, 0, 0, 1]
///     timeshift_cam_imu: 0.0           # optional, t_imu = t_cam + shift
///     rostopic: /cam0/image_raw        # optional, ignored
///
/// plus two aerie keys, both optional: `rate_hz` (frame rate) and
/// `latency_ms` (image timestamp to availability).

#include <string>

#include "aerie/core/params.hpp"
#include "aerie/core/result.hpp"
#include "aerie/geometry/pose.hpp"
#include "aerie/vision/camera_model.hpp"

namespace aerie::vision {

struct CameraConfig {
  CameraModel model;
  geometry::Pose T_BC;  ///< camera in the body frame (inverse of Kalibr's T_cam_imu)
  double timeshift_s = 0.0;
  double rate_hz = 10.0;
  double latency_s = 0.05;
};

[[nodiscard]] CameraConfig read_camera(const params::Reader& root);
[[nodiscard]] Result<CameraConfig> load_camera_file(const std::string& path);

}  // namespace aerie::vision
