#include "aerie/vision/landing_vision.hpp"

namespace aerie::vision {

LandingVisionParams LandingVisionParams::read(const params::Reader& r) {
  LandingVisionParams p;
  p.detector = DetectorParams::read(r.section("detector"));
  p.pose = BundlePoseParams::read(r.section("pose"));
  p.filter = PadFilterParams::read(r.section("filter"));
  p.tracking = TrackingParams::read(r.section("tracking"));
  r.finish();
  return p;
}

namespace {
std::shared_ptr<TagFamily> family_of(const TagBundle& b) {
  auto f = TagFamily::create(b.family);
  return f ? *f : nullptr;
}
}  // namespace

LandingVision::LandingVision(const CameraConfig& camera, const TagBundle& bundle,
                             const LandingVisionParams& params)
    : camera_(camera),
      bundle_(bundle),
      params_(params),
      undistorter_(camera.model, camera.model.rectified()),
      detector_(family_of(bundle), params.detector),
      filter_(params.filter),
      tracker_(bundle, undistorter_.target(), detector_.window_reach_px(), params.tracking) {}

std::vector<TagDetection> LandingVision::detect(const cv::Mat& raw,
                                                const std::optional<geometry::Pose>& T_WB,
                                                bool& tracked) {
  std::optional<geometry::Pose> T_CW;
  if (T_WB) T_CW = (*T_WB * camera_.T_BC).inverse();
  const SearchPlan plan = tracker_.plan(T_CW);
  tracked = false;
  if (!plan.whole_frame) {
    for (const cv::Rect& w : plan.windows) undistorter_.undistort(raw, pinhole_image_, w);
    std::vector<TagDetection> found;
    if (!plan.windows.empty())
      found = undistorter_.inside(detector_.detect(pinhole_image_, plan.windows));
    if (tracker_.confirms(plan, found)) {
      tracked = true;
      return found;
    }
  }
  undistorter_.undistort(raw, pinhole_image_);
  return undistorter_.inside(detector_.detect(pinhole_image_));
}

FrameResult LandingVision::process(const cv::Mat& raw, Timestamp t,
                                   const std::optional<geometry::Pose>& T_WB) {
  FrameResult r;
  r.detections = detect(raw, T_WB, r.tracked);
  std::optional<Eigen::Vector3d> up_C;
  if (T_WB) {
    // The world's up seen from the camera: the prior of the planar ambiguity.
    up_C = ((*T_WB * camera_.T_BC).q.conjugate() * Eigen::Vector3d::UnitZ()).normalized();
  }
  r.bundle = estimate_bundle_pose(bundle_, r.detections, pinhole(), up_C, params_.pose);
  if (r.bundle && T_WB) {
    r.measurement = pad_in_world(t, *T_WB, camera_.T_BC, *r.bundle);
    filter_.update(*r.measurement);
  }
  std::optional<geometry::Pose> T_WP;
  if (r.bundle && T_WB) T_WP = *T_WB * camera_.T_BC * r.bundle->T_CP;
  tracker_.update(r.detections, !r.tracked, T_WP);
  return r;
}

}  // namespace aerie::vision
