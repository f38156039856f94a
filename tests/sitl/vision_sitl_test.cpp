// The vision pipeline on frames rendered by the simulated camera (paper §4.1, §8.1).

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "aerie/core/random.hpp"
#include "aerie/geometry/rotation.hpp"
#include "aerie/runtime/bundle_study.hpp"
#include "aerie/runtime/landing_frames.hpp"
#include "aerie/sim/camera_renderer.hpp"
#include "aerie/vision/bundle_calibration.hpp"
#include "aerie/vision/bundle_pose.hpp"
#include "aerie/vision/landing_vision.hpp"
#include "aerie/vision/tag_detector.hpp"
#include "aerie/vision/undistorter.hpp"
#include "sitl_support.hpp"

namespace {

namespace geo = aerie::geometry;
namespace v = aerie::vision;
using Eigen::Vector3d;
namespace t = aerie::testing;

v::TagBundle flight_bundle() {
  return v::load_bundle_file(t::config_file("bundles/flight.yaml")).value();
}

v::TagBundle single_tag(double size_m) {
  v::TagBundle b;
  b.name = "single";
  b.tags.push_back({0, size_m, geo::Pose{}});
  return b;
}

// Renders frames of a bundle and runs undistortion + detection + PnP.
struct Rig {
  aerie::runtime::VehicleConfig vehicle = t::vehicle();
  v::TagBundle bundle;
  std::shared_ptr<v::TagFamily> family;
  aerie::sim::GroundScene scene;
  aerie::sim::CameraRenderer renderer;
  v::Undistorter undistorter;
  v::TagDetector detector;
  explicit Rig(v::TagBundle b, uint64_t seed = 1)
      : bundle(std::move(b)),
        family(v::TagFamily::create(bundle.family).value()),
        scene(bundle, *family, aerie::sim::PadParams{}, seed),
        renderer(vehicle.camera.model, scene, vehicle.sim.camera_sensor, aerie::Rng(seed)),
        undistorter(vehicle.camera.model, vehicle.camera.model.rectified()),
        detector(family, v::DetectorParams::full_resolution()) {}
  // T_PC: camera in the pad frame (the pad is at the world origin).
  std::optional<v::BundlePose> measure(const geo::Pose& T_PC, const std::optional<Vector3d>& up_C,
                                       int settle = 0) {
    for (int i = 0; i < settle; ++i) (void)renderer.render(T_PC, T_PC, 1.0);
    const cv::Mat raw = renderer.render(T_PC, T_PC, 1.0);
    cv::Mat pin;
    undistorter.undistort(raw, pin);
    return v::estimate_bundle_pose(bundle, undistorter.inside(detector.detect(pin)),
                                   undistorter.target(), up_C);
  }
};

geo::Pose looking_down(const Vector3d& p, double roll_deg, double pitch_deg, double yaw_deg) {
  // Camera down (a half turn about x), then a small tilt and a heading.
  const Eigen::Quaterniond q =
      geo::quat_from_yaw(geo::deg_to_rad(yaw_deg)) *
      geo::quat_from_rpy(geo::deg_to_rad(roll_deg), geo::deg_to_rad(pitch_deg), 0) *
      geo::quat_from_rpy(geo::kPi, 0, 0);
  return {q.normalized(), p};
}

// The attitude prior: the world's up seen from the camera, off by `noise_rad`.
Vector3d up_prior(const geo::Pose& T_PC, aerie::Rng& rng, double noise_rad) {
  const Vector3d up = T_PC.q.conjugate() * Vector3d::UnitZ();
  const Eigen::Quaterniond err =
      geo::quat_exp(Vector3d(rng.normal(0, noise_rad), rng.normal(0, noise_rad), 0));
  return (err * up).normalized();
}

// One frame per pose of a grid: heights 0.5-14 m, the camera tilted by up
// to 8 deg, turned to any heading, off-centre by up to 10 % of the height.
// `prior_noise_rad` is the error (1 sigma per axis) of the attitude prior;
// negative: no prior at all. Returns the worst position error (fraction of
// the distance) and attitude error [deg] at each height, and the worst of
// each beyond the prior's own error in that frame (its angle, and the
// distance times its angle).
struct GridResult {
  double height_m, worst_rel, worst_deg;
  double worst_rel_beyond_prior = 0.0, worst_deg_beyond_prior = 0.0;
  int missed = 0;
};
std::vector<GridResult> pose_grid(double prior_noise_rad, const std::vector<double>& heights,
                                  int poses_per_height = 10) {
  Rig rig(flight_bundle());
  aerie::Rng rng(7);
  std::vector<GridResult> out;
  for (double h : heights) {
    // Close up, look at a small tag; from higher up, at the big one.
    const Vector3d target = h < 1.5 ? Vector3d(0.85, -0.33, 0) : Vector3d(0.85, 0.12, 0);
    GridResult r{h, 0.0, 0.0};
    for (int k = 0; k < poses_per_height; ++k) {
      const double roll = rng.uniform(-8, 8), pitch = rng.uniform(-8, 8),
                   yaw = rng.uniform(-180, 180);
      const Vector3d off(rng.uniform(-0.1, 0.1) * h, rng.uniform(-0.1, 0.1) * h, h);
      const geo::Pose T_PC = looking_down(target + off, roll, pitch, yaw);
      std::optional<Vector3d> up;
      double prior_error_rad = 0.0;
      if (prior_noise_rad >= 0.0) {
        up = up_prior(T_PC, rng, prior_noise_rad);
        const Vector3d up_true = T_PC.q.conjugate() * Vector3d::UnitZ();
        prior_error_rad = std::acos(std::clamp(up->dot(up_true), -1.0, 1.0));
      }
      const auto est = rig.measure(T_PC, up, k == 0 ? 8 : 0);
      if (!est) {
        ++r.missed;
        continue;
      }
      const geo::Pose T_PC_est = est->T_CP.inverse();
      const double rel = (T_PC_est.p - T_PC.p).norm() / (T_PC.p - target).norm();
      const double deg = geo::rad_to_deg(geo::angle_between(T_PC_est.q, T_PC.q));
      r.worst_rel = std::max(r.worst_rel, rel);
      r.worst_deg = std::max(r.worst_deg, deg);
      r.worst_rel_beyond_prior = std::max(r.worst_rel_beyond_prior, rel - prior_error_rad);
      r.worst_deg_beyond_prior =
          std::max(r.worst_deg_beyond_prior, deg - geo::rad_to_deg(prior_error_rad));
    }
    std::printf(
        "%5.1f m  %6.2f %% of distance  %6.2f deg   beyond the prior's error: %6.2f %%  %6.2f deg  "
        " missed %d\n",
        h, 100 * r.worst_rel, r.worst_deg, 100 * r.worst_rel_beyond_prior, r.worst_deg_beyond_prior,
        r.missed);
    out.push_back(r);
  }
  return out;
}

const std::vector<double> kGridHeights{0.5, 1.0, 2.0, 4.0, 7.0, 10.0, 14.0};

// Target: within 1 % of the distance and 0.5 deg from 0.5 m to 14 m.
// The pad is level, so the pipeline takes the direction of gravity in the
// camera frame from the vehicle's attitude; the tilt of a 14 px tag cannot be
// measured from its corners (next test). Here that prior is exact, so the
// figure is the pipeline's own: rendering, undistortion, detection, corner
// refinement and PnP.
TEST(VisionSitl, RecoversTheCameraPoseOverAGridFrom05To14m) {
  std::printf("gravity direction exact\nheight  worst position error  worst attitude error\n");
  for (const auto& r : pose_grid(0.0, kGridHeights)) {
    EXPECT_EQ(r.missed, 0) << r.height_m;
    EXPECT_LT(r.worst_rel, 0.01) << r.height_m;
    EXPECT_LT(r.worst_deg, 0.5) << r.height_m;
  }
}

// Without any attitude prior (pure PnP over the bundle), the target holds
// while the tags span enough pixels for their foreshortening to show the
// tilt: to 2 m. Higher up, the tilt error grows to degrees (printed).
TEST(VisionSitl, WithoutAttitudePriorMeetsTheTargetTo2m) {
  std::printf("no attitude prior\nheight  worst position error  worst attitude error\n");
  for (const auto& r : pose_grid(-1.0, kGridHeights)) {
    EXPECT_EQ(r.missed, 0) << r.height_m;
    if (r.height_m > 2.0) continue;
    EXPECT_LT(r.worst_rel, 0.01) << r.height_m;
    EXPECT_LT(r.worst_deg, 0.5) << r.height_m;
  }
}

// With the estimator's attitude error (0.7 deg per axis: the EKF's tilt error
// measured in 30 km/h wind) the camera tilt can be no better than the prior
// from about 4 m up, and the position error is the distance times that angle.
// The pipeline must not add to it: in every frame, the errors beyond the
// prior's own (its angle; the distance times its angle) stay within the
// target, and where the tags are large enough to measure the tilt (2 m) the
// target holds outright.
TEST(VisionSitl, WithTheEstimatorsTiltErrorThePipelineAddsNoMoreThanTheTarget) {
  std::printf(
      "attitude prior off by 0.7 deg per axis\nheight  worst position error  worst attitude "
      "error\n");
  for (const auto& r : pose_grid(geo::deg_to_rad(0.7), kGridHeights, 20)) {
    EXPECT_LE(r.missed, r.height_m > 10.0 ? 2 : 0) << r.height_m;
    EXPECT_LT(r.worst_rel_beyond_prior, 0.01) << r.height_m;
    EXPECT_LT(r.worst_deg_beyond_prior, 0.5) << r.height_m;
    if (r.height_m == 2.0) {
      EXPECT_LT(r.worst_rel, 0.01);
      EXPECT_LT(r.worst_deg, 0.5);
    }
  }
}

// A pad outside the view, on any side and far off (a spiral search's outer
// rings): the frame renders, with nothing to detect. The renderer once built
// its pad region of interest from pixels past the image edge and failed.
TEST(VisionSitl, PadOutsideTheViewRendersAnEmptyFrame) {
  Rig rig(flight_bundle());
  for (const Vector3d& p : {Vector3d(9, 0, 6), Vector3d(-9, 0, 6), Vector3d(0, 9, 6),
                            Vector3d(0, -9, 6), Vector3d(40, 25, 6), Vector3d(12, 12, 3)}) {
    for (double tilt : {0.0, 15.0}) {
      const geo::Pose T_PC = looking_down(p, tilt, 0, 30);
      const cv::Mat raw = rig.renderer.render(T_PC, T_PC, 1.0);
      EXPECT_EQ(raw.cols, 752);
      EXPECT_EQ(raw.rows, 480);
    }
  }
}

TEST(VisionSitl, FortyEightCentimetreTagAt4mHeightErrorWithinThePapers2Sigma) {
  Rig rig(single_tag(0.48), 3);
  const geo::Pose T_PC = looking_down(Vector3d(0, 0, 4.0), 0, 0, 0);
  std::vector<double> h;
  for (int i = 0; i < 100; ++i) {
    const auto est = rig.measure(T_PC, std::nullopt, i == 0 ? 8 : 0);
    ASSERT_TRUE(est.has_value());
    h.push_back(est->T_CP.inverse().p.z());
  }
  double mean = 0, sq = 0;
  for (double x : h) mean += x;
  const double n = static_cast<double>(h.size());
  mean /= n;
  for (double x : h) sq += (x - 4.0) * (x - 4.0);  // about the truth: a bias counts
  const double two_sigma = 2.0 * std::sqrt(sq / n);
  std::printf("48 cm tag at 4 m: 2-sigma height error %.4f m (paper: 0.045 m), bias %.4f m\n",
              two_sigma, mean - 4.0);
  EXPECT_LE(two_sigma, 0.045);
}

TEST(VisionSitl, FlightBundleDetectedFrom14m) {
  Rig rig(flight_bundle(), 5);
  aerie::Rng rng(2);
  int detected = 0;
  for (int i = 0; i < 20; ++i) {
    const geo::Pose T_PC =
        looking_down(Vector3d(rng.uniform(0, 1.5), rng.uniform(-0.7, 0.7), 14.0),
                     rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-180, 180));
    detected += rig.measure(T_PC, std::nullopt, i == 0 ? 8 : 0).has_value();
  }
  std::printf("flight bundle at 14 m: detected in %d of 20 frames\n", detected);
  EXPECT_GE(detected, 18);
}

