#include "aerie/guidance/flatness.hpp"

#include <cmath>

namespace aerie::guidance {

using Eigen::Vector3d;

FlatState flat_state(const msgs::TrajectoryPoint& ref, double gravity_mps2) {
  FlatState out;
  const Vector3d t = ref.a_WB + Vector3d(0, 0, gravity_mps2);
  const double c = t.norm();
  out.thrust_mps2 = c;
  if (c < 1e-9) return out;  // free fall: attitude undefined, keep level
  const Vector3d z = t / c;
  // d/dt (t/|t|) = (I - z z^T) j / |t|
  const Vector3d z_dot = (ref.j_WB - z.dot(ref.j_WB) * z) / c;

  // Z-Y-X heading: x_B lies in the vertical plane of the heading, i.e. it is
  // orthogonal to y_C = (-sin yaw, cos yaw, 0).
  const Vector3d y_c(-std::sin(ref.yaw), std::cos(ref.yaw), 0.0);
  const Vector3d y_c_dot = -ref.yaw_rate * Vector3d(std::cos(ref.yaw), std::sin(ref.yaw), 0.0);
  const Vector3d m = y_c.cross(z);
  const double m_norm = m.norm();
  if (m_norm < 1e-9) return out;  // thrust horizontal across the heading: singular
  const Vector3d x = m / m_norm;
  const Vector3d m_dot = y_c_dot.cross(z) + y_c.cross(z_dot);
  const Vector3d x_dot = (m_dot - x.dot(m_dot) * x) / m_norm;
  const Vector3d y = z.cross(x);
  const Vector3d y_dot = z_dot.cross(x) + z.cross(x_dot);

  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  out.q_WB = Eigen::Quaterniond(R).normalized();
  // R^T R_dot = [w]x  =>  w_x = z.y_dot, w_y = x.z_dot, w_z = y.x_dot.
  out.w_WB_B = Vector3d(z.dot(y_dot), x.dot(z_dot), y.dot(x_dot));
  return out;
}

}  // namespace aerie::guidance
