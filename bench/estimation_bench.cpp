// State-estimation benchmarks (targets in docs/performance.md).

#include <benchmark/benchmark.h>

#include "aerie/estimation/estimator.hpp"

namespace {

namespace e = aerie::estimation;
using Eigen::Vector3d;

e::Ekf hovering_filter() {
  e::Ekf f(9.80665, e::ProcessNoise{});
  e::NavState x;
  x.p_WB = Vector3d(1, 2, 10);
  x.p_BG = Vector3d(0, 0, 0.12);
  f.reset(x, e::Covariance::Identity() * 0.01);
  return f;
}

// One IMU step of the 31-state filter: nominal state and covariance.
void BM_EkfPropagate(benchmark::State& state) {
  e::Ekf f = hovering_filter();
  const Vector3d w(0.01, -0.02, 0.005), a(0.1, -0.05, 9.81);
  for (auto _ : state) {
    f.propagate(w, a, 0.005);
    benchmark::DoNotOptimize(f.covariance().data());
  }
}
BENCHMARK(BM_EkfPropagate);

// One GPS position update (3-dof, gate, gain, covariance).
void BM_EkfGpsPositionUpdate(benchmark::State& state) {
  e::Ekf f = hovering_filter();
  const Eigen::Matrix3d R = Eigen::Vector3d(0.09, 0.09, 0.25).asDiagonal();
  const Vector3d p = f.state().p_WB + Vector3d(0, 0, 0.12);
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.update_gps_position(p, R, 1e9));
  }
}
BENCHMARK(BM_EkfGpsPositionUpdate);

// One GPS velocity update (horizontal and vertical, as the estimator fuses them).
void BM_EkfGpsVelocityUpdate(benchmark::State& state) {
  e::Ekf f = hovering_filter();
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity() * 0.0036;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.update_gps_velocity(Vector3d::Zero(), R, Vector3d::Zero(), 1e9,
                                                   e::VelocityAxes::kHorizontal));
    benchmark::DoNotOptimize(f.update_gps_velocity(Vector3d::Zero(), R, Vector3d::Zero(), 1e9,
                                                   e::VelocityAxes::kVertical));
  }
}
BENCHMARK(BM_EkfGpsVelocityUpdate);

// The estimator at the simulated vehicle's rates for one second: 200 IMU
// samples, 10 GPS fixes 50 ms late, 50 barometer samples 20 ms late, 50
// magnetometer samples 10 ms late -- every late one re-runs the filter from
// its own time.
void BM_EstimatorOneSecond(benchmark::State& state) {
  e::EstimatorParams p;
  p.gps_antenna_B = Vector3d(0, 0, 0.12);
  e::Site site;
  site.lat_deg = 34.2, site.lon_deg = -118.17, site.alt_m = 350;
  site.field_W_ut = Vector3d(4.9, 23.7, -40.3);
  site.home_p_WB = Vector3d::Zero();
  e::Estimator est(p, site);
  GeographicLib::LocalCartesian local(site.lat_deg, site.lon_deg, site.alt_m);
  aerie::Timestamp t;
  auto gps_at = [&](aerie::Timestamp ts) {
    aerie::msgs::GpsFix g;
    g.t = ts;
    g.fix = aerie::msgs::GpsFixType::kFix3d;
    local.Reverse(0, 0, 0.12, g.lat_deg, g.lon_deg, g.alt_m);
    return g;
  };
  auto imu_at = [&](aerie::Timestamp ts, int k) {
    aerie::msgs::ImuSample s;
    s.t = ts;
    s.w_B = Vector3d(1e-4 * (k % 7), -1e-4 * (k % 5), 0);  // never identical: not "stuck"
    s.f_B = Vector3d(0, 0, 9.80665);
    return s;
  };
  auto baro_at = [&](aerie::Timestamp ts) {
    aerie::msgs::BaroSample b;
    b.t = ts;
    b.pressure_pa = 101325.0 * std::pow(1.0 - 2.25577e-5 * 350.0, 5.25588);
    return b;
  };
  auto mag_at = [&](aerie::Timestamp ts) {
    aerie::msgs::MagSample m;
    m.t = ts;
    m.m_B_uT = site.field_W_ut + p.mag_hard_iron_ut;
    return m;
  };
  int k = 0;
  auto step = [&] {
    t += aerie::Duration::milliseconds(5);
    ++k;
    if (k % 20 == 0) est.add_gps(gps_at(t - aerie::Duration::milliseconds(50)));
    if (k % 4 == 0) est.add_baro(baro_at(t - aerie::Duration::milliseconds(20)));
    if (k % 4 == 2) est.add_mag(mag_at(t - aerie::Duration::milliseconds(10)));
    est.add_imu(imu_at(t, k));
  };
  for (int i = 0; i < 400; ++i) step();  // initialise and fill the history
  if (!est.initialised()) state.SkipWithError("the estimator did not initialise");
  for (auto _ : state) {
    for (int i = 0; i < 200; ++i) step();
    benchmark::DoNotOptimize(est.estimate());
  }
}
BENCHMARK(BM_EstimatorOneSecond)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
