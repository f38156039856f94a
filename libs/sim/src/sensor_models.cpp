#include "aerie/sim/sensor_models.hpp"

#include <cmath>

#include "aerie/geometry/vector_params.hpp"

namespace aerie::sim {

using Eigen::Vector3d;
using params::Bounds;

namespace {

Vector3d normal3(Rng& rng) {
  return {rng.normal(), rng.normal(), rng.normal()};
}

double read_latency_s(const params::Reader& r) {
  // Up to a second: beyond that a sample is not a measurement of now.
  return r.number("latency_ms", Bounds::closed(0, 1000)) * 1e-3;
}

// One step of a first-order Gauss-Markov process with stationary std sigma.
double gauss_markov(double x, double sigma, double tau, double dt, Rng& rng) {
  const double a = std::exp(-dt / tau);
  return a * x + sigma * std::sqrt(1.0 - a * a) * rng.normal();
}

}  // namespace

ImuParams ImuParams::read(const params::Reader& r) {
  ImuParams p;
  // Up to 8 kHz, the fastest MEMS IMU output rates; every sample is a step
  // of the simulation (1 MHz had been accepted and never finished).
  p.rate_hz = r.number("rate_hz", Bounds::closed(1, 8000));
  p.latency_s = read_latency_s(r);
  p.gyro_noise_density = r.number("gyro_noise_density", Bounds::non_negative());
  p.gyro_bias_random_walk = r.number("gyro_bias_random_walk", Bounds::non_negative());
  p.gyro_turn_on_bias = r.number("gyro_turn_on_bias", Bounds::non_negative());
  p.accel_noise_density = r.number("accel_noise_density", Bounds::non_negative());
  p.accel_bias_random_walk = r.number("accel_bias_random_walk", Bounds::non_negative());
  p.accel_turn_on_bias = r.number("accel_turn_on_bias", Bounds::non_negative());
  r.finish();
  return p;
}

ImuModel::ImuModel(const ImuParams& p, Rng rng) : p_(p), rng_(std::move(rng)) {
  b_g_ = p_.gyro_turn_on_bias * p_.noise_scale * normal3(rng_);
  b_a_ = p_.accel_turn_on_bias * p_.noise_scale * normal3(rng_);
}

msgs::ImuSample ImuModel::sample(Timestamp t, const Vector3d& w_B, const Vector3d& f_B) {
  const double dt = 1.0 / p_.rate_hz;
  const double k = p_.noise_scale;
  // Discrete white noise: density / sqrt(dt). Bias: Gauss-Markov, exact
  // discretisation; its increments are q sqrt(dt) for dt << tau.
  const auto wander = [&](Vector3d& b, double q, double sigma) {
    if (sigma <= 0.0 || q <= 0.0) {
      b += k * q * std::sqrt(dt) * normal3(rng_);  // no bound given: a random walk
      return;
    }
    const double tau = 2.0 * sigma * sigma / (q * q);
    const double phi = std::exp(-dt / tau);
    b = phi * b + k * sigma * std::sqrt(1.0 - phi * phi) * normal3(rng_);
  };
  wander(b_g_, p_.gyro_bias_random_walk, p_.gyro_turn_on_bias);
  wander(b_a_, p_.accel_bias_random_walk, p_.accel_turn_on_bias);
  msgs::ImuSample s;
  s.t = t;
  s.w_B = w_B + b_g_ + k * p_.gyro_noise_density / std::sqrt(dt) * normal3(rng_);
  s.f_B = f_B + b_a_ + k * p_.accel_noise_density / std::sqrt(dt) * normal3(rng_);
  return s;
}

GpsParams GpsParams::read(const params::Reader& r) {
  GpsParams p;
  p.rate_hz = r.number("rate_hz", Bounds::closed(0.1, 100));
  p.latency_s = read_latency_s(r);
  p.antenna_B = geometry::read_vector3(r, "antenna_offset_m");
  p.white_h_m = r.number("white_noise_h_m", Bounds::non_negative());
  p.white_v_m = r.number("white_noise_v_m", Bounds::non_negative());
  p.drift_h_m = r.number("drift_h_m", Bounds::non_negative());
  p.drift_v_m = r.number("drift_v_m", Bounds::non_negative());
  p.drift_tau_s = r.number("drift_time_constant_s", Bounds::positive());
  p.velocity_noise_mps = r.number("velocity_noise_mps", Bounds::non_negative());
  r.finish();
  return p;
}

GpsModel::GpsModel(const GpsParams& p, Rng rng) : p_(p), rng_(std::move(rng)) {
  const double k = p_.noise_scale;
  drift_ = Vector3d(k * p_.drift_h_m * rng_.normal(), k * p_.drift_h_m * rng_.normal(),
                    k * p_.drift_v_m * rng_.normal());
}

Vector3d GpsModel::next_position_error(double dt) {
  const double k = p_.noise_scale;
  drift_.x() = gauss_markov(drift_.x(), k * p_.drift_h_m, p_.drift_tau_s, dt, rng_);
  drift_.y() = gauss_markov(drift_.y(), k * p_.drift_h_m, p_.drift_tau_s, dt, rng_);
  drift_.z() = gauss_markov(drift_.z(), k * p_.drift_v_m, p_.drift_tau_s, dt, rng_);
  const Vector3d white(k * p_.white_h_m * rng_.normal(), k * p_.white_h_m * rng_.normal(),
                       k * p_.white_v_m * rng_.normal());
  return drift_ + white;
}

Vector3d GpsModel::next_velocity_error() {
  return p_.noise_scale * p_.velocity_noise_mps * normal3(rng_);
}

BaroParams BaroParams::read(const params::Reader& r) {
  BaroParams p;
  p.rate_hz = r.number("rate_hz", Bounds::closed(0.1, 200));  // barometers: at most ~200 Hz
  p.latency_s = read_latency_s(r);
  p.noise_m = r.number("noise_m", Bounds::non_negative());
  p.drift_m = r.number("drift_m", Bounds::non_negative());
  p.drift_tau_s = r.number("drift_time_constant_s", Bounds::positive());
  r.finish();
  return p;
}

BaroModel::BaroModel(const BaroParams& p, Rng rng) : p_(p), rng_(std::move(rng)) {
  drift_ = p_.noise_scale * p_.drift_m * rng_.normal();
}

double isa_pressure_pa(double altitude_m) {
  // ISA troposphere: p = p0 (1 - L h / T0)^(g M / (R L)).
  return 101325.0 * std::pow(1.0 - 2.25577e-5 * altitude_m, 5.25588);
}

double isa_altitude_m(double pressure_pa) {
  return (1.0 - std::pow(pressure_pa / 101325.0, 1.0 / 5.25588)) / 2.25577e-5;
}

msgs::BaroSample BaroModel::sample(Timestamp t, double altitude_msl_m, double dt) {
  const double k = p_.noise_scale;
  drift_ = gauss_markov(drift_, k * p_.drift_m, p_.drift_tau_s, dt, rng_);
  msgs::BaroSample s;
  s.t = t;
  s.pressure_pa = isa_pressure_pa(altitude_msl_m + drift_ + k * p_.noise_m * rng_.normal());
  return s;
}

MagParams MagParams::read(const params::Reader& r) {
  MagParams p;
  p.rate_hz = r.number("rate_hz", Bounds::closed(0.1, 1000));  // magnetometers: at most ~1 kHz
  p.latency_s = read_latency_s(r);
  p.noise_ut = r.number("noise_ut", Bounds::non_negative());
  p.hard_iron_ut = geometry::read_vector3(r, "hard_iron_ut");
  r.finish();
  return p;
}

MagModel::MagModel(const MagParams& p, Rng rng) : p_(p), rng_(std::move(rng)) {}

msgs::MagSample MagModel::sample(Timestamp t, const Vector3d& field_B_ut) {
  msgs::MagSample s;
  s.t = t;
  s.m_B_uT = field_B_ut + p_.hard_iron_ut + p_.noise_scale * p_.noise_ut * normal3(rng_);
  return s;
}

RpmParams RpmParams::read(const params::Reader& r) {
  RpmParams p;
  p.rate_hz = r.number("rate_hz", Bounds::closed(1, 100));
  r.finish();
  return p;
}

PowerSensorParams PowerSensorParams::read(const params::Reader& r) {
  PowerSensorParams p;
  p.rate_hz = r.number("rate_hz", Bounds::closed(0.1, 1000));
  p.voltage_noise_v = r.number("voltage_noise_v", Bounds::non_negative());
  p.current_noise_a = r.number("current_noise_a", Bounds::non_negative());
  r.finish();
  return p;
}

SensorSuiteParams SensorSuiteParams::read(const params::Reader& r) {
  SensorSuiteParams s;
  s.imu = ImuParams::read(r.section("imu"));
  s.gps = GpsParams::read(r.section("gps"));
  s.baro = BaroParams::read(r.section("baro"));
  s.mag = MagParams::read(r.section("mag"));
  s.rpm = RpmParams::read(r.section("rpm"));
  s.power = PowerSensorParams::read(r.section("power"));
  r.finish();
  return s;
}

}  // namespace aerie::sim
