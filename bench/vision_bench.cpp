// Vision benchmarks on a rendered 752 x 480 frame (targets in docs/performance.md).

#include <benchmark/benchmark.h>

#include "aerie/geometry/rotation.hpp"
#include "aerie/runtime/vehicle_config.hpp"
#include "aerie/sim/camera_renderer.hpp"
#include "aerie/vision/corner_refiner.hpp"
#include "aerie/vision/landing_vision.hpp"

extern "C" {
#include <apriltag/apriltag.h>
}

namespace {

namespace geo = aerie::geometry;

struct Fixture {
  aerie::runtime::VehicleConfig vehicle =
      aerie::runtime::load_vehicle_config(AERIE_SOURCE_DIR "/config/vehicles/pelican.yaml").value();
  aerie::vision::TagBundle bundle =
      aerie::vision::load_bundle_file(AERIE_SOURCE_DIR "/config/bundles/flight.yaml").value();
  std::shared_ptr<aerie::vision::TagFamily> family =
      aerie::vision::TagFamily::create(bundle.family).value();
  aerie::sim::GroundScene scene{bundle, *family, aerie::sim::PadParams{}, 1};
  aerie::sim::CameraRenderer renderer{vehicle.camera.model, scene, vehicle.sim.camera_sensor,
                                      aerie::Rng(1)};
  // 4 m above the landing point, slightly tilted, moving at 1 m/s.
  geo::Pose open{
      (geo::quat_from_rpy(0.05, -0.03, 0.3) * geo::quat_from_rpy(geo::kPi, 0, 0)).normalized(),
      Eigen::Vector3d(0.3, 0.1, 4.0)};
  geo::Pose close{open.q, open.p + Eigen::Vector3d(0.004, 0, 0)};
  cv::Mat frame;
  Fixture() {
    for (int i = 0; i < 10; ++i) frame = renderer.render(open, close, 1.0);
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_RenderFrame(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(f.renderer.render(f.open, f.close, 1.0));
}
BENCHMARK(BM_RenderFrame)->Unit(benchmark::kMillisecond);

// libapriltag alone on the raw frame, same detector settings as the pipeline.
void BM_BareDetector(benchmark::State& state) {
  Fixture& f = fixture();
  const aerie::vision::DetectorParams p;
  apriltag_detector_t* td = apriltag_detector_create();
  apriltag_detector_add_family_bits(td, f.family->raw(), p.max_hamming);
  td->quad_decimate = p.quad_decimate;
  td->quad_sigma = p.quad_sigma;
  td->refine_edges = p.refine_edges;
  td->decode_sharpening = p.decode_sharpening;
  td->nthreads = p.threads;
  image_u8_t im{f.frame.cols, f.frame.rows, static_cast<int32_t>(f.frame.step[0]), f.frame.data};
  for (auto _ : state) {
    zarray_t* d = apriltag_detector_detect(td, &im);
    benchmark::DoNotOptimize(zarray_size(d));
    apriltag_detections_destroy(d);
  }
  apriltag_detector_destroy(td);
}
BENCHMARK(BM_BareDetector)->Unit(benchmark::kMillisecond);

// Undistort + detect + PnP + RLS on the same frame.
void BM_LandingPipeline(benchmark::State& state) {
  Fixture& f = fixture();
  aerie::vision::LandingVision vision(f.vehicle.camera, f.bundle,
                                      aerie::vision::LandingVisionParams{});
  const geo::Pose T_WB{};
  aerie::Timestamp t;
  for (auto _ : state) {
    t += aerie::Duration::milliseconds(66);
    benchmark::DoNotOptimize(vision.process(f.frame, t, T_WB));
  }
}
BENCHMARK(BM_LandingPipeline)->Unit(benchmark::kMillisecond);

// The bitmap fit of every tag detected in the undistorted frame (part of
// the pipeline above): one 48 cm tag of ~48 px and three 15 cm tags of ~15 px.
void BM_RefineCorners(benchmark::State& state) {
  Fixture& f = fixture();
  const aerie::vision::Undistorter undistorter(f.vehicle.camera.model,
                                               f.vehicle.camera.model.rectified());
  cv::Mat pinhole;
  undistorter.undistort(f.frame, pinhole);
  aerie::vision::DetectorParams p;
  p.refine_corners = false;
  const aerie::vision::TagDetector detector(f.family, p);
  const auto detections = detector.detect(pinhole);
  std::vector<cv::Mat> bitmaps;
  for (const auto& d : detections) bitmaps.push_back(f.family->bitmap(d.id));
  for (auto _ : state) {
    for (size_t i = 0; i < detections.size(); ++i) {
      benchmark::DoNotOptimize(aerie::vision::refine_tag_corners(
          pinhole, bitmaps[i], f.family->width_at_border(), detections[i].corners));
    }
  }
  state.counters["tags"] = static_cast<double>(detections.size());
}
BENCHMARK(BM_RefineCorners)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
