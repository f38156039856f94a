#pragma once
/// Rotation helpers in the conventions of docs/architecture.md ("Frames and
/// names"): Hamilton quaternions (Eigen, w x y z), `q_AB` rotates vectors
/// expressed in B into A, angles in radians. World W is ENU, body B is FLU,
/// so yaw is measured from east (x_W) counter-clockwise about z_W.

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace aerie::geometry {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kGravity = 9.80665;  // standard gravity [m/s^2]

[[nodiscard]] constexpr double deg_to_rad(double deg) {
  return deg * kPi / 180.0;
}
[[nodiscard]] constexpr double rad_to_deg(double rad) {
  return rad * 180.0 / kPi;
}

/// Wraps an angle to (-pi, pi].
[[nodiscard]] inline double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

/// The cross-product matrix: skew(a) * b == a.cross(b).
[[nodiscard]] inline Matrix3d skew(const Vector3d& a) {
  Matrix3d m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

/// Inverse of `skew` for the skew-symmetric part of `m`.
[[nodiscard]] inline Vector3d vee(const Matrix3d& m) {
  return 0.5 * Vector3d(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
}

/// Exponential map: the rotation by |phi| about phi/|phi|.
[[nodiscard]] inline Quaterniond quat_exp(const Vector3d& phi) {
  const double angle = phi.norm();
  if (angle < 1e-12) {
    // Second-order expansion keeps the map smooth through zero.
    return Quaterniond(1.0, 0.5 * phi.x(), 0.5 * phi.y(), 0.5 * phi.z()).normalized();
  }
  const double s = std::sin(0.5 * angle) / angle;
  return Quaterniond(std::cos(0.5 * angle), s * phi.x(), s * phi.y(), s * phi.z());
}

/// Logarithmic map: the rotation vector of `q` (angle in [0, pi]).
[[nodiscard]] inline Vector3d quat_log(const Quaterniond& q_in) {
  Quaterniond q = q_in.normalized();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Vector3d v = q.vec();
  const double sin_half = v.norm();
  if (sin_half < 1e-12) return 2.0 * v;
  const double angle = 2.0 * std::atan2(sin_half, q.w());
  return v * (angle / sin_half);
}

/// A rotation about z_W by `yaw`.
[[nodiscard]] inline Quaterniond quat_from_yaw(double yaw) {
  return Quaterniond(std::cos(0.5 * yaw), 0.0, 0.0, std::sin(0.5 * yaw));
}

/// Z-Y-X Euler angles: R = Rz(yaw) Ry(pitch) Rx(roll).
[[nodiscard]] inline Quaterniond quat_from_rpy(double roll, double pitch, double yaw) {
  return Quaterniond(Eigen::AngleAxisd(yaw, Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(pitch, Vector3d::UnitY()) *
                     Eigen::AngleAxisd(roll, Vector3d::UnitX()));
}

/// Z-Y-X Euler angles (roll, pitch, yaw) of `q_WB`.
[[nodiscard]] inline Vector3d rpy_of(const Quaterniond& q_WB) {
  const Matrix3d R = q_WB.normalized().toRotationMatrix();
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  return Vector3d(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

/// Heading of the body x axis projected on the horizontal plane (yaw of ZYX).
[[nodiscard]] inline double yaw_of(const Quaterniond& q_WB) {
  const Matrix3d R = q_WB.normalized().toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

/// Angle between the body z axis and the world vertical [rad].
[[nodiscard]] inline double tilt_of(const Quaterniond& q_WB) {
  const Vector3d z_B_in_W = q_WB.normalized() * Vector3d::UnitZ();
  return std::acos(std::clamp(z_B_in_W.z(), -1.0, 1.0));
}

/// Angle of the thrust direction of a mass-normalised thrust vector
/// `a + g e_z` from the vertical [rad].
[[nodiscard]] inline double tilt_of_thrust(const Vector3d& thrust_W) {
  return std::atan2(thrust_W.head<2>().norm(), thrust_W.z());
}

/// The attitude whose body z axis is `z_W` (unit) and whose Z-Y-X yaw is `yaw`:
/// body x is orthogonal to y_C = (-sin yaw, cos yaw, 0). Columns are the body
/// axes in W. Undefined when z_W is horizontal across the heading.
[[nodiscard]] inline Matrix3d attitude_from_z_and_yaw(const Vector3d& z_W, double yaw) {
  const Vector3d y_c(-std::sin(yaw), std::cos(yaw), 0.0);
  const Vector3d x = y_c.cross(z_W).normalized();
  Matrix3d R;
  R.col(0) = x;
  R.col(1) = z_W.cross(x);
  R.col(2) = z_W;
  return R;
}

/// The smallest rotation angle between two orientations [rad].
[[nodiscard]] inline double angle_between(const Quaterniond& a, const Quaterniond& b) {
  return quat_log(a.conjugate() * b).norm();
}

}  // namespace aerie::geometry
