#include "aerie/runtime/bundle_study.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "aerie/geometry/rotation.hpp"
#include "aerie/sim/camera_renderer.hpp"
#include "aerie/vision/bundle_pose.hpp"
#include "aerie/vision/tag_detector.hpp"
#include "aerie/vision/undistorter.hpp"

namespace aerie::runtime {

std::vector<StudyRow> run_bundle_study(const VehicleConfig& vehicle, const sim::Scenario& scenario,
                                       const vision::TagBundle& bundle, double from, double step,
                                       double to, int samples,
                                       const std::function<void(const StudyRow&)>& progress) {
  auto family = vision::TagFamily::create(bundle.family).value();
  sim::PadParams pad;  // the pad at the world origin
  const sim::GroundScene scene(bundle, *family, pad, scenario.seed);
  const vision::CameraModel& model = vehicle.camera.model;
  const vision::Undistorter undistorter(model, model.rectified());
  const vision::TagDetector detector(family, vision::DetectorParams::full_resolution());
  std::vector<StudyRow> rows;
  for (double h = from; h <= to + 1e-9; h += step) {
    sim::CameraRenderer renderer(model, scene, vehicle.sim.camera_sensor,
                                 Rng(scenario.seed).derive("study").derive(std::to_string(h)));
    // Straight down above the landing point: R_PC is a half turn about x.
    const geometry::Pose T_PC{geometry::quat_from_rpy(geometry::kPi, 0, 0),
                              Eigen::Vector3d(0, 0, h)};
    for (int i = 0; i < 5; ++i)
      (void)renderer.render(T_PC, T_PC, scenario.illumination);  // settle exposure
    std::vector<Eigen::Vector4d> meas;                           // x, y, z of the camera in P, yaw
    cv::Mat pin;
    for (int s = 0; s < samples; ++s) {
      const cv::Mat raw = renderer.render(T_PC, T_PC, scenario.illumination);
      undistorter.undistort(raw, pin);
      const auto pose =
          vision::estimate_bundle_pose(bundle, detector.detect(pin), undistorter.target());
      if (!pose) continue;
      const geometry::Pose est = pose->T_CP.inverse();  // camera in the pad frame
      const Eigen::Matrix3d R = est.q.toRotationMatrix();
      meas.emplace_back(est.p.x(), est.p.y(), est.p.z(), std::atan2(R(1, 0), R(0, 0)));
    }
    StudyRow row;
    row.height_m = h;
    row.detected_fraction = static_cast<double>(meas.size()) / samples;
    if (meas.size() >= 2) {
      Eigen::Vector4d mean = Eigen::Vector4d::Zero();
      for (const auto& m : meas) mean += m;
      mean /= static_cast<double>(meas.size());
      Eigen::Vector4d var = Eigen::Vector4d::Zero();
      for (const auto& m : meas) {
        Eigen::Vector4d d = m - mean;
        d[3] = geometry::wrap_angle(d[3]);
        var += d.cwiseProduct(d);
      }
      var /= static_cast<double>(meas.size() - 1);
      row.height_std_m = std::sqrt(var[2]);
      row.lateral_std_m = std::sqrt(var[0] + var[1]);
      row.yaw_std_deg = geometry::rad_to_deg(std::sqrt(var[3]));
      row.height_bias_m = mean[2] - h;
    }
    rows.push_back(row);
    if (progress) progress(row);
  }
  return rows;
}

std::string study_csv(const std::vector<StudyRow>& rows) {
  std::ostringstream os;
  os << "height_m,detected_fraction,height_std_m,lateral_std_m,yaw_std_deg\n";
  for (const auto& r : rows) {
    char line[160];
    std::snprintf(line, sizeof line, "%.3f,%.4f,%.6f,%.6f,%.5f\n", r.height_m, r.detected_fraction,
                  r.height_std_m, r.lateral_std_m, r.yaw_std_deg);
    os << line;
  }
  return os.str();
}

}  // namespace aerie::runtime
