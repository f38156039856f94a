#pragma once
/// Rigid transforms. A `Pose` named `T_AB` holds `q_AB` and `p_AB` and maps
/// points expressed in B into A: x_A = q_AB * x_B + p_AB
/// (docs/architecture.md, "Frames and names").

#include "aerie/geometry/rotation.hpp"

namespace aerie::geometry {

struct Pose {
  Quaterniond q = Quaterniond::Identity();
  Vector3d p = Vector3d::Zero();

  [[nodiscard]] static Pose identity() { return {}; }

  /// x_A from x_B.
  [[nodiscard]] Vector3d operator*(const Vector3d& x_B) const { return q * x_B + p; }
  /// T_AC = T_AB * T_BC.
  [[nodiscard]] Pose operator*(const Pose& T_BC) const {
    return {(q * T_BC.q).normalized(), q * T_BC.p + p};
  }
  /// T_BA from T_AB.
  [[nodiscard]] Pose inverse() const {
    const Quaterniond qi = q.conjugate();
    return {qi, -(qi * p)};
  }
  [[nodiscard]] Eigen::Matrix4d matrix() const {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = q.toRotationMatrix();
    m.topRightCorner<3, 1>() = p;
    return m;
  }
};

}  // namespace aerie::geometry
