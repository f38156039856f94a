#include "aerie/vision/landing_vision.hpp"

namespace aerie::vision {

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
      filter_(params.filter) {}

FrameResult LandingVision::process(const cv::Mat& raw, Timestamp t,
                                   const std::optional<geometry::Pose>& T_WB) {
  FrameResult r;
  undistorter_.undistort(raw, pinhole_image_);
  r.detections = undistorter_.inside(detector_.detect(pinhole_image_));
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
  return r;
}

}  // namespace aerie::vision
