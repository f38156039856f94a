#include "aerie/runtime/landing_frames.hpp"

#include <algorithm>
#include <cmath>

#include "aerie/geometry/rotation.hpp"
#include "aerie/sim/camera_renderer.hpp"

namespace aerie::runtime {

namespace {

// The body pose at time s [s] into the approach.
geometry::Pose body_at(double s, double duration_s, const LandingFramesParams& p,
                       const geometry::Pose& T_BC) {
  const double hold_s = p.hold_fraction * duration_s;
  const double f = std::clamp((s - hold_s) / std::max(1e-9, duration_s - hold_s), 0.0, 1.0);
  // A smooth start and end of the descent (cosine profile).
  const double camera_height = p.start_height_m + (p.end_height_m - p.start_height_m) * 0.5 *
                                                      (1.0 - std::cos(geometry::kPi * f));
  const double tilt = geometry::deg_to_rad(p.tilt_deg);
  const Eigen::Quaterniond q =
      (geometry::quat_from_yaw(geometry::deg_to_rad(p.yaw_rate_degps * s)) *
       geometry::quat_from_rpy(tilt * std::sin(0.9 * s), tilt * std::cos(0.7 * s + 0.4), 0.0))
          .normalized();
  geometry::Pose T_WB{
      q, Eigen::Vector3d(p.sway_m * std::sin(0.4 * s), p.sway_m * std::cos(0.3 * s + 1.0), 0.0)};
  T_WB.p.z() = camera_height - (q * T_BC.p).z();
  return T_WB;
}

}  // namespace

std::vector<LandingFrame> render_landing_frames(const VehicleConfig& vehicle,
                                                const vision::TagBundle& bundle,
                                                const LandingFramesParams& params) {
  std::vector<LandingFrame> out;
  auto family = vision::TagFamily::create(bundle.family);
  if (!family) return out;
  const sim::GroundScene scene(bundle, **family, sim::PadParams{}, params.seed);
  sim::CameraRenderer renderer(vehicle.camera.model, scene, vehicle.sim.camera_sensor,
                               Rng(params.seed).derive("landing-frames"));
  const geometry::Pose& T_BC = vehicle.camera.T_BC;
  const double period_s = 1.0 / vehicle.camera.rate_hz;
  const double duration_s = period_s * params.frames;
  // A few frames for the auto-exposure to settle before the sequence starts.
  for (int i = 0; i < 8; ++i) {
    const geometry::Pose T_WC = body_at(0.0, duration_s, params, T_BC) * T_BC;
    (void)renderer.render(T_WC, T_WC, 1.0);
  }
  out.reserve(static_cast<size_t>(params.frames));
  for (int k = 0; k < params.frames; ++k) {
    const double s = k * period_s, half = 0.5 * renderer.exposure_s();
    LandingFrame frame;
    frame.t = Timestamp::from_seconds(s);
    frame.T_WB = body_at(s, duration_s, params, T_BC);
    frame.raw = renderer.render(body_at(s - half, duration_s, params, T_BC) * T_BC,
                                body_at(s + half, duration_s, params, T_BC) * T_BC, 1.0);
    out.push_back(std::move(frame));
  }
  return out;
}

}  // namespace aerie::runtime
