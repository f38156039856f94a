#include "aerie/vision/pad_filter.hpp"

#include <cmath>

#include "aerie/geometry/rotation.hpp"

namespace aerie::vision {

using params::Bounds;

PadMeasurement pad_in_world(Timestamp t, const geometry::Pose& T_WB, const geometry::Pose& T_BC,
                            const BundlePose& bundle) {
  const geometry::Pose T_WC = T_WB * T_BC;
  const geometry::Pose T_WP = T_WC * bundle.T_CP;
  PadMeasurement m;
  m.t = t;
  m.p_WP = T_WP.p;
  m.yaw = geometry::yaw_of(T_WP.q);
  const Eigen::Matrix3d R_WC = T_WC.q.toRotationMatrix();
  m.covariance.setZero();
  m.covariance.topLeftCorner<3, 3>() =
      R_WC * bundle.covariance.topLeftCorner<3, 3>() * R_WC.transpose();
  // Yaw: the rotation uncertainty (about C's axes) seen about the world vertical.
  const Eigen::Vector3d z_in_C = R_WC.transpose() * Eigen::Vector3d::UnitZ();
  m.covariance(3, 3) = z_in_C.dot(bundle.covariance.bottomRightCorner<3, 3>() * z_in_C);
  const Eigen::Vector3d cross = R_WC * bundle.covariance.topRightCorner<3, 3>() * z_in_C;
  m.covariance.topRightCorner<3, 1>() = cross;
  m.covariance.bottomLeftCorner<1, 3>() = cross.transpose();
  return m;
}

PadFilterParams PadFilterParams::read(const params::Reader& r) {
  PadFilterParams p;
  p.forgetting = r.number("forgetting", Bounds::open_closed(0.5, 1.0));
  p.min_measurements = static_cast<int>(r.integer("min_measurements", Bounds::closed(1, 1000)));
  p.converged_position_m = r.number("converged_position_m", Bounds::positive());
  p.converged_yaw_rad = r.number("converged_yaw_rad", Bounds::positive());
  r.finish();
  return p;
}

void PadFilter::reset() {
  n_ = 0;
  P_.setIdentity();
}

void PadFilter::shift(const Eigen::Vector3d& d_W) {
  if (n_ > 0) p_WP_ += d_W;
}

void PadFilter::update(const PadMeasurement& m) {
  if (n_ == 0) {
    p_WP_ = m.p_WP;
    yaw_ = m.yaw;
    P_ = m.covariance;
    n_ = 1;
    return;
  }
  // RLS with forgetting: P <- P / lambda; K = P (P + R)^-1; x += K (z - x).
  const Eigen::Matrix4d Pp = P_ / p_.forgetting;
  const Eigen::Matrix4d K = Pp * (Pp + m.covariance).inverse();
  Eigen::Vector4d innovation;
  innovation.head<3>() = m.p_WP - p_WP_;
  innovation[3] = geometry::wrap_angle(m.yaw - yaw_);
  const Eigen::Vector4d dx = K * innovation;
  p_WP_ += dx.head<3>();
  yaw_ = geometry::wrap_angle(yaw_ + dx[3]);
  P_ = (Eigen::Matrix4d::Identity() - K) * Pp;
  P_ = 0.5 * (P_ + P_.transpose());
  ++n_;
}

geometry::Pose PadFilter::T_WP() const {
  return {geometry::quat_from_yaw(yaw_), p_WP_};
}

bool PadFilter::converged() const {
  return n_ >= p_.min_measurements && std::sqrt(P_(0, 0) + P_(1, 1)) < p_.converged_position_m &&
         std::sqrt(P_(3, 3)) < p_.converged_yaw_rad;
}

AlignedPose landing_alignment(const Eigen::Vector3d& p_WP, double yaw_WP,
                              const Eigen::Quaterniond& q_BC, double h_align) {
  const Eigen::Quaterniond q_PC_des(Eigen::AngleAxisd(geometry::kPi, Eigen::Vector3d::UnitX()));
  AlignedPose a;
  a.q_WB = (geometry::quat_from_yaw(yaw_WP) * q_PC_des * q_BC.conjugate()).normalized();
  a.p_WB = p_WP + (h_align - p_WP.z()) * Eigen::Vector3d::UnitZ();
  return a;
}

}  // namespace aerie::vision
