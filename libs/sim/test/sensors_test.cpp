#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "aerie/sim/sensor_models.hpp"
#include "sim_test_support.hpp"

namespace {

using aerie::Rng;
using aerie::Timestamp;
using aerie::sim::GpsModel;
using aerie::sim::ImuModel;
using aerie::sim::ImuParams;
using Eigen::Vector3d;

// Overlapping Allan deviation of a rate signal sampled every dt, at cluster size m.
double allan_deviation(const std::vector<double>& x, double dt, size_t m) {
  // Integrate to angle, then sigma^2 = sum (th[k+2m] - 2 th[k+m] + th[k])^2 / (2 tau^2 (N - 2m)).
  std::vector<double> theta(x.size() + 1, 0.0);
  for (size_t i = 0; i < x.size(); ++i) theta[i + 1] = theta[i] + x[i] * dt;
  const double tau = static_cast<double>(m) * dt;
  double sum = 0.0;
  const size_t n = theta.size() - 2 * m;
  for (size_t k = 0; k < n; ++k) {
    const double d = theta[k + 2 * m] - 2.0 * theta[k + m] + theta[k];
    sum += d * d;
  }
  return std::sqrt(sum / (2.0 * tau * tau * static_cast<double>(n)));
}

TEST(ImuModel, AllanDeviationMatchesTheConfiguredDensities) {
  // White noise: sigma(tau) = N / sqrt(tau). Rate random walk (bias walk):
  // sigma(tau) = K sqrt(tau / 3). Both must come out within 10 %.
  const ImuParams p = aerie::sim::testing::default_vehicle().sensors.imu;
  ImuParams fast = p;  // white-noise part at the real rate
  ImuModel imu(fast, Rng(3));
  const double dt = 1.0 / p.rate_hz;
  std::vector<double> gx, ax;
  for (int k = 0; k < 200 * 600; ++k) {
    const auto s =
        imu.sample(Timestamp::from_seconds(k * dt), Vector3d::Zero(), Vector3d(0, 0, 9.81));
    gx.push_back(s.w_B.x());
    ax.push_back(s.f_B.x());
  }
  const size_t m = 20;  // tau = 0.1 s, white-noise dominated
  const double tau = static_cast<double>(m) * dt;
  EXPECT_NEAR(allan_deviation(gx, dt, m) * std::sqrt(tau) / p.gyro_noise_density, 1.0, 0.1);
  EXPECT_NEAR(allan_deviation(ax, dt, m) * std::sqrt(tau) / p.accel_noise_density, 1.0, 0.1);

  // Bias random walk over 40 hours, sampled at 10 Hz (the walk does not depend
  // on the rate; the white part is then removed with its known value).
  ImuParams slow = p;
  slow.rate_hz = 10.0;
  ImuModel walk(slow, Rng(4));
  std::vector<double> gz, az;
  const double dts = 0.1;
  for (int k = 0; k < 10 * 3600 * 40; ++k) {
    const auto s =
        walk.sample(Timestamp::from_seconds(k * dts), Vector3d::Zero(), Vector3d::Zero());
    gz.push_back(s.w_B.z());
    az.push_back(s.f_B.z());
  }
  const size_t ml = 3000;  // tau = 300 s
  const double tl = static_cast<double>(ml) * dts;
  auto k_est = [&](const std::vector<double>& x, double n_density) {
    const double s2 = std::pow(allan_deviation(x, dts, ml), 2) - n_density * n_density / tl;
    return std::sqrt(3.0 * s2 / tl);
  };
  EXPECT_NEAR(k_est(gz, p.gyro_noise_density) / p.gyro_bias_random_walk, 1.0, 0.1);
  EXPECT_NEAR(k_est(az, p.accel_noise_density) / p.accel_bias_random_walk, 1.0, 0.1);
}

TEST(GpsModel, DriftHasTheConfiguredCorrelationTimeAndSpread) {
  aerie::sim::GpsParams p = aerie::sim::testing::default_vehicle().sensors.gps;
  p.drift_tau_s = 20.0;
  GpsModel gps(p, Rng(9));
  const double dt = 1.0 / p.rate_hz;
  std::vector<double> x;
  for (int k = 0; k < 400000; ++k) {
    (void)gps.next_position_error(dt);
    x.push_back(gps.drift().x());
  }
  double var = 0.0;
  for (double v : x) var += v * v;
  var /= static_cast<double>(x.size());
  EXPECT_NEAR(std::sqrt(var) / p.drift_h_m, 1.0, 0.1);
  // Autocorrelation at lags of 0.5, 1 and 2 correlation times: exp(-lag / tau).
  for (double lag_tau : {0.5, 1.0, 2.0}) {
    const size_t lag = static_cast<size_t>(lag_tau * p.drift_tau_s / dt);
    double c = 0.0;
    for (size_t k = 0; k + lag < x.size(); ++k) c += x[k] * x[k + lag];
    c /= static_cast<double>(x.size() - lag) * var;
    EXPECT_NEAR(c, std::exp(-lag_tau), 0.05) << "lag " << lag_tau << " tau";
  }
}

TEST(BaroModel, IsaRoundTripAndNoise) {
  EXPECT_NEAR(aerie::sim::isa_pressure_pa(0.0), 101325.0, 1e-9);
  EXPECT_NEAR(aerie::sim::isa_altitude_m(aerie::sim::isa_pressure_pa(1234.5)), 1234.5, 1e-6);
  aerie::sim::BaroParams p = aerie::sim::testing::default_vehicle().sensors.baro;
  p.drift_m = 0.0;
  aerie::sim::BaroModel baro(p, Rng(2));
  double s2 = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double h = aerie::sim::isa_altitude_m(baro.sample(Timestamp{}, 400.0, 0.02).pressure_pa);
    s2 += (h - 400.0) * (h - 400.0);
  }
  EXPECT_NEAR(std::sqrt(s2 / n) / p.noise_m, 1.0, 0.05);
}

}  // namespace
