#pragma once
/// Camera models (paper §4.1): a pinhole with one of three lens distortions,
/// in the conventions of Kalibr (the calibration tool whose files we read):
/// distortion acts on normalised image coordinates x = (X/Z, Y/Z) of a point in
/// the camera frame C (x right, y down, z along the optical axis), then the
/// intrinsics map to pixels, u = fu x_d + pu, v = fv y_d + pv.
///
///  - fov: the "ideal fish-eye" of Devernay & Faugeras ("Straight lines have to
///    be straight", MVA 2001): r_d = atan(2 r tan(w/2)) / w, one parameter w.
///  - radtan: radial-tangential (Brown-Conrady) k1, k2, p1, p2.
///  - equidistant: Kannala-Brandt, theta_d = theta (1 + k1 theta^2 + k2 theta^4
///    + k3 theta^6 + k4 theta^8), with theta the angle from the optical axis.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace aerie::vision {

enum class Distortion { kNone, kFov, kRadtan, kEquidistant };

[[nodiscard]] const char* to_string(Distortion d);

class CameraModel {
 public:
  CameraModel() = default;
  /// `coeffs`: none: {}, fov: {w}, radtan: {k1, k2, p1, p2}, equidistant: {k1..k4}.
  CameraModel(int width, int height, double fu, double fv, double pu, double pv,
              Distortion distortion, std::vector<double> coeffs);

  /// Pixel of a point in C; nullopt behind the camera or outside the lens model.
  [[nodiscard]] std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_C) const;
  /// Unit ray in C through a pixel.
  [[nodiscard]] Eigen::Vector3d unproject(const Eigen::Vector2d& px) const;

  /// Normalised undistorted -> distorted coordinates, and back.
  [[nodiscard]] Eigen::Vector2d distort(const Eigen::Vector2d& x) const;
  [[nodiscard]] Eigen::Vector2d undistort(const Eigen::Vector2d& x_d) const;

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] double fu() const { return fu_; }
  [[nodiscard]] double fv() const { return fv_; }
  [[nodiscard]] double pu() const { return pu_; }
  [[nodiscard]] double pv() const { return pv_; }
  [[nodiscard]] Distortion distortion() const { return distortion_; }
  [[nodiscard]] const std::vector<double>& coeffs() const { return coeffs_; }
  /// 3x3 intrinsic matrix K.
  [[nodiscard]] Eigen::Matrix3d K() const;
  /// Angle from the optical axis of the image's left/right edge at mid-height [rad].
  [[nodiscard]] double horizontal_half_fov() const;
  [[nodiscard]] double vertical_half_fov() const;

  /// A distortion-free pinhole of the same size whose focal length equals
  /// this camera's: the target of undistortion (it keeps the centre's
  /// resolution, and with it the detection range).
  [[nodiscard]] CameraModel rectified() const;

 private:
  int width_ = 0, height_ = 0;
  double fu_ = 1, fv_ = 1, pu_ = 0, pv_ = 0;
  Distortion distortion_ = Distortion::kNone;
  std::vector<double> coeffs_;
};

}  // namespace aerie::vision
