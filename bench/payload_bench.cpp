// The payload's costs per thermal capture (320 x 256, the A35 of
// config/vehicles/pelican.yaml): rendering, PNG encoding, the checksum, and
// a durable store write; and the station's ingest rate over loopback.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "aerie/payload/capture_store.hpp"
#include "aerie/payload/png16.hpp"
#include "aerie/payload/sha256.hpp"
#include "aerie/sim/thermal_camera.hpp"
#include "aerie/station/client.hpp"
#include "aerie/station/server.hpp"

namespace {

namespace fs = std::filesystem;
using aerie::Timestamp;

aerie::msgs::ThermalImage capture(aerie::sim::ThermalCamera& cam, int i) {
  const aerie::geometry::Pose T{Eigen::Quaterniond::Identity(),
                                Eigen::Vector3d(2.0 * (i % 50), 0.5 * (i % 7), 9.0)};
  return cam.capture(Timestamp::from_seconds(2.0 * i), T);
}

std::vector<uint8_t> png_of(const aerie::msgs::ThermalImage& img) {
  return *aerie::payload::encode_png16({img.width_px, img.height_px, img.counts, "{}"});
}

void BM_ThermalCapture(benchmark::State& state) {
  aerie::sim::ThermalCamera cam({}, {}, aerie::Rng(1));
  int i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(capture(cam, i++));
}
BENCHMARK(BM_ThermalCapture)->Unit(benchmark::kMillisecond);

void BM_EncodePng16(benchmark::State& state) {
  aerie::sim::ThermalCamera cam({}, {}, aerie::Rng(1));
  const auto img = capture(cam, 3);
  size_t bytes = 0;
  for (auto _ : state) {
    auto png = aerie::payload::encode_png16({img.width_px, img.height_px, img.counts, "{}"},
                                            static_cast<int>(state.range(0)));
    bytes = png->size();
    benchmark::DoNotOptimize(png);
  }
  state.counters["png_kB"] = static_cast<double>(bytes) / 1e3;
}
BENCHMARK(BM_EncodePng16)->Arg(0)->Arg(1)->Arg(6)->Unit(benchmark::kMillisecond);

void BM_Sha256(benchmark::State& state) {
  const std::string data(size_t{1} << 20, 'x');
  for (auto _ : state) benchmark::DoNotOptimize(aerie::payload::sha256_hex(data));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * (1 << 20));
}
BENCHMARK(BM_Sha256)->Unit(benchmark::kMicrosecond);

// One capture into the onboard store: the file synced and renamed, indexed.
void BM_StoreAdd(benchmark::State& state) {
  const fs::path dir =
      fs::temp_directory_path() / ("aerie_bench_store_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto store = std::move(aerie::payload::CaptureStore::open(dir / "c", (dir / "i.sqlite").string(),
                                                            int64_t{1} << 40))
                   .value();
  aerie::sim::ThermalCamera cam({}, {}, aerie::Rng(1));
  const auto png = png_of(capture(cam, 1));
  for (auto _ : state) {
    aerie::payload::CaptureMeta m;
    m.flight = 1;
    m.seq = store->next_seq();
    m.name = aerie::payload::capture_name(1, m.seq);
    m.width_px = m.height_px = 1;
    benchmark::DoNotOptimize(store->add(m, png));
  }
  store.reset();
  fs::remove_all(dir);
}
BENCHMARK(BM_StoreAdd)->Unit(benchmark::kMillisecond);

// The station ingesting captures over loopback HTTP, each announced, sent in
// one chunk, verified, synced and catalogued: MB/s of capture data.
void BM_StationIngest(benchmark::State& state) {
  const fs::path dir =
      fs::temp_directory_path() / ("aerie_bench_station_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  aerie::station::ServerOptions o;
  o.data_dir = dir;
  o.port = 0;
  auto server = std::move(aerie::station::Server::create(o)).value();
  server->start();
  auto client =
      std::move(aerie::station::StationClient::create(server->url(), server->tokens().vehicle()))
          .value();
  const auto size = static_cast<size_t>(state.range(0));
  std::string data(size, '\0');
  int64_t seq = 0, bytes = 0;
  for (auto _ : state) {
    ++seq;
    data[0] = static_cast<char>(seq), data[1] = static_cast<char>(seq >> 8);
    data[2] = static_cast<char>(seq >> 16);
    aerie::payload::StoredCapture c;
    c.meta.flight = 1;
    c.meta.seq = seq;
    c.meta.name = aerie::payload::capture_name(1, seq);
    c.meta.width_px = c.meta.height_px = 1;
    c.sha256 = aerie::payload::sha256_hex(data);
    c.bytes = static_cast<int64_t>(size);
    if (!client->announce(c).ok() || !client->send(c.meta.name, 0, data).ok()) {
      state.SkipWithError("the upload failed");
      break;
    }
    bytes += c.bytes;
  }
  state.SetBytesProcessed(bytes);
  server.reset();
  fs::remove_all(dir);
}
BENCHMARK(BM_StationIngest)->Arg(72 << 10)->Arg(4 << 20)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
