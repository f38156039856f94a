// Closed-loop benchmarks of the whole stack in SITL (targets in docs/performance.md).

#include <benchmark/benchmark.h>

#include "aerie/guidance/mission_file.hpp"
#include "aerie/runtime/autonomy_run.hpp"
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

// `aerie sim` of a whole scenario: every flight on the EKF, every landing
// through rendered frames and the vision pipeline, the charging in between.
// The target (docs/performance.md) is for the 4 h outdoor scenario on one
// core: at least 200x real time, i.e. under 72 s.
void run_scenario(benchmark::State& state, const char* file) {
  const auto scenario = aerie::sim::load_scenario(std::string(AERIE_SOURCE_DIR "/config/scenarios/") + file).value();
  const auto vehicle = aerie::runtime::load_vehicle_config(scenario.vehicle_path).value();
  const auto mission = aerie::guidance::load_mission_file(scenario.mission_path).value();
  aerie::runtime::AutonomyRunOptions options;
  options.duration_s = scenario.duration->seconds();
  double sim_s = 0.0;
  int flights = 0;
  for (auto _ : state) {
    const auto r = aerie::runtime::run_autonomy(vehicle, scenario, mission, options).value();
    sim_s = r.sim_s;
    flights = static_cast<int>(r.flights.size());
    benchmark::DoNotOptimize(r.landing_error_2sigma_major_m);
  }
  state.counters["sim_s"] = sim_s;
  state.counters["flights"] = flights;
  state.counters["real_time_factor"] = benchmark::Counter(
      sim_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
void BM_SimOutdoor4h(benchmark::State& state) { run_scenario(state, "outdoor-4h.yaml"); }
void BM_SimFourFlights(benchmark::State& state) { run_scenario(state, "four-flights.yaml"); }
BENCHMARK(BM_SimOutdoor4h)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_SimFourFlights)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
