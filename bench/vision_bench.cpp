// Vision benchmarks on rendered 752 x 480 frames (targets in docs/performance.md).

#include <benchmark/benchmark.h>

#include <chrono>

#include "aerie/geometry/rotation.hpp"
#include "aerie/runtime/landing_frames.hpp"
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

// The frames of a rendered final approach (runtime/landing_frames.hpp: 150
// frames at the camera's 7 Hz, 6 m down to 0.5 m, swaying and turning),
// undistorted once for the detector-only benchmarks.
struct Sequence {
  std::vector<aerie::runtime::LandingFrame> frames;
  std::vector<cv::Mat> pinhole;
  Sequence() {
    Fixture& f = fixture();
    frames = aerie::runtime::render_landing_frames(f.vehicle, f.bundle, {});
    const aerie::vision::Undistorter undistorter(f.vehicle.camera.model,
                                                 f.vehicle.camera.model.rectified());
    for (const auto& frame : frames) {
      pinhole.emplace_back();
      undistorter.undistort(frame.raw, pinhole.back());
    }
  }
};

Sequence& sequence() {
  static Sequence s;
  return s;
}

// libapriltag alone on every undistorted frame of the approach, whole frame,
// at the settings the flight stack runs (the vehicle file's `vision.detector`).
void BM_BareDetector(benchmark::State& state) {
  Fixture& f = fixture();
  Sequence& seq = sequence();
  const aerie::vision::DetectorParams& p = f.vehicle.vision.detector;
  apriltag_detector_t* td = apriltag_detector_create();
  apriltag_detector_add_family_bits(td, f.family->raw(), p.max_hamming);
  td->quad_decimate = p.quad_decimate;
  td->quad_sigma = p.quad_sigma;
  td->refine_edges = p.refine_edges;
  td->decode_sharpening = p.decode_sharpening;
  td->nthreads = p.threads;
  size_t k = 0;
  for (auto _ : state) {
    cv::Mat& frame = seq.pinhole[k++ % seq.pinhole.size()];
    image_u8_t im{frame.cols, frame.rows, static_cast<int32_t>(frame.step[0]), frame.data};
    zarray_t* d = apriltag_detector_detect(td, &im);
    benchmark::DoNotOptimize(zarray_size(d));
    apriltag_detections_destroy(d);
  }
  apriltag_detector_destroy(td);
}
BENCHMARK(BM_BareDetector)->Unit(benchmark::kMillisecond);

// The whole pipeline (undistortion, detection, corner fit, PnP, filter) over
// the approach, frame by frame in order, as the flight stack runs it.
// Argument 0: every frame searched whole; 1: the tracker's windows. Time per
// frame; the counters split it into the frames searched in windows
// (tracked_frame_ms) and those searched whole (whole_frame_ms).
void BM_LandingSequence(benchmark::State& state) {
  Fixture& f = fixture();
  Sequence& seq = sequence();
  aerie::vision::LandingVisionParams params = f.vehicle.vision;
  params.tracking.enabled = state.range(0) == 1;
  aerie::vision::LandingVision vision(f.vehicle.camera, f.bundle, params);
  double tracked_s = 0.0, whole_s = 0.0;
  int64_t tracked = 0, whole = 0;
  for (auto _ : state) {
    for (const auto& frame : seq.frames) {
      const auto start = std::chrono::steady_clock::now();
      const aerie::vision::FrameResult r = vision.process(frame.raw, frame.t, frame.T_WB);
      const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      (r.tracked ? tracked_s : whole_s) += s;
      ++(r.tracked ? tracked : whole);
      benchmark::DoNotOptimize(r.detections.data());
    }
  }
  const auto frames = static_cast<int64_t>(seq.frames.size()) * state.iterations();
  state.SetItemsProcessed(frames);
  state.counters["frame_ms"] = 1e3 * (tracked_s + whole_s) / static_cast<double>(frames);
  state.counters["tracked_fraction"] = static_cast<double>(tracked) / static_cast<double>(frames);
  state.counters["tracked_frame_ms"] =
      tracked ? 1e3 * tracked_s / static_cast<double>(tracked) : 0.0;
  state.counters["whole_frame_ms"] = whole ? 1e3 * whole_s / static_cast<double>(whole) : 0.0;
}
BENCHMARK(BM_LandingSequence)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The bitmap fit of every tag detected in the undistorted frame (part of
// the pipeline above): one 48 cm tag of ~48 px and three 15 cm tags of ~15 px.
void BM_RefineCorners(benchmark::State& state) {
  Fixture& f = fixture();
  const aerie::vision::Undistorter undistorter(f.vehicle.camera.model,
                                               f.vehicle.camera.model.rectified());
  cv::Mat pinhole;
  undistorter.undistort(f.frame, pinhole);
  aerie::vision::DetectorParams p = f.vehicle.vision.detector;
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
