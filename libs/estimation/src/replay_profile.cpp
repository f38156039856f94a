#include "aerie/core/params.hpp"
#include "aerie/estimation/log_replay.hpp"
#include "aerie/geometry/vector_params.hpp"

namespace aerie::estimation {

using params::Bounds;

namespace {

ReplayNoise read_noise(const params::Reader& r) {
  ReplayNoise n;
  n.gyro_noise = r.number("gyro_noise_density", Bounds::positive());
  n.gyro_bias_walk = r.number("gyro_bias_random_walk", Bounds::positive());
  n.accel_noise = r.number("accel_noise_density", Bounds::positive());
  n.accel_bias_walk = r.number("accel_bias_random_walk", Bounds::positive());
  n.gps_antenna_B = geometry::read_vector3(r, "gps_antenna_offset_m", Bounds::closed(-1e3, 1e3));
  n.gps_noise_h_m = r.number("gps_noise_h_m", Bounds::positive());
  n.gps_noise_v_m = r.number("gps_noise_v_m", Bounds::positive());
  n.gps_velocity_noise_mps = r.number("gps_velocity_noise_h_mps", Bounds::positive());
  n.gps_velocity_noise_v_mps = r.number("gps_velocity_noise_v_mps", Bounds::positive());
  n.mag_noise = r.number("mag_noise", Bounds::positive());
  n.mag_hard_iron_ut = geometry::read_vector3(r, "mag_hard_iron_ut", Bounds::closed(-1e3, 1e3));
  n.mag_disturbance_ratio = r.number("mag_disturbance_ratio", Bounds::positive());
  r.finish();
  return n;
}

void read_options(const params::Reader& r, ReplayOptions& o) {
  o.fit_hard_iron = r.boolean("fit_hard_iron");
  o.glitch_rejection_s = r.number("glitch_rejection_s", Bounds::open_closed(0, 600));
  const params::Reader rest = r.section("rest");
  o.rest_gyro_radps = rest.number("gyro_radps", Bounds::positive());
  o.rest_accel_mps2 = rest.number("accel_mps2", Bounds::positive());
  o.rest_margin_s = rest.number("margin_s", Bounds::closed(0, 600));
  rest.finish();
  o.imu_consistency_window_s = r.number("imu_consistency_window_s", Bounds::open_closed(0, 600));
  r.finish();
}

}  // namespace

EstimatorParams ReplayNoise::applied_to(EstimatorParams p) const {
  p.process.gyro_noise = gyro_noise;
  p.process.accel_noise = accel_noise;
  p.process.gyro_bias_walk = gyro_bias_walk;
  p.process.accel_bias_walk = accel_bias_walk;
  p.gps_antenna_B = gps_antenna_B;
  p.mag_hard_iron_ut = mag_hard_iron_ut;
  p.mag_disturbance_ratio = mag_disturbance_ratio;
  p.gps_noise_h_m = gps_noise_h_m;
  p.gps_noise_v_m = gps_noise_v_m;
  p.gps_velocity_noise_mps = gps_velocity_noise_mps;
  p.gps_velocity_noise_v_mps = gps_velocity_noise_v_mps;
  p.mag_noise = mag_noise;
  return p;
}

Result<ReplayProfile> ReplayProfile::load(const std::string& path) {
  return params::load<ReplayProfile>(path, [](params::Reader& r) {
    ReplayProfile p;
    p.noise = read_noise(r.section("noise"));
    read_options(r.section("replay"), p.options);
    r.finish();
    return p;
  });
}

}  // namespace aerie::estimation
