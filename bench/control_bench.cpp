// Control benchmarks (targets in docs/performance.md).

#include <benchmark/benchmark.h>

#include "aerie/control/flight_controller.hpp"
#include "aerie/core/params.hpp"
#include "aerie/geometry/rotation.hpp"

namespace {

// One full step of the cascade: translation + attitude + body rate + mixer.
void BM_FullControllerStep(benchmark::State& state) {
  const auto p = aerie::control::ControlParams::read(
      aerie::params::Reader::from_file(AERIE_SOURCE_DIR "/config/vehicles/pelican.yaml"),
      aerie::geometry::kGravity);
  aerie::control::FlightController fc(p);
  aerie::msgs::StateEstimate s;
  s.p_WB = Eigen::Vector3d(0, 0, 10);
  s.valid = true;
  fc.arm(s);
  aerie::msgs::TrajectoryPoint ref;
  ref.p_WB = Eigen::Vector3d(0.3, -0.2, 10.1);
  ref.v_WB = Eigen::Vector3d(1.0, 0.5, 0.0);
  ref.a_WB = Eigen::Vector3d(0.2, 0.0, 0.1);
  ref.yaw = 0.4;
  const Eigen::Vector3d w_ff(0.01, -0.02, 0.0);
  aerie::Timestamp t;
  for (auto _ : state) {
    t += aerie::Duration::milliseconds(2);
    s.p_WB.x() += 1e-6;
    fc.translation_step(ref, w_ff, s, 0.01);
    fc.attitude_step(t, s.q_WB, 9.8);
    benchmark::DoNotOptimize(fc.rate_step(t, s.w_WB_B, s.rates_measured));
  }
}
BENCHMARK(BM_FullControllerStep);

}  // namespace

BENCHMARK_MAIN();
