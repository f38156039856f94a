#pragma once
/// The landing bundle's pose from one image (paper §4.1): the corners of all
/// detected tags of the bundle go into one perspective-n-point solution.
///
///  1. Planar PnP (IPPE, Collins & Bartoli 2014, in OpenCV) gives the two
///     candidate poses of the planar two-fold ambiguity; the one kept is the
///     best-reprojecting candidate among those consistent with the attitude
///     prior (the pad normal must point at the camera within `prior_cone`), so
///     the pose does not flip when the tags are small and the two candidates
///     reproject almost equally well.
///  2. Levenberg-Marquardt refinement over all corners.
///  3. Outlier tags -- a tag whose corners reproject worse than `outlier_px`
///     (RMS) under the joint pose -- are dropped one at a time, worst first,
///     and the pose is solved again.
///  4. With an attitude prior: Gauss-Newton over all corners plus the
///     level-pad prior (see `level_prior_sigma_rad`).
///  5. Covariance: sigma^2 (J^T J)^-1 with J the (weighted) Jacobian of the
///     residuals and sigma^2 the reprojection residual variance (floored at
///     `min_sigma_px`).

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "aerie/core/params.hpp"
#include "aerie/geometry/pose.hpp"
#include "aerie/vision/camera_model.hpp"
#include "aerie/vision/tag_bundle.hpp"
#include "aerie/vision/tag_detector.hpp"

namespace aerie::vision {

struct BundlePoseParams {
  friend bool operator==(const BundlePoseParams&, const BundlePoseParams&) = default;
  double outlier_px = 3.0;
  double prior_cone_rad = 1.0;  ///< max angle between the pad normal and the prior
  double min_sigma_px = 0.2;
  /// When a prior up direction is given, the pad is known to be level: its
  /// normal is pulled towards the prior with this 1-sigma [rad] (the vehicle's
  /// attitude uncertainty). The tilt of a small, distant planar target is all
  /// but unobservable from its corners (its foreshortening drowns in pixel
  /// noise), and an unconstrained tilt error becomes a lateral error of
  /// distance x angle; the prior removes it. Zero disables the prior.
  double level_prior_sigma_rad = 0.02;
  /// Corner noise assumed when weighting the prior: the bitmap fit gives 0.02-0.05
  /// px on rendered frames, libapriltag 0.05-0.12 px on tags above 32 px.
  double pixel_sigma_px = 0.1;

  /// Reads the vehicle file's `vision.pose` section (finished).
  [[nodiscard]] static BundlePoseParams read(const params::Reader& r);
};

struct BundlePose {
  geometry::Pose T_CP;  ///< the pad in the camera frame
  /// Covariance of (p_CP, rotation vector of R_CP) [m, rad], translation first.
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity();
  double reprojection_rms_px = 0.0;
  std::vector<int> ids;       ///< tags used
  std::vector<int> rejected;  ///< bundle tags dropped as outliers
};

/// `detections` are in the pixels of the distortion-free `pinhole`. `up_C` is
/// the prior direction of the pad normal seen from the camera (the world's up
/// in C, from the vehicle attitude); without it the camera is assumed to face
/// down (up_C = -z_C).
[[nodiscard]] std::optional<BundlePose> estimate_bundle_pose(
    const TagBundle& bundle, const std::vector<TagDetection>& detections,
    const CameraModel& pinhole, const std::optional<Eigen::Vector3d>& up_C = std::nullopt,
    const BundlePoseParams& params = {});

/// The pose of one tag of size `size_m` in C from its four corners (the same
/// prior rule), for bundle calibration.
[[nodiscard]] std::optional<geometry::Pose> estimate_tag_pose(
    const TagDetection& detection, double size_m, const CameraModel& pinhole,
    const std::optional<Eigen::Vector3d>& up_C = std::nullopt);

}  // namespace aerie::vision
