#pragma once
/// The vision-based landing navigation pipeline of the paper's block diagram
/// (§4.1): distorted image -> undistortion to the pinhole K -> AprilTag
/// detection -> one PnP over all the bundle's tags -> pad pose in the world
/// (vehicle pose at the image time) -> RLS filter of pad position and yaw.

#include <optional>

#include "aerie/core/params.hpp"
#include "aerie/vision/bundle_pose.hpp"
#include "aerie/vision/camera_file.hpp"
#include "aerie/vision/pad_filter.hpp"
#include "aerie/vision/tag_bundle.hpp"
#include "aerie/vision/tag_detector.hpp"
#include "aerie/vision/tag_tracker.hpp"
#include "aerie/vision/undistorter.hpp"

namespace aerie::vision {

struct LandingVisionParams {
  friend bool operator==(const LandingVisionParams&, const LandingVisionParams&) = default;
  DetectorParams detector;
  BundlePoseParams pose;
  PadFilterParams filter;
  TrackingParams tracking;

  /// Reads the vehicle file's `vision` section (finished).
  [[nodiscard]] static LandingVisionParams read(const params::Reader& r);
};

struct FrameResult {
  std::vector<TagDetection> detections;  ///< in rectified (pinhole) pixels
  std::optional<BundlePose> bundle;
  std::optional<PadMeasurement> measurement;  ///< when the vehicle pose was known
  /// Searched in windows around the predicted tags only (TagTracker), not
  /// the whole frame.
  bool tracked = false;
};

class LandingVision {
 public:
  LandingVision(const CameraConfig& camera, const TagBundle& bundle,
                const LandingVisionParams& params);

  /// Processes one raw frame exposed at `t`; `T_WB` is the vehicle pose at
  /// that time (from a pose buffer). Feeds the filter with the measurement.
  /// Only the part of the frame the tracker searches is undistorted.
  FrameResult process(const cv::Mat& raw, Timestamp t, const std::optional<geometry::Pose>& T_WB);

  [[nodiscard]] PadFilter& filter() { return filter_; }
  [[nodiscard]] const PadFilter& filter() const { return filter_; }
  [[nodiscard]] const CameraConfig& camera() const { return camera_; }
  [[nodiscard]] const CameraModel& pinhole() const { return undistorter_.target(); }
  [[nodiscard]] const TagBundle& bundle() const { return bundle_; }
  [[nodiscard]] const TagDetector& detector() const { return detector_; }
  [[nodiscard]] const Undistorter& undistorter() const { return undistorter_; }

 private:
  // The tags of one raw frame: in the tracker's windows, or in the whole
  // frame when it plans so or the windows miss a tag they should hold.
  std::vector<TagDetection> detect(const cv::Mat& raw, const std::optional<geometry::Pose>& T_WB,
                                   bool& tracked);

  CameraConfig camera_;
  TagBundle bundle_;
  LandingVisionParams params_;
  Undistorter undistorter_;
  TagDetector detector_;
  PadFilter filter_;
  TagTracker tracker_;
  cv::Mat pinhole_image_;
};

}  // namespace aerie::vision
