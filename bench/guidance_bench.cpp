// Guidance benchmarks (targets in docs/performance.md).

#include <benchmark/benchmark.h>

#include "aerie/core/random.hpp"
#include "aerie/geometry/rotation.hpp"
#include "aerie/guidance/mission.hpp"
#include "aerie/guidance/transfer.hpp"
#include "aerie/runtime/vehicle_config.hpp"

namespace g = aerie::guidance;
using Eigen::Vector3d;

namespace {

// The default vehicle of config/vehicles/.
const aerie::runtime::VehicleConfig& vehicle() {
  static const aerie::runtime::VehicleConfig v =
      aerie::runtime::load_vehicle_config(AERIE_SOURCE_DIR "/config/vehicles/pelican.yaml").value();
  return v;
}

g::MissionSpec random_mission(int waypoints) {
  aerie::Rng rng(5);
  g::MissionSpec m;
  m.name = "bench";
  m.cruise_speed_mps = 2.0;
  m.corner_tolerance_m = 1.0;
  Vector3d p(0, 0, 10);
  for (int k = 0; k < waypoints; ++k) {
    m.waypoints.push_back({p, k % 10 == 5 ? 2.0 : 0.0, {}});
    // Legs of 20-40 m turning by up to 90 degrees keep every corner feasible.
    const double heading = 0.5 * aerie::geometry::kPi * rng.uniform(-1.0, 1.0) + k;
    p += rng.uniform(20.0, 40.0) * Vector3d(std::cos(heading), std::sin(heading), 0.0);
  }
  return m;
}

void BM_BuildTransfer(benchmark::State& state) {
  aerie::msgs::TrajectoryPoint a, b;
  a.p_WB = Vector3d(0, 0, 5);
  a.v_WB = Vector3d(1, 0, 0);
  b.p_WB = Vector3d(10, 4, 7);
  b.yaw = 1.0;
  for (auto _ : state) {
    b.p_WB.x() += 1e-9;  // defeat hoisting
    benchmark::DoNotOptimize(g::make_transfer(a, b, 5.0));
  }
}
BENCHMARK(BM_BuildTransfer);

void BM_SampleMission(benchmark::State& state) {
  const g::Trajectory t =
      g::build_mission_trajectory(random_mission(100), vehicle().limits, vehicle().planner).value();
  double s = 0.0;
  const double step = t.duration() / 997.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(t.sample(s));
    s += step;
    if (s > t.duration()) s = 0.0;
  }
}
BENCHMARK(BM_SampleMission);

void BM_BuildMission(benchmark::State& state) {
  const g::MissionSpec m = random_mission(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    auto t = g::build_mission_trajectory(m, vehicle().limits, vehicle().planner);
    if (!t.ok()) state.SkipWithError(t.error().message.c_str());
    benchmark::DoNotOptimize(t);
  }
}
BENCHMARK(BM_BuildMission)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
