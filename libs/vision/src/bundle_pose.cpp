#include "aerie/vision/bundle_pose.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "aerie/geometry/rotation.hpp"

namespace aerie::vision {

using Eigen::Vector3d;

BundlePoseParams BundlePoseParams::read(const params::Reader& r) {
  using params::Bounds;
  BundlePoseParams p;
  p.outlier_px = r.number("outlier_px", Bounds::positive());
  p.prior_cone_rad = r.number("prior_cone_rad", Bounds::open_closed(0.0, 3.14159));
  p.min_sigma_px = r.number("min_sigma_px", Bounds::positive());
  p.level_prior_sigma_rad = r.number("level_prior_sigma_rad", Bounds::closed(0.0, 1.0));
  p.pixel_sigma_px = r.number("pixel_sigma_px", Bounds::positive());
  r.finish();
  return p;
}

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

// Chooses among the PnP candidates: a candidate that reprojects clearly
// better (by kClearWin in squared error) wins; between candidates that
// reproject alike -- the planar ambiguity of small or distant tags -- the one
// whose pad normal is closest to the attitude prior wins. Candidates outside
// the prior cone or behind the camera are never taken. False if none is left.
constexpr double kClearWin = 4.0;

bool solve(const Correspondences& c, const cv::Mat& K, const Vector3d& up_C, double cone,
           cv::Mat& rvec, cv::Mat& tvec) {
  std::vector<cv::Mat> rvecs, tvecs;
  const int method = coplanar(c.object) ? cv::SOLVEPNP_IPPE : cv::SOLVEPNP_SQPNP;
  const int n = cv::solvePnPGeneric(c.object, c.image, K, cv::noArray(), rvecs, tvecs, false,
                                    static_cast<cv::SolvePnPMethod>(method));
  struct Candidate {
    int index;
    double error;  // sum of squared reprojection errors
    double angle;  // between the pad normal and the prior
  };
  std::vector<Candidate> cands;
  for (int i = 0; i < n; ++i) {
    const geometry::Pose T = to_pose(rvecs[i], tvecs[i]);
    if (T.p.z() <= 0.0) continue;  // the pad is in front of the camera
    const Vector3d normal_C = T.q * Vector3d::UnitZ();
    const double angle = std::acos(std::clamp(normal_C.dot(up_C), -1.0, 1.0));
    if (angle > cone) continue;
    double sum = 0.0;
    for (double v : residuals_sq(c, K, rvecs[i], tvecs[i])) sum += v;
    cands.push_back({i, sum, angle});
  }
  if (cands.empty()) return false;
  std::sort(cands.begin(), cands.end(),
            [](const auto& a, const auto& b) { return a.error < b.error; });
  Candidate pick = cands.front();
  const double floor_sq = 1e-6 * static_cast<double>(c.image.size());
  for (size_t k = 1; k < cands.size(); ++k) {
    const bool alike = cands[k].error < kClearWin * pick.error + floor_sq;
    if (alike && cands[k].angle < pick.angle) pick = cands[k];
  }
  rvec = rvecs[pick.index].clone();
  tvec = tvecs[pick.index].clone();
  cv::solvePnPRefineLM(c.object, c.image, K, cv::noArray(), rvec, tvec);
  return true;
}

// Gauss-Newton over (rotation perturbation on the left in C, translation)
// minimising reprojection errors / pixel_sigma plus, with a prior, the
// misalignment of the pad normal with up_C / prior_sigma. Returns the
// Jacobian of the last iteration's whitened residuals (for the covariance).
Eigen::MatrixXd refine_with_prior(const Correspondences& c, const CameraModel& pinhole,
                                  const Vector3d& up_C, const BundlePoseParams& p,
                                  geometry::Pose& T) {
  const size_t n = c.object.size();
  const bool prior = p.level_prior_sigma_rad > 0.0;
  const int m = static_cast<int>(2 * n) + (prior ? 2 : 0);
  // Two directions orthogonal to up_C measure the normal's misalignment.
  Vector3d a = up_C.unitOrthogonal();
  Vector3d b = up_C.cross(a);
  auto residuals = [&](const geometry::Pose& X) {
    Eigen::VectorXd r(m);
    for (size_t i = 0; i < n; ++i) {
      const Vector3d pc = X * Vector3d(c.object[i].x, c.object[i].y, c.object[i].z);
      const double u = pinhole.fu() * pc.x() / pc.z() + pinhole.pu();
      const double v = pinhole.fv() * pc.y() / pc.z() + pinhole.pv();
      r[2 * i] = (u - c.image[i].x) / p.pixel_sigma_px;
      r[2 * i + 1] = (v - c.image[i].y) / p.pixel_sigma_px;
    }
    if (prior) {
      const Vector3d normal = X.q * Vector3d::UnitZ();
      r[2 * n] = normal.dot(a) / p.level_prior_sigma_rad;
      r[2 * n + 1] = normal.dot(b) / p.level_prior_sigma_rad;
    }
    return r;
  };
  auto perturb = [](const geometry::Pose& X, const Eigen::Matrix<double, 6, 1>& d) {
    return geometry::Pose{(geometry::quat_exp(d.head<3>()) * X.q).normalized(), X.p + d.tail<3>()};
  };
  Eigen::MatrixXd J(m, 6);
  for (int it = 0; it < 8; ++it) {
    const Eigen::VectorXd r0 = residuals(T);
    for (int k = 0; k < 6; ++k) {
      Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Zero();
      const double h = k < 3 ? 1e-7 : 1e-7 * std::max(1.0, T.p.norm());
      d[k] = h;
      J.col(k) = (residuals(perturb(T, d)) - r0) / h;
    }
    const Eigen::Matrix<double, 6, 1> step = -(J.transpose() * J).ldlt().solve(J.transpose() * r0);
    T = perturb(T, step);
    if (step.norm() < 1e-10) break;
  }
  return J;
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
    BundlePoseParams refine = params;
    if (!up_C) refine.level_prior_sigma_rad = 0.0;  // no attitude: no level prior
    const Eigen::MatrixXd J = refine_with_prior(c, pinhole, up, refine, out.T_CP);
    // Reprojection residuals at the final pose.
    double sum = 0.0;
    for (size_t i = 0; i < c.object.size(); ++i) {
      const Vector3d pc = out.T_CP * Vector3d(c.object[i].x, c.object[i].y, c.object[i].z);
      const double du = pinhole.fu() * pc.x() / pc.z() + pinhole.pu() - c.image[i].x;
      const double dv = pinhole.fv() * pc.y() / pc.z() + pinhole.pv() - c.image[i].y;
      sum += du * du + dv * dv;
    }
    const double n_res = 2.0 * static_cast<double>(c.object.size());
    out.reprojection_rms_px = std::sqrt(sum / static_cast<double>(c.object.size()));
    const double dof = std::max(1.0, n_res - 6.0);
    const double sigma = std::max(std::sqrt(sum / dof), params.min_sigma_px);
    // J is whitened with the assumed pixel sigma; rescale to the observed one.
    const Eigen::Matrix<double, 6, 6> info = J.transpose() * J;
    const Eigen::Matrix<double, 6, 6> cov_rt =
        info.inverse() * (sigma * sigma) / (params.pixel_sigma_px * params.pixel_sigma_px);
    // Reorder (rotation, translation) to translation first.
    Eigen::Matrix<double, 6, 6> P;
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
