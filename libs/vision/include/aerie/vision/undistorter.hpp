#pragma once
/// The radial undistorter of the paper's pipeline (§4.1, block diagram): the
/// distorted image -> the image a pinhole camera with calibration matrix K
/// would see, through one precomputed OpenCV `remap`.

#include <opencv2/core.hpp>

#include "aerie/vision/camera_model.hpp"
#include "aerie/vision/tag_detector.hpp"

namespace aerie::vision {

class Undistorter {
 public:
  /// Maps `raw` images to `target` (a distortion-free pinhole).
  Undistorter(const CameraModel& raw, const CameraModel& target);

  void undistort(const cv::Mat& raw, cv::Mat& pinhole) const;
  /// Only the pixels of `window` of the pinhole image, each exactly as the
  /// whole-image call gives it; `pinhole` is (re)allocated to the whole size,
  /// and what lies outside the window is left as it was.
  void undistort(const cv::Mat& raw, cv::Mat& pinhole, const cv::Rect& window) const;

  [[nodiscard]] const CameraModel& target() const { return target_; }
  /// True when a target pixel samples the raw image at least `margin_px`
  /// inside its border (near the border the undistorted image is filled in).
  [[nodiscard]] bool sees_raw(const Eigen::Vector2d& px, double margin_px) const;
  /// The detections whose every corner passes `sees_raw` (a tag cut by the
  /// raw image's edge has wrong corners).
  [[nodiscard]] std::vector<TagDetection> inside(std::vector<TagDetection> detections,
                                                 double margin_px = 3.0) const;
  /// The raw pixel each target pixel samples (for tests).
  [[nodiscard]] cv::Point2f source_of(int u, int v) const {
    return {map_x_.at<float>(v, u), map_y_.at<float>(v, u)};
  }

 private:
  CameraModel raw_, target_;
  cv::Mat map_x_, map_y_;           // float maps (exact, for inspection)
  cv::Mat map_fixed_, map_interp_;  // fixed-point maps (fast remap)
};

}  // namespace aerie::vision
