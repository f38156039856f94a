#include "aerie/runtime/ekf_state_source.hpp"

namespace aerie::runtime {

EkfStateSource::EkfStateSource(vehicle::Vehicle& vehicle, const estimation::EstimatorParams& params,
                               const estimation::Site& site)
    : vehicle_(vehicle), estimator_(params, site) {
  imu_.f_B = Eigen::Vector3d(0, 0, params.gravity_mps2);
}

void EkfStateSource::pump(Timestamp t) {
  if (t <= pumped_ && pumped_ != Timestamp{}) return;
  pumped_ = t;
  // The IMU first, so the state reaches the present; then the aiding
  // measurements, each fused at its own (earlier) sample time.
  for (const auto& s : vehicle_.take_imu(t)) {
    estimator_.add_imu(s);
    imu_ = s;
  }
  for (const auto& g : vehicle_.take_gps(t)) {
    estimator_.add_gps(g);
    if (g.fix != msgs::GpsFixType::kFix3d) continue;
    gps_.emplace(g.t, estimator_.to_local(g));
    fix_ = g;
  }
  for (const auto& b : vehicle_.take_baro(t)) estimator_.add_baro(b);
  for (const auto& m : vehicle_.take_mag(t)) estimator_.add_mag(m);
  estimator_.check(t);
}

msgs::StateEstimate EkfStateSource::estimate(Timestamp t) {
  pump(t);
  return estimator_.estimate();
}

}  // namespace aerie::runtime