TEST(VisionSitl, PoseNeverFlipsOver1000NoisyFrontoParallelFrames) {
  // A 15 cm tag at 3 m, straight below: its two planar solutions reproject
  // almost alike; the prior (camera facing down) must pick the right one.
  Rig rig(single_tag(0.15), 11);
  const geo::Pose T_PC = looking_down(Vector3d(0, 0, 3.0), 0, 0, 0);
  int flips = 0, detected = 0;
  double worst = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const auto est = rig.measure(T_PC, Vector3d(0, 0, -1), i == 0 ? 8 : 0);
    if (!est) continue;
    ++detected;
    const double tilt = geo::rad_to_deg(geo::angle_between(est->T_CP.q, T_PC.inverse().q));
    worst = std::max(worst, tilt);
    flips += tilt > 5.0;
  }
  std::printf("1000 fronto-parallel frames: %d detected, %d flips, worst attitude error %.2f deg\n",
              detected, flips, worst);
  EXPECT_EQ(detected, 1000);
  EXPECT_EQ(flips, 0);
}

TEST(VisionSitl, CalibrationRecoversAKnownLayoutWithin2mmAnd02Deg) {
  // The truth: a master tag on the landing point and three tags around it,
  // one of them turned.
  v::TagBundle truth;
  truth.name = "calibration";
  truth.tags = {{9, 0.15, geo::Pose{}},
                {1, 0.15, {geo::quat_from_yaw(0.0), Vector3d(0.45, 0.05, 0)}},
                {2, 0.20, {geo::quat_from_yaw(geo::kPi / 2), Vector3d(-0.3, 0.4, 0)}},
                {3, 0.10, {geo::quat_from_yaw(-0.3), Vector3d(0.2, -0.45, 0)}}};
  Rig rig(truth, 21);
  v::TagBundle layout = truth;  // ids and sizes only: poses are what is calibrated
  for (auto& tag : layout.tags) tag.T_PT = geo::Pose{};
  v::BundleCalibrator cal(layout, 9);
  aerie::Rng rng(4);
  cv::Mat pin;
  for (int i = 0; i < 300; ++i) {
    const geo::Pose T_PC = looking_down(
        Vector3d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(0.8, 1.3)),
        rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-180, 180));
    const cv::Mat raw = rig.renderer.render(T_PC, T_PC, 1.0);
    rig.undistorter.undistort(raw, pin);
    (void)cal.add(rig.detector.detect(pin), rig.undistorter.target());
  }
  auto result = cal.solve();
  ASSERT_TRUE(result.ok()) << result.error().message;
  for (const auto& tag : truth.tags) {
    const auto* est = result->find(tag.id);
    ASSERT_NE(est, nullptr);
    const double dp = (est->T_PT.p - tag.T_PT.p).norm();
    const double da = geo::rad_to_deg(geo::angle_between(est->T_PT.q, tag.T_PT.q));
    std::printf("tag %d: %d observations, position error %.2f mm, attitude error %.3f deg\n",
                tag.id, cal.observations(tag.id), 1000 * dp, da);
    EXPECT_LT(dp, 0.002);
    EXPECT_LT(da, 0.2);
  }
}

