// Closed-loop benchmarks of the whole stack in SITL (targets in docs/performance.md).

#include <benchmark/benchmark.h>

#include "aerie/guidance/mission_file.hpp"
#include "aerie/runtime/fly.hpp"

namespace {

// `aerie fly` of the two-minute survey (takeoff, mission, return, landing):
// the real-time factor is the simulated time over the wall time per iteration.
// Argument 0: controllers on the simulator's true state; 1: on the EKF.
void BM_FlyTwoMinuteMission(benchmark::State& state) {
  aerie::runtime::FlyOptions options;
  options.state = state.range(0) == 0 ? aerie::runtime::StateSourceKind::kTruth
                                      : aerie::runtime::StateSourceKind::kEkf;
  const auto scenario =
      aerie::sim::load_scenario(AERIE_SOURCE_DIR "/config/scenarios/default.yaml").value();
  const auto vehicle = aerie::runtime::load_vehicle_config(scenario.vehicle_path).value();
  const auto mission =
      aerie::guidance::load_mission_file(AERIE_SOURCE_DIR "/config/missions/survey-2min.yaml")
          .value();
  double sim_s = 0.0;
  for (auto _ : state) {
    const auto r = aerie::runtime::fly(vehicle, scenario, mission, options).value();
    sim_s = r.sim_s;
    benchmark::DoNotOptimize(r.tracking_rms_m);
  }
  state.counters["sim_s"] = sim_s;
  state.counters["real_time_factor"] = benchmark::Counter(
      sim_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FlyTwoMinuteMission)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
