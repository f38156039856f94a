#include "aerie/vision/camera_model.hpp"

#include <Eigen/LU>
#include <cmath>

namespace aerie::vision {

using Eigen::Vector2d;
using Eigen::Vector3d;

const char* to_string(Distortion d) {
  switch (d) {
    case Distortion::kNone:
      return "none";
    case Distortion::kFov:
      return "fov";
    case Distortion::kRadtan:
      return "radtan";
    case Distortion::kEquidistant:
      return "equidistant";
  }
  return "?";
}

CameraModel::CameraModel(int width, int height, double fu, double fv, double pu, double pv,
                         Distortion distortion, std::vector<double> coeffs)
    : width_(width),
      height_(height),
      fu_(fu),
      fv_(fv),
      pu_(pu),
      pv_(pv),
      distortion_(distortion),
      coeffs_(std::move(coeffs)) {}

Eigen::Matrix3d CameraModel::K() const {
  Eigen::Matrix3d k;
  k << fu_, 0, pu_, 0, fv_, pv_, 0, 0, 1;
  return k;
}

namespace {

// Equidistant: theta_d(theta).
double equidistant_theta_d(const std::vector<double>& k, double th) {
  const double t2 = th * th;
  return th * (1 + t2 * (k[0] + t2 * (k[1] + t2 * (k[2] + t2 * k[3]))));
}

}  // namespace

Vector2d CameraModel::distort(const Vector2d& x) const {
  switch (distortion_) {
    case Distortion::kNone:
      return x;
    case Distortion::kFov: {
      const double w = coeffs_[0];
      const double r = x.norm();
      const double t = 2.0 * std::tan(0.5 * w);
      // r_d / r -> t / w as r -> 0.
      const double factor = r < 1e-12 ? t / w : std::atan(r * t) / (w * r);
      return x * factor;
    }
    case Distortion::kRadtan: {
      const double k1 = coeffs_[0], k2 = coeffs_[1], p1 = coeffs_[2], p2 = coeffs_[3];
      const double xx = x.x(), yy = x.y();
      const double r2 = xx * xx + yy * yy;
      const double radial = 1.0 + r2 * (k1 + k2 * r2);
      return {xx * radial + 2.0 * p1 * xx * yy + p2 * (r2 + 2.0 * xx * xx),
              yy * radial + p1 * (r2 + 2.0 * yy * yy) + 2.0 * p2 * xx * yy};
    }
    case Distortion::kEquidistant: {
      const double r = x.norm();
      if (r < 1e-12) return x;
      const double th = std::atan(r);
      return x * (equidistant_theta_d(coeffs_, th) / r);
    }
  }
  return x;
}

Vector2d CameraModel::undistort(const Vector2d& x_d) const {
  switch (distortion_) {
    case Distortion::kNone:
      return x_d;
    case Distortion::kFov: {
      const double w = coeffs_[0];
      const double rd = x_d.norm();
      const double t = 2.0 * std::tan(0.5 * w);
      const double factor = rd < 1e-12 ? w / t : std::tan(rd * w) / (t * rd);
      return x_d * factor;
    }
    case Distortion::kRadtan: {
      // Newton's method on distort(x) = x_d, starting from x_d.
      Vector2d x = x_d;
      const double k1 = coeffs_[0], k2 = coeffs_[1], p1 = coeffs_[2], p2 = coeffs_[3];
      for (int it = 0; it < 30; ++it) {
        const Vector2d e = distort(x) - x_d;
        if (e.norm() < 1e-15) break;
        const double xx = x.x(), yy = x.y();
        const double r2 = xx * xx + yy * yy;
        const double radial = 1.0 + r2 * (k1 + k2 * r2);
        const double dradial = 2.0 * (k1 + 2.0 * k2 * r2);  // d radial / d (r2) * 2
        Eigen::Matrix2d J;
        J(0, 0) = radial + xx * dradial * xx + 2.0 * p1 * yy + 6.0 * p2 * xx;
        J(0, 1) = xx * dradial * yy + 2.0 * p1 * xx + 2.0 * p2 * yy;
        J(1, 0) = yy * dradial * xx + 2.0 * p1 * xx + 2.0 * p2 * yy;
        J(1, 1) = radial + yy * dradial * yy + 6.0 * p1 * yy + 2.0 * p2 * xx;
        x -= J.inverse() * e;
      }
      return x;
    }
    case Distortion::kEquidistant: {
      const double rd = x_d.norm();
      if (rd < 1e-12) return x_d;
      // Newton on theta_d(theta) = r_d.
      double th = rd;
      for (int it = 0; it < 30; ++it) {
        const double t2 = th * th;
        const auto& k = coeffs_;
        const double f = equidistant_theta_d(k, th) - rd;
        const double df = 1 + t2 * (3 * k[0] + t2 * (5 * k[1] + t2 * (7 * k[2] + t2 * 9 * k[3])));
        const double step = f / df;
        th -= step;
        if (std::abs(step) < 1e-15) break;
      }
      return x_d * (std::tan(th) / rd);
    }
  }
  return x_d;
}

std::optional<Vector2d> CameraModel::project(const Vector3d& p_C) const {
  if (p_C.z() <= 1e-9) return std::nullopt;
  const Vector2d x(p_C.x() / p_C.z(), p_C.y() / p_C.z());
  if (distortion_ == Distortion::kFov) {
    // Beyond the lens' validity the model folds back.
    if (std::atan(x.norm() * 2.0 * std::tan(0.5 * coeffs_[0])) >= 0.5 * M_PI) return std::nullopt;
  }
  const Vector2d d = distort(x);
  return Vector2d(fu_ * d.x() + pu_, fv_ * d.y() + pv_);
}

Vector3d CameraModel::unproject(const Vector2d& px) const {
  const Vector2d x_d((px.x() - pu_) / fu_, (px.y() - pv_) / fv_);
  const Vector2d x = undistort(x_d);
  return Vector3d(x.x(), x.y(), 1.0).normalized();
}

double CameraModel::horizontal_half_fov() const {
  const Vector3d ray = unproject(Vector2d(0.0, pv_));
  return std::acos(ray.z());
}

double CameraModel::vertical_half_fov() const {
  const Vector3d ray = unproject(Vector2d(pu_, 0.0));
  return std::acos(ray.z());
}

CameraModel CameraModel::rectified() const {
  return CameraModel(width_, height_, fu_, fv_, pu_, pv_, Distortion::kNone, {});
}

}  // namespace aerie::vision
