#pragma once
/// The payload: a thermal camera of the FLIR Ax5 series, as on the paper's
/// vehicle (§3, hardware list item 2), looking straight down. The defaults are
/// the A35's: 320 x 256 pixels, a 48 x 39 degree field of view (9 mm lens) and
/// a thermal sensitivity (NETD) of 0.05 K. It captures at `rate_hz` while the
/// autonomy engine has it switched on (the mission's data segments).
///
/// Frames: the camera C has x to the image's right, y down the image and z
/// along the optical axis. Mounted nadir, the image's top is the vehicle's
/// front: x_C = -y_B, y_C = -x_B, z_C = -z_B.

#include "aerie/core/params.hpp"
#include "aerie/core/random.hpp"
#include "aerie/geometry/pose.hpp"
#include "aerie/msgs/thermal_image.hpp"
#include "aerie/sim/thermal_field.hpp"

namespace aerie::sim {

struct ThermalCameraParams {
  friend bool operator==(const ThermalCameraParams&, const ThermalCameraParams&) = default;
  double rate_hz = 0.25;
  int width_px = 320, height_px = 256;
  double hfov_deg = 48.0;  ///< horizontal; the vertical follows from square pixels
  double netd_k = 0.05;    ///< noise standard deviation per pixel
  double sky_k = 250.0;    ///< what a ray above the horizon sees
  /// The vehicle file's `payload.thermal_camera` section.
  [[nodiscard]] static ThermalCameraParams read(const params::Reader& r);
};

/// Renders captures of `field` from the body pose: a pinhole at the body's
/// origin, each pixel the field's temperature where its ray meets the ground
/// (W's z = 0), plus noise of standard deviation `netd_k`.
class ThermalCamera {
 public:
  ThermalCamera(const ThermalCameraParams& p, const ThermalFieldParams& field, Rng rng);
  [[nodiscard]] msgs::ThermalImage capture(Timestamp t, const geometry::Pose& T_WB);
  [[nodiscard]] const ThermalCameraParams& params() const { return p_; }
  [[nodiscard]] ThermalField& field() { return field_; }

 private:
  ThermalCameraParams p_;
  ThermalField field_;
  Rng rng_;
  double focal_px_;
};

}  // namespace aerie::sim
