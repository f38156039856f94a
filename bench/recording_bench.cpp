// What recording costs (targets in docs/performance.md, "Recording").

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <vector>

#include "aerie/guidance/mission_file.hpp"
#include "aerie/mcap/writer.hpp"
#include "aerie/recording/flight_recorder.hpp"
#include "aerie/runtime/autonomy_run.hpp"

namespace {

namespace fs = std::filesystem;

// The 4 h outdoor run without and with `--record`, one after the other in
// each iteration, so that the ratio is measured side by side on a machine
// whose speed drifts; which goes first alternates from one repetition to
// the next. Argument: 1 with the camera images, 0 without.
void BM_SimOutdoor4hRecordingCost(benchmark::State& state) {
  const auto scenario =
      aerie::sim::load_scenario(AERIE_SOURCE_DIR "/config/scenarios/outdoor-4h.yaml").value();
  const auto vehicle = aerie::runtime::load_vehicle_config(scenario.vehicle_path).value();
  const auto mission = aerie::guidance::load_mission_file(scenario.mission_path).value();
  const fs::path file =
      fs::temp_directory_path() / ("aerie_bench_" + std::to_string(::getpid()) + ".mcap");
  aerie::recording::RecordOptions ro;
  ro.images = state.range(0) != 0;
  static int repetition = 0;
  const bool recorded_first = repetition++ % 2 == 1;
  double plain_s = 0.0, recorded_s = 0.0, bytes = 0.0;
  const auto plain = [&] {
    aerie::runtime::AutonomyRunOptions options;
    options.duration_s = scenario.duration->seconds();
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(aerie::runtime::run_autonomy(vehicle, scenario, mission, options));
    plain_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const auto recorded = [&] {
    aerie::runtime::AutonomyRunOptions options;
    options.duration_s = scenario.duration->seconds();
    const auto t0 = std::chrono::steady_clock::now();
    auto recorder = aerie::recording::FlightRecorder::open(file.string(), ro, true).value();
    options.observer = recorder.get();
    benchmark::DoNotOptimize(aerie::runtime::run_autonomy(vehicle, scenario, mission, options));
    if (!recorder->close().ok()) state.SkipWithError("the recording could not be written");
    recorded_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    bytes = static_cast<double>(recorder->bytes());
  };
  for (auto _ : state) {
    if (recorded_first) recorded();
    plain();
    if (!recorded_first) recorded();
  }
  fs::remove(file);
  state.counters["plain_s"] = plain_s;
  state.counters["recorded_s"] = recorded_s;
  state.counters["ratio"] = recorded_s / plain_s;
  state.counters["MB"] = bytes * 1e-6;
}
BENCHMARK(BM_SimOutdoor4hRecordingCost)
    ->Arg(1)
    ->Arg(0)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

// The MCAP CRC over a chunk-sized buffer (slicing-by-8).
void BM_Crc32(benchmark::State& state) {
  std::vector<uint8_t> bytes(size_t{4} << 20);
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<uint8_t>(i * 131 + 7);
  for (auto _ : state) benchmark::DoNotOptimize(aerie::mcap::crc32(bytes));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_Crc32)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