TEST(VisionSitl, DetectionRangeOfEveryTagSizeOfThePapersStudy) {
  // Min and max distance at which a single tag straight below is detected in
  // at least half of the frames, beside the paper's observations (small tags
  // lost above ~4 m, large tags not detected below ~2 m).
  const auto vehicle = t::vehicle();
  const auto scenario = t::scenario();
  std::vector<std::pair<double, double>> ranges;
  for (double size : {0.10, 0.15, 0.20, 0.48, 0.60}) {
    const auto rows =
        aerie::runtime::run_bundle_study(vehicle, scenario, single_tag(size), 0.2, 0.4, 20.0, 2);
    double lo = -1, hi = -1;
    for (const auto& r : rows) {
      if (r.detected_fraction >= 0.5) {
        if (lo < 0) lo = r.height_m;
        hi = r.height_m;
      }
    }
    std::printf("tag %2.0f cm: detected from %.1f m to %.1f m\n", 100 * size, lo, hi);
    ranges.emplace_back(lo, hi);
    ASSERT_GT(hi, 0.0);
  }
  // Larger tags are seen from farther away; the small ones are lost above ~4-6 m.
  for (size_t i = 1; i < ranges.size(); ++i) EXPECT_GT(ranges[i].second, ranges[i - 1].second);
  EXPECT_LT(ranges[0].second, 4.5);   // 10 cm
  EXPECT_GT(ranges[3].second, 12.0);  // 48 cm
}

