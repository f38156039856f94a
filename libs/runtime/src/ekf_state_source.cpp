#include "aerie/runtime/ekf_state_source.hpp"

#include <algorithm>

namespace aerie::runtime {

estimation::Site site_of(const sim::Scenario& scenario, const sim::VehicleModel& model) {
  estimation::Site s;
  s.home_p_WB = sim::Simulator::resting_on_pad(model, scenario.pad, 9.80665).p_WB;
  s.lat_deg = scenario.origin.lat_deg;
  s.lon_deg = scenario.origin.lon_deg;
  s.alt_m = scenario.origin.alt_m;
  s.field_W_ut = scenario.magnetic_field.field_W();
  return s;
}

namespace {

// A noise-free simulated IMU (`imu.noise_scale: 0`) repeats its output
// exactly while the vehicle rests, which the stuck-IMU test rightly takes for
// a failed sensor -- and the vehicle would never take off. For such an IMU
// the test means nothing, so it is switched off.
estimation::EstimatorParams for_the_simulated_imu(estimation::EstimatorParams p,
                                                  const sim::Simulator& sim) {
  if (sim.scenario().imu_noise_scale == 0.0) p.stuck_samples = 0;
  return p;
}

}  // namespace

EkfStateSource::EkfStateSource(sim::Simulator& sim, const estimation::EstimatorParams& params,
                               const estimation::Site& site)
    : sim_(sim), estimator_(for_the_simulated_imu(params, sim), site) {
  imu_.f_B = Eigen::Vector3d(0, 0, params.gravity_mps2);
}

void EkfStateSource::pump(Timestamp t) {
  if (t <= pumped_ && pumped_ != Timestamp{}) return;
  pumped_ = t;
  // The IMU first, so the state reaches the present; then the aiding
  // measurements, each fused at its own (earlier) sample time.
  for (const auto& s : sim_.take_imu(t)) {
    estimator_.add_imu(s);
    imu_ = s;
  }
  for (const auto& g : sim_.take_gps(t)) {
    estimator_.add_gps(g);
    if (g.fix == msgs::GpsFixType::kFix3d) gps_.emplace(g.t, estimator_.to_local(g));
  }
  for (const auto& b : sim_.take_baro(t)) estimator_.add_baro(b);
  for (const auto& m : sim_.take_mag(t)) estimator_.add_mag(m);
  estimator_.check(t);
}

msgs::StateEstimate EkfStateSource::estimate(Timestamp t) {
  pump(t);
  return estimator_.estimate();
}

}  // namespace aerie::runtime
