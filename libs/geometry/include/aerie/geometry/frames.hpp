#pragma once
/// Conversions between aerie's frames (world ENU, body FLU) and the frames
/// autopilots and logs use (navigation NED, body FRD). Convert at the edge of
/// the system, where data comes in, never inside algorithms.

#include "aerie/geometry/rotation.hpp"

namespace aerie::geometry {

/// A vector in NED (north, east, down) expressed in ENU (east, north, up); the
/// map is its own inverse.
[[nodiscard]] inline Vector3d ned_to_enu(const Vector3d& v_ned) {
  return {v_ned.y(), v_ned.x(), -v_ned.z()};
}
[[nodiscard]] inline Vector3d enu_to_ned(const Vector3d& v_enu) {
  return ned_to_enu(v_enu);
}

/// A vector in body FRD (forward, right, down) expressed in FLU; its own inverse.
[[nodiscard]] inline Vector3d frd_to_flu(const Vector3d& v_frd) {
  return {v_frd.x(), -v_frd.y(), -v_frd.z()};
}
[[nodiscard]] inline Vector3d flu_to_frd(const Vector3d& v_flu) {
  return frd_to_flu(v_flu);
}

/// q_ENU_FLU from an attitude q_NED_FRD: R_EF = R_EN * R_NF * R_FRD_FLU, where
/// both fixed maps are the 180-degree rotations above.
[[nodiscard]] inline Quaterniond ned_frd_to_enu_flu(const Quaterniond& q_NED_FRD) {
  // ENU<-NED: swap x,y and flip z = rotation by pi about (1,1,0)/sqrt2.
  const Quaterniond q_EN(0.0, std::sqrt(0.5), std::sqrt(0.5), 0.0);
  // FRD<-FLU: rotation by pi about x.
  const Quaterniond q_FRD_FLU(0.0, 1.0, 0.0, 0.0);
  return (q_EN * q_NED_FRD * q_FRD_FLU).normalized();
}

/// q_NED_FRD from q_ENU_FLU: both fixed maps are rotations by pi, each its
/// own inverse, so the same products undo the conversion above.
[[nodiscard]] inline Quaterniond enu_flu_to_ned_frd(const Quaterniond& q_ENU_FLU) {
  return ned_frd_to_enu_flu(q_ENU_FLU);
}

/// Compass heading (clockwise from north, as in NED) to ENU yaw (counter-clockwise
/// from east).
[[nodiscard]] inline double heading_to_enu_yaw(double heading) {
  return wrap_angle(kPi / 2.0 - heading);
}

}  // namespace aerie::geometry
