#include "aerie/runtime/pad_relocalisation.hpp"

namespace aerie::runtime {

using Eigen::Vector3d;

void relocalise_on_pad(estimation::Estimator& est, vision::PadFilter& pad_filter,
                       const Vector3d& surveyed_p_WP, const geometry::Pose& T_WB,
                       const vision::PadMeasurement& m) {
  const Vector3d p_WB = T_WB.p + (surveyed_p_WP - m.p_WP);
  const auto& P = est.ekf().covariance();
  const int th = estimation::idx::kTheta;
  const double tilt_var = 0.5 * (P(th, th) + P(th + 1, th + 1));
  const Eigen::Matrix3d R =
      m.covariance.topLeftCorner<3, 3>() +
      Eigen::Matrix3d::Identity() * tilt_var * (m.p_WP - T_WB.p).squaredNorm();
  const Vector3d before = est.ekf().state().p_WB;
  est.add_position(m.t, p_WB, R);
  pad_filter.shift(est.ekf().state().p_WB - before);
}

}  // namespace aerie::runtime