// The bitmap corner fit against libapriltag's corners on the tags under 32 px
// of rendered frames from 3-12 m, tilted by up to 20 deg, JPEG-compressed
// (as a logging pipeline might store them): RMS against the true projections.
TEST(VisionSitl, CornerFitBeatsLibapriltagOnSmallTagsAlsoAfterJpeg) {
  double worst_centre = 0.0;
  for (int quality : {100, 60}) {
    double rms[2] = {0.0, 0.0};
    int corners = 0;
    for (int refine = 0; refine < 2; ++refine) {
      Rig rig(flight_bundle(), 3);
      v::DetectorParams params = v::DetectorParams::full_resolution();
      params.refine_corners = refine == 1;
      const v::TagDetector detector(rig.family, params);
      aerie::Rng rng(11);
      double sum_sq = 0.0;
      int n = 0;
      for (int i = 0; i < 40; ++i) {
        const double h = rng.uniform(3.0, 12.0);
        const geo::Pose T_PC =
            looking_down(Vector3d(0.85 + rng.uniform(-0.2, 0.2) * h, rng.uniform(-0.2, 0.2) * h, h),
                         rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-180, 180));
        for (int k = 0; k < (i == 0 ? 8 : 0); ++k) (void)rig.renderer.render(T_PC, T_PC, 1.0);
        cv::Mat pinhole;
        rig.undistorter.undistort(rig.renderer.render(T_PC, T_PC, 1.0), pinhole);
        std::vector<uint8_t> jpeg;
        cv::imencode(".jpg", pinhole, jpeg, {cv::IMWRITE_JPEG_QUALITY, quality});
        const cv::Mat image = cv::imdecode(jpeg, cv::IMREAD_GRAYSCALE);
        const auto& K = rig.undistorter.target();
        const geo::Pose T_CP = T_PC.inverse();
        for (const auto& d : rig.undistorter.inside(detector.detect(image))) {
          if ((d.corners[1] - d.corners[0]).norm() > 30.0) continue;
          const auto* tag = rig.bundle.find(d.id);
          const auto truth = tag->corners_P();
          if (d.refined) {  // the centre moves with the fitted corners
            const auto c = K.project(T_CP * tag->T_PT.p);
            ASSERT_TRUE(c.has_value());
            worst_centre = std::max(worst_centre, (d.center - *c).norm());
          }
          for (int j = 0; j < 4; ++j) {
            const auto px = K.project(T_CP * truth[j]);
            ASSERT_TRUE(px.has_value());
            sum_sq += (d.corners[j] - *px).squaredNorm();
            ++n;
          }
        }
      }
      ASSERT_GT(n, 40);
      rms[refine] = std::sqrt(sum_sq / n);
      corners = n;
    }
    std::printf("JPEG quality %d, %d corners: libapriltag %.3f px, bitmap fit %.3f px RMS\n",
                quality, corners, rms[0], rms[1]);
    EXPECT_LT(rms[1], 0.05) << quality;
    EXPECT_LT(rms[1], rms[0] / 3.0) << quality;
  }
  std::printf("fitted tags' centres: worst %.3f px from the true centre\n", worst_centre);
  EXPECT_LT(worst_centre, 0.15);
}

