#include "vision_commands.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "aerie/core/text.hpp"
#include "aerie/geometry/rotation.hpp"
#include "aerie/runtime/bundle_study.hpp"
#include "aerie/runtime/vehicle_config.hpp"
#include "aerie/sim/camera_renderer.hpp"
#include "aerie/sim/scenario.hpp"
#include "aerie/vision/bundle_calibration.hpp"
#include "aerie/vision/bundle_pose.hpp"
#include "aerie/vision/camera_file.hpp"
#include "aerie/vision/image_file.hpp"
#include "aerie/vision/pad_drawing.hpp"
#include "aerie/vision/tag_bundle.hpp"
#include "aerie/vision/tag_detector.hpp"
#include "aerie/vision/undistorter.hpp"
#include "cli_support.hpp"
#include "report_command.hpp"

namespace aerie::cli {
namespace {

vision::CameraConfig camera_or_throw(const std::string& path, const std::string& camera_id) {
  auto c = vision::load_camera_file(path, camera_id);
  if (!c) throw CommandError(c.error().message);
  return *c;
}

vision::TagBundle bundle_or_throw(const std::string& path) {
  auto b = vision::load_bundle_file(path);
  if (!b) throw CommandError(b.error().message);
  return *b;
}

std::shared_ptr<vision::TagFamily> family_or_throw(const vision::TagBundle& b) {
  auto f = vision::TagFamily::create(b.family);
  if (!f) throw CommandError(f.error().message);
  return *f;
}

struct VisionOptions {
  std::string bundle, camera, out, scenario;
  std::string camera_id = "cam0";
  std::vector<double> pose;
  int dpi = 150;
  bool json = false;
  std::vector<std::string> images;
  int master = -1;
  std::vector<std::string> bundles;
  std::string heights = "1:0.5:15";
  int samples = 40;
};

void run_pad_render(const VisionOptions& o) {
  const vision::TagBundle b = bundle_or_throw(o.bundle);
  const auto family = family_or_throw(b);
  const std::string ext = std::filesystem::path(o.out).extension().string();
  if (ext == ".svg") {
    write_file_atomically(o.out, vision::pad_svg(b, *family));
  } else if (ext == ".png") {
    const auto img = vision::pad_raster(b, *family, o.dpi);
    if (!img) throw CommandError("--dpi " + std::to_string(o.dpi) + ": " + img.error().message);
    std::vector<uint8_t> png;
    if (!cv::imencode(".png", *img, png)) throw CommandError(o.out + ": PNG encoding failed");
    write_file_atomically(o.out, std::string(png.begin(), png.end()));
  } else {
    throw CommandError(o.out + ": expected an output file ending in .svg or .png");
  }
}

void run_camera_render(const VisionOptions& o) {
  // The frame is written as PNG; any other name would hold PNG bytes under a
  // misleading extension.
  if (std::filesystem::path(o.out).extension() != ".png") {
    throw CommandError(o.out + ": expected an output file ending in .png");
  }
  const vision::CameraConfig cam = camera_or_throw(o.camera, o.camera_id);
  const vision::TagBundle b = bundle_or_throw(o.bundle);
  const auto family = family_or_throw(b);
  auto scenario =
      sim::load_scenario(o.scenario.empty() ? config_path("scenarios/default.yaml") : o.scenario);
  if (!scenario) throw CommandError(scenario.error().message);
  auto vehicle = runtime::load_vehicle_config(scenario->vehicle_path);
  if (!vehicle) throw CommandError(vehicle.error().message);
  if (o.pose.size() != 6) throw CommandError("--pose expects 6 numbers: X Y Z ROLL PITCH YAW");
  // Within 1 km of the pad, angles within one turn: NaN had rendered an image.
  for (size_t i = 0; i < 6; ++i) {
    const double limit = i < 3 ? 1000.0 : 360.0;
    if (!std::isfinite(o.pose[i]) || std::abs(o.pose[i]) > limit) {
      throw CommandError("--pose: number " + std::to_string(i + 1) +
                         " must be finite and within ±" + std::to_string(static_cast<int>(limit)) +
                         (i < 3 ? " m" : " deg"));
    }
  }
  // Camera pose in the pad frame (m, deg; Z-Y-X angles of R_PC).
  geometry::Pose T_PC{
      geometry::quat_from_rpy(geometry::deg_to_rad(o.pose[3]), geometry::deg_to_rad(o.pose[4]),
                              geometry::deg_to_rad(o.pose[5])),
      Eigen::Vector3d(o.pose[0], o.pose[1], o.pose[2])};
  if (T_PC.p.z() <= 0.0) throw CommandError("--pose: the camera must be above the pad (Z > 0)");
  const sim::PadParams& pad = scenario->pad;
  const geometry::Pose T_WP{geometry::quat_from_yaw(pad.yaw_rad),
                            Eigen::Vector3d(pad.x_m, pad.y_m, 0)};
  const sim::GroundScene scene(b, *family, pad, scenario->seed);
  sim::CameraRenderer renderer(cam.model, scene, vehicle->sim.camera_sensor,
                               Rng(scenario->seed).derive("camera"));
  cv::Mat frame;
  // A few frames let the auto-exposure settle, as on a real camera.
  for (int i = 0; i < 12; ++i)
    frame = renderer.render(T_WP * T_PC, T_WP * T_PC, scenario->illumination);
  std::vector<uint8_t> png;
  if (!cv::imencode(".png", frame, png)) throw CommandError(o.out + ": PNG encoding failed");
  write_file_atomically(o.out, std::string(png.begin(), png.end()));
}

// The bundle study's height range: what a landing pad's camera could see.
constexpr double kMaxStudyHeightM = 100.0;
constexpr double kMaxStudyHeights = 1000.0;

bool run_detect(const VisionOptions& o) {
  const vision::CameraConfig cam = camera_or_throw(o.camera, o.camera_id);
  const vision::TagBundle b = bundle_or_throw(o.bundle);
  const vision::TagDetector detector(family_or_throw(b), vision::DetectorParams::full_resolution());
  const vision::Undistorter undistorter(cam.model, cam.model.rectified());
  bool all_ok = true;
  for (const auto& path : o.images) {
    // One bad image is reported and the batch goes on with the others.
    const auto raw = vision::read_gray_image(path, cam.model.width(), cam.model.height());
    if (!raw) {
      std::cerr << "aerie: " << raw.error().message << "\n";
      all_ok = false;
      continue;
    }
    cv::Mat pin;
    undistorter.undistort(*raw, pin);
    const auto dets = detector.detect(pin);
    const auto pose = vision::estimate_bundle_pose(b, dets, undistorter.target());
    std::vector<int> ids;
    for (const auto& d : dets) ids.push_back(d.id);
    if (o.json) {
      nlohmann::json j = {{"image", path}, {"ids", ids}, {"detected", pose.has_value()}};
      if (pose) {
        const auto& T = pose->T_CP;
        j["p_CP"] = {T.p.x(), T.p.y(), T.p.z()};
        j["q_CP"] = {T.q.w(), T.q.x(), T.q.y(), T.q.z()};
        j["reprojection_rms_px"] = pose->reprojection_rms_px;
        std::vector<double> cov;
        for (int r = 0; r < 6; ++r) {
          for (int c = 0; c < 6; ++c) cov.push_back(pose->covariance(r, c));
        }
        j["covariance"] = cov;
      }
      std::cout << j.dump() << "\n";
    } else if (pose) {
      const auto& T = pose->T_CP;
      std::printf("%s: tags", path.c_str());
      for (int id : ids) std::printf(" %d", id);
      std::printf("; pad at %.3f %.3f %.3f m in the camera, reprojection %.2f px\n", T.p.x(),
                  T.p.y(), T.p.z(), pose->reprojection_rms_px);
    } else {
      std::printf("%s: bundle not detected (%zu tags seen)\n", path.c_str(), ids.size());
    }
  }
  return all_ok;
}

void run_calibrate(const VisionOptions& o) {
  const vision::CameraConfig cam = camera_or_throw(o.camera, o.camera_id);
  const vision::TagBundle b = bundle_or_throw(o.bundle);
  if (b.find(o.master) == nullptr) {
    throw CommandError(o.bundle + ": --master " + std::to_string(o.master) +
                       " is not a tag of the bundle");
  }
  const vision::TagDetector detector(family_or_throw(b), vision::DetectorParams::full_resolution());
  const vision::Undistorter undistorter(cam.model, cam.model.rectified());
  vision::BundleCalibrator cal(b, o.master);
  int unreadable = 0;
  for (const auto& path : o.images) {
    const auto raw = vision::read_gray_image(path, cam.model.width(), cam.model.height());
    if (!raw) {
      std::cerr << "aerie: " << raw.error().message << "\n";
      ++unreadable;
      continue;
    }
    cv::Mat pin;
    undistorter.undistort(*raw, pin);
    (void)cal.add(detector.detect(pin), undistorter.target());
  }
  auto result = cal.solve();
  if (!result) throw CommandError(result.error().message);
  write_file_atomically(o.out, "# Calibrated from " + std::to_string(cal.frames()) +
                                   " images with master tag " + std::to_string(o.master) + "\n" +
                                   result->to_yaml());
  std::printf("calibrated %zu tags from %d images\n", result->tags.size(), cal.frames());
  if (unreadable > 0) throw CommandError(std::to_string(unreadable) + " images could not be read");
}

void run_study(const VisionOptions& o) {
  auto scenario = sim::load_scenario(config_path("scenarios/default.yaml"));
  if (!scenario) throw CommandError(scenario.error().message);
  auto vehicle = runtime::load_vehicle_config(scenario->vehicle_path);
  if (!vehicle) throw CommandError(vehicle.error().message);
  double lo = 0, step = 0, hi = 0;
  char c1 = 0, c2 = 0;
  std::istringstream hs(o.heights);
  if (!(hs >> lo >> c1 >> step >> c2 >> hi) || c1 != ':' || c2 != ':' || !(step > 0) || !(lo > 0) ||
      !(hi >= lo) || hi > kMaxStudyHeightM || (hi - lo) / step > kMaxStudyHeights) {
    throw CommandError("--heights '" + printable(o.heights) +
                       "': expected FROM:STEP:TO in metres, 0 < FROM <= TO <= 100, at most 1000 "
                       "heights, e.g. 1:0.5:15");
  }
  std::filesystem::create_directories(o.out);
  for (const auto& path : o.bundles) {
    const vision::TagBundle b = bundle_or_throw(path);
    // Each height takes a second or more: one line per height on stderr.
    const auto rows = runtime::run_bundle_study(
        *vehicle, *scenario, b, lo, step, hi, o.samples, [&](const runtime::StudyRow& r) {
          std::fprintf(stderr, "%s: %.2f m, detected in %.0f %% of %d renders\n", b.name.c_str(),
                       r.height_m, 100.0 * r.detected_fraction, o.samples);
        });
    const std::string stem = std::filesystem::path(path).stem().string();
    write_file_atomically(o.out + "/" + stem + ".csv", runtime::study_csv(rows));
    std::printf("%s: %zu heights -> %s/%s.csv\n", b.name.c_str(), rows.size(), o.out.c_str(),
                stem.c_str());
  }
  // The plots: the same page as aerie report's, of every study in the folder.
  std::printf("plots -> %s\n", write_report(o.out).c_str());
}

}  // namespace

void add_vision_commands(CLI::App& app) {
  auto o = std::make_shared<VisionOptions>();

  CLI::App* pad = app.add_subcommand("pad", "Landing pad tools");
  pad->require_subcommand(1);
  CLI::App* pr =
      pad->add_subcommand("render", "A true-scale printable landing pad (SVG in mm, or PNG)");
  pr->add_option("BUNDLE", o->bundle, "Bundle YAML")->required();
  pr->add_option("--out", o->out, "pad.svg or pad.png")->required();
  pr->add_option("--dpi", o->dpi, "PNG resolution (at most 100 megapixels)")
      ->check(CLI::Range(10, 1200))
      ->capture_default_str();
  pr->callback([o] { run_pad_render(*o); });

  CLI::App* camera = app.add_subcommand("camera", "Camera tools");
  camera->require_subcommand(1);
  CLI::App* cr =
      camera->add_subcommand("render", "One synthetic frame from a camera pose in the pad frame");
  cr->add_option("--camera", o->camera, "Camera YAML (Kalibr camchain)")->required();
  cr->add_option("--camera-id", o->camera_id, "Camera of the camchain to use (cam0, cam1, ...)")
      ->capture_default_str();
  cr->add_option("--bundle", o->bundle, "Bundle YAML")->required();
  cr->add_option("--pose", o->pose,
                 "X Y Z ROLL PITCH YAW of the camera in the pad frame (m, deg; 180 0 0 looks down)")
      ->expected(6)
      ->required();
  cr->add_option("--scenario", o->scenario, "Scenario (pad pose, lighting, sensor)");
  cr->add_option("--out", o->out, "frame.png")->required();
  cr->callback([o] { run_camera_render(*o); });

  CLI::App* det = app.add_subcommand(
      "detect", "Detect the bundle in images: tag ids and the pad pose in the camera");
  det->add_option("--camera", o->camera, "Camera YAML (Kalibr camchain)")->required();
  det->add_option("--camera-id", o->camera_id, "Camera of the camchain to use (cam0, cam1, ...)")
      ->capture_default_str();
  det->add_option("--bundle", o->bundle, "Bundle YAML")->required();
  det->add_flag("--json", o->json, "One JSON object per image");
  det->add_option("IMAGE", o->images, "Raw camera images")->required();
  det->callback([o] {
    if (!run_detect(*o)) throw CommandError("some images could not be processed (see above)");
  });

  CLI::App* bundle = app.add_subcommand("bundle", "Tag bundle tools");
  bundle->require_subcommand(1);
  CLI::App* bc =
      bundle->add_subcommand("calibrate", "Calibrate a bundle's layout from images (paper §4.1.1)");
  bc->add_option("--camera", o->camera, "Camera YAML (Kalibr camchain)")->required();
  bc->add_option("--camera-id", o->camera_id, "Camera of the camchain to use (cam0, cam1, ...)")
      ->capture_default_str();
  bc->add_option("--bundle", o->bundle, "Bundle YAML: tag ids and sizes (poses are calibrated)")
      ->required();
  bc->add_option("--master", o->master, "Id of the master tag (defines the pad frame)")->required();
  bc->add_option("--out", o->out, "Calibrated bundle YAML")->required();
  bc->add_option("IMAGE", o->images, "Images showing the master and the other tags")->required();
  bc->callback([o] { run_calibrate(*o); });
  CLI::App* bs =
      bundle->add_subcommand("study", "Bundle detection-noise study vs height (paper §8.1.1)");
  bs->add_option("BUNDLE", o->bundles, "Bundle YAML files")->required();
  bs->add_option("--heights", o->heights, "FROM:STEP:TO [m]")->capture_default_str();
  bs->add_option("--samples", o->samples, "Noisy renders per height")
      ->check(CLI::Range(2, 10000))
      ->capture_default_str();
  bs->add_option("--out", o->out, "Output directory")->required();
  bs->callback([o] { run_study(*o); });
}

}  // namespace aerie::cli
