#pragma once
/// Landing bundle calibration (paper §4.1.1). A master tag lies where the
/// landing frame should be (its frame becomes the pad frame). In every image
/// in which the master and a bundle tag i are seen,
///   T_lt_i = T_cm^-1 T_ct_i
/// (camera-to-master and camera-to-tag poses from single-tag PnP). Over
/// hundreds of images these are combined per tag into the geometric median of
/// the positions (Weiszfeld's algorithm) and the mean attitude (Markley et al.,
/// "Averaging quaternions", JGCD 2007: the eigenvector of sum q q^T with the
/// largest eigenvalue), which are robust to the occasional bad detection.

#include <map>
#include <vector>

#include "aerie/core/result.hpp"
#include "aerie/vision/camera_model.hpp"
#include "aerie/vision/tag_bundle.hpp"
#include "aerie/vision/tag_detector.hpp"

namespace aerie::vision {

/// Geometric median of points (Weiszfeld iterations from the centroid).
[[nodiscard]] Eigen::Vector3d geometric_median(const std::vector<Eigen::Vector3d>& points);
/// Markley's mean of unit quaternions (sign-invariant).
[[nodiscard]] Eigen::Quaterniond mean_quaternion(const std::vector<Eigen::Quaterniond>& qs);

class BundleCalibrator {
 public:
  /// `layout` gives the ids and sizes of the tags (their poses are what is
  /// calibrated); `master_id` must be one of them.
  BundleCalibrator(TagBundle layout, int master_id);

  /// Adds one image's detections (pixels of the distortion-free `pinhole`).
  /// Returns false when the master tag is not in it.
  bool add(const std::vector<TagDetection>& detections, const CameraModel& pinhole);

  [[nodiscard]] int frames() const { return frames_; }
  [[nodiscard]] int observations(int id) const;

  /// The calibrated bundle: master at the origin; fails when a tag was never
  /// seen together with the master.
  [[nodiscard]] Result<TagBundle> solve() const;

 private:
  TagBundle layout_;
  int master_id_;
  int frames_ = 0;
  std::map<int, std::vector<geometry::Pose>> samples_;
};

}  // namespace aerie::vision