// The tracker's windowed search against a whole-frame search of the same
// frame, over a rendered final approach from 6 m to 0.5 m, with the vehicle
// pose the tracker predicts from off by an estimator-like error (a random
// walk of a few centimetres and a degree): the same tags, with the same
// corners, and most frames searched in windows only.
TEST(VisionSitl, TrackedSearchFindsTheTagsAndCornersOfAWholeFrameSearch) {
  const aerie::runtime::VehicleConfig vehicle = t::vehicle();
  const v::TagBundle bundle = flight_bundle();
  const auto frames = aerie::runtime::render_landing_frames(vehicle, bundle, {});
  v::LandingVision vision(vehicle.camera, bundle, vehicle.vision);
  aerie::Rng rng(7);
  Vector3d p_err = Vector3d::Zero(), th_err = Vector3d::Zero();
  size_t tracked = 0, with_tags = 0, tags = 0;
  double worst_px = 0.0;
  for (size_t k = 0; k < frames.size(); ++k) {
    const auto& f = frames[k];
    for (int i = 0; i < 3; ++i) {
      p_err[i] = 0.9 * p_err[i] + rng.normal(0.0, 0.01);
      th_err[i] = 0.9 * th_err[i] + rng.normal(0.0, geo::deg_to_rad(0.2));
    }
    const geo::Pose T_WB_est{(f.T_WB.q * geo::quat_exp(th_err)).normalized(), f.T_WB.p + p_err};
    const v::FrameResult r = vision.process(f.raw, f.t, T_WB_est);
    cv::Mat pinhole;
    vision.undistorter().undistort(f.raw, pinhole);
    const auto whole = vision.undistorter().inside(vision.detector().detect(pinhole));
    tracked += r.tracked ? 1 : 0;
    with_tags += whole.empty() ? 0 : 1;
    ASSERT_EQ(r.detections.size(), whole.size()) << "frame " << k;
    for (const v::TagDetection& w : whole) {
      const auto same = std::find_if(r.detections.begin(), r.detections.end(),
                                     [&](const v::TagDetection& d) { return d.id == w.id; });
      ASSERT_NE(same, r.detections.end()) << "frame " << k << ": tag " << w.id << " missed";
      for (int c = 0; c < 4; ++c)
        worst_px = std::max(worst_px, (same->corners[c] - w.corners[c]).norm());
      ++tags;
    }
  }
  EXPECT_LT(worst_px, 0.01);
  EXPECT_GT(with_tags, frames.size() * 3 / 4);
  EXPECT_GT(tags, with_tags);
  // Every frame with tags but the scheduled whole-frame searches (1 in 8).
  EXPECT_GE(tracked, with_tags * 4 / 5) << "frames searched in windows only";
  std::printf("%zu frames, %zu with tags, %zu tracked, %zu tags, worst corner difference %.2g px\n",
              frames.size(), with_tags, tracked, tags, worst_px);
}

}  // namespace
