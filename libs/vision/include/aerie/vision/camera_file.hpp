#pragma once
/// Camera files in the Kalibr camchain format: one section per camera, cam0,
/// cam1, ... (Kalibr's camchain.yaml and camchain-imucam.yaml, see the wiki
/// page "Yaml formats" of ethz-asl/kalibr):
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
///     cam_overlaps: [1]                # optional, checked, otherwise unused
///     rostopic: /cam0/image_raw        # optional, ignored
///   cam1:
///     ...                              # as cam0, and optionally
///     T_cn_cnm1: [[...], ...]          # maps cam0's frame into cam1's
///
/// One camera is used, `cam0` unless a camera id says otherwise. Its IMU
/// extrinsics are its own T_cam_imu, or, where it has none, chained through
/// T_cn_cnm1 to the nearest earlier camera that has one. Every section is
/// read and checked, not only the one used. Two aerie keys, both optional:
/// `rate_hz` (frame rate) and `latency_ms` (image timestamp to availability).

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

/// The most cameras a camchain may hold.
inline constexpr int kMaxCameras = 16;

/// Reads the camchain `root` and returns the camera `camera_id` ("cam0", ...).
[[nodiscard]] CameraConfig read_camera(const params::Reader& root,
                                       const std::string& camera_id = "cam0");
[[nodiscard]] Result<CameraConfig> load_camera_file(const std::string& path,
                                                    const std::string& camera_id = "cam0");

}  // namespace aerie::vision
