#include "aerie/vision/bundle_pose.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

namespace aerie::vision {

using Eigen::Vector3d;

namespace {

struct Correspondences {
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  std::vector<int> tag_of_point;  // index into ids
  std::vector<int> ids;
};

cv::Mat camera_matrix(const CameraModel& m) {
  cv::Mat K;
  cv::eigen2cv(m.K(), K);
  return K;
}

geometry::Pose to_pose(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Eigen::Matrix3d r;
  cv::cv2eigen(R, r);
  return {Eigen::Quaterniond(r).normalized(),
          Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2))};
}

// Residuals of every point under (rvec, tvec).
std::vector<double> residuals_sq(const Correspondences& c, const cv::Mat& K, const cv::Mat& rvec,
                                 const cv::Mat& tvec) {
  std::vector<cv::Point2d> proj;
  cv::projectPoints(c.object, rvec, tvec, K, cv::noArray(), proj);
  std::vector<double> r(proj.size());
  for (size_t i = 0; i < proj.size(); ++i) {
    const cv::Point2d d = proj[i] - c.image[i];
    r[i] = d.dot(d);
  }
  return r;
}

bool coplanar(const std::vector<cv::Point3d>& pts) {
  for (const auto& p : pts) {
    if (std::abs(p.z - pts.front().z) > 1e-9) return false;
  }
  return true;
}

// Chooses among PnP candidates with the attitude prior; returns false if none.
bool solve(const Correspondences& c, const cv::Mat& K, const Vector3d& up_C, double cone,
           cv::Mat& rvec, cv::Mat& tvec) {
  std::vector<cv::Mat> rvecs, tvecs;
  const int method = coplanar(c.object) ? cv::SOLVEPNP_IPPE : cv::SOLVEPNP_SQPNP;
  const int n = cv::solvePnPGeneric(c.object, c.image, K, cv::noArray(), rvecs, tvecs, false,
                                    static_cast<cv::SolvePnPMethod>(method));
  double best = std::numeric_limits<double>::infinity();
  bool found = false;
  for (int i = 0; i < n; ++i) {
    const geometry::Pose T = to_pose(rvecs[i], tvecs[i]);
    if (T.p.z() <= 0.0) continue;  // the pad is in front of the camera
    const Vector3d normal_C = T.q * Vector3d::UnitZ();
    if (std::acos(std::clamp(normal_C.dot(up_C), -1.0, 1.0)) > cone) continue;
    const auto r = residuals_sq(c, K, rvecs[i], tvecs[i]);
    double sum = 0.0;
    for (double v : r) sum += v;
    if (sum < best) {
      best = sum;
      rvec = rvecs[i].clone();
      tvec = tvecs[i].clone();
      found = true;
    }
  }
  if (!found) return false;
  cv::solvePnPRefineLM(c.object, c.image, K, cv::noArray(), rvec, tvec);
  return true;
}

Correspondences gather(const TagBundle& bundle, const std::vector<TagDetection>& detections,
                       const std::vector<int>& skip) {
  Correspondences c;
  for (const auto& d : detections) {
    const BundleTag* tag = bundle.find(d.id);
    if (tag == nullptr || std::find(skip.begin(), skip.end(), d.id) != skip.end()) continue;
    if (std::find(c.ids.begin(), c.ids.end(), d.id) != c.ids.end()) continue;  // duplicate id
    const auto corners = tag->corners_P();
    for (int k = 0; k < 4; ++k) {
      c.object.emplace_back(corners[k].x(), corners[k].y(), corners[k].z());
      c.image.emplace_back(d.corners[k].x(), d.corners[k].y());
      c.tag_of_point.push_back(static_cast<int>(c.ids.size()));
    }
    c.ids.push_back(d.id);
  }
  return c;
}

}  // namespace

std::optional<BundlePose> estimate_bundle_pose(const TagBundle& bundle,
                                               const std::vector<TagDetection>& detections,
                                               const CameraModel& pinhole,
                                               const std::optional<Vector3d>& up_C,
                                               const BundlePoseParams& params) {
  const cv::Mat K = camera_matrix(pinhole);
  const Vector3d up = up_C.value_or(Vector3d(0, 0, -1)).normalized();
  std::vector<int> rejected;
  for (;;) {
    const Correspondences c = gather(bundle, detections, rejected);
    if (c.ids.empty()) return std::nullopt;
    cv::Mat rvec, tvec;
    if (!solve(c, K, up, params.prior_cone_rad, rvec, tvec)) return std::nullopt;
    const std::vector<double> r2 = residuals_sq(c, K, rvec, tvec);
    // Per-tag RMS; drop the worst tag if it is an outlier and others remain.
    std::vector<double> tag_sum(c.ids.size(), 0.0);
    for (size_t i = 0; i < r2.size(); ++i) tag_sum[c.tag_of_point[i]] += r2[i];
    size_t worst = 0;
    for (size_t t = 1; t < tag_sum.size(); ++t) {
      if (tag_sum[t] > tag_sum[worst]) worst = t;
    }
    if (c.ids.size() > 1 && std::sqrt(tag_sum[worst] / 4.0) > params.outlier_px) {
      rejected.push_back(c.ids[worst]);
      continue;
    }
    BundlePose out;
    out.T_CP = to_pose(rvec, tvec);
    out.ids = c.ids;
    out.rejected = rejected;
    double sum = 0.0;
    for (double v : r2) sum += v;
    const double n_res = 2.0 * static_cast<double>(r2.size());
    out.reprojection_rms_px = std::sqrt(sum / static_cast<double>(r2.size()));
    // Covariance from the reprojection Jacobian (columns: rvec, tvec, ...).
    std::vector<cv::Point2d> proj;
    cv::Mat J;
    cv::projectPoints(c.object, rvec, tvec, K, cv::noArray(), proj, J);
    Eigen::MatrixXd j;
    cv::cv2eigen(J.colRange(0, 6), j);
    const double dof = std::max(1.0, n_res - 6.0);
    const double sigma2 = std::max(sum / dof, params.min_sigma_px * params.min_sigma_px);
    const Eigen::Matrix<double, 6, 6> cov_rt = sigma2 * (j.transpose() * j).inverse();
    // Reorder to translation first.
    Eigen::Matrix<double, 6, 6> P = Eigen::Matrix<double, 6, 6>::Zero();
    P.topLeftCorner<3, 3>() = cov_rt.bottomRightCorner<3, 3>();
    P.bottomRightCorner<3, 3>() = cov_rt.topLeftCorner<3, 3>();
    P.topRightCorner<3, 3>() = cov_rt.bottomLeftCorner<3, 3>();
    P.bottomLeftCorner<3, 3>() = cov_rt.topRightCorner<3, 3>();
    out.covariance = P;
    return out;
  }
}

std::optional<geometry::Pose> estimate_tag_pose(const TagDetection& detection, double size_m,
                                                const CameraModel& pinhole,
                                                const std::optional<Vector3d>& up_C) {
  TagBundle single;
  single.tags.push_back(BundleTag{detection.id, size_m, geometry::Pose{}});
  const auto pose = estimate_bundle_pose(single, {detection}, pinhole, up_C);
  if (!pose) return std::nullopt;
  return pose->T_CP;
}

}  // namespace aerie::vision
