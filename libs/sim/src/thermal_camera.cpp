#include "aerie/sim/thermal_camera.hpp"

#include <algorithm>
#include <cmath>

namespace aerie::sim {

using params::Bounds;

ThermalCameraParams ThermalCameraParams::read(const params::Reader& r) {
  ThermalCameraParams p;
  // The Ax5 series captures at up to 60 Hz (30 Hz and 9 Hz export versions).
  p.rate_hz = r.number("rate_hz", Bounds::open_closed(0.0, 60.0));
  // The largest of the series is the A65's 640 x 512; twice that bounds the
  // memory of a capture (2.6 MB).
  const std::vector<double> res = r.numbers("resolution", 2, Bounds::closed(16, 1280));
  if (res[0] != std::floor(res[0]) || res[1] != std::floor(res[1]))
    r.fail("resolution", "expected whole numbers of pixels");
  p.width_px = static_cast<int>(res[0]);
  p.height_px = static_cast<int>(res[1]);
  p.hfov_deg = r.number("hfov_deg", Bounds::closed(1.0, 120.0));
  p.netd_k = r.number("netd_k", Bounds::closed(0.0, 5.0));
  r.finish();
  return p;
}

ThermalCamera::ThermalCamera(const ThermalCameraParams& p, const ThermalFieldParams& field, Rng rng)
    : p_(p),
      field_(field),
      rng_(rng),
      focal_px_(0.5 * p.width_px / std::tan(0.5 * p.hfov_deg * 3.14159265358979323846 / 180.0)) {}

msgs::ThermalImage ThermalCamera::capture(Timestamp t, const geometry::Pose& T_WB) {
  msgs::ThermalImage img;
  img.t = t;
  img.width_px = p_.width_px;
  img.height_px = p_.height_px;
  img.counts.resize(static_cast<size_t>(p_.width_px) * p_.height_px);
  // R_WC = R_WB R_BC with x_C = -y_B, y_C = -x_B, z_C = -z_B (thermal_camera.hpp).
  const Eigen::Matrix3d R_WB = T_WB.q.toRotationMatrix();
  Eigen::Matrix3d R_BC;
  R_BC << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  const Eigen::Matrix3d R_WC = R_WB * R_BC;
  const Eigen::Vector3d& p = T_WB.p;
  const double daily = field_.daily_factor(t.seconds());
  const double cx = 0.5 * p_.width_px, cy = 0.5 * p_.height_px;
  // Noise: the sum of two uniform deviates on [-a, a] has variance 2a^2/3,
  // so a = NETD * sqrt(3/2); each 64-bit draw gives two such sums.
  const double a = p_.netd_k * std::sqrt(1.5);
  const double scale = 2.0 * a / 65536.0;
  const double counts_per_k = 1.0 / msgs::kThermalKelvinPerCount;
  const double sky_counts = p_.sky_k * counts_per_k;
  uint64_t bits = 0;
  int left = 0;
  // Two passes a row: where each pixel's ray meets the ground (a loop the
  // compiler vectorises), then the field there and the noise.
  const int w = p_.width_px;
  std::vector<double> gx(static_cast<size_t>(w)), gy(static_cast<size_t>(w));
  std::vector<uint8_t> ground(static_cast<size_t>(w));
  uint16_t* out = img.counts.data();
  for (int v = 0; v < p_.height_px; ++v) {
    const double yc = (v + 0.5 - cy) / focal_px_;
    const Eigen::Vector3d r0 = R_WC.col(1) * yc + R_WC.col(2);
    const Eigen::Vector3d& dr = R_WC.col(0);
    for (int u = 0; u < w; ++u) {
      const double xc = (u + 0.5 - cx) / focal_px_;
      const double rx = r0.x() + dr.x() * xc, ry = r0.y() + dr.y() * xc, rz = r0.z() + dr.z() * xc;
      // Rays that meet the ground ahead of the camera (the camera above it).
      const bool hit = rz < -1e-6 && p.z() > 0.0;
      const double s = hit ? -p.z() / rz : 0.0;
      gx[static_cast<size_t>(u)] = p.x() + s * rx;
      gy[static_cast<size_t>(u)] = p.y() + s * ry;
      ground[static_cast<size_t>(u)] = hit ? 1 : 0;
    }
    for (int u = 0; u < w; ++u) {
      const auto k = static_cast<size_t>(u);
      const double c =
          ground[k] ? field_.temperature_at(gx[k], gy[k], daily) * counts_per_k : sky_counts;
      if (left == 0) {
        bits = rng_.next_u64();
        left = 2;
      }
      const double n =
          (static_cast<double>(bits & 0xffff) + static_cast<double>((bits >> 16) & 0xffff)) *
              scale -
          2.0 * a;
      bits >>= 32;
      --left;
      // Round half up, clamped to the format's range.
      *out++ = static_cast<uint16_t>(std::clamp(c + n * counts_per_k + 0.5, 0.0, 65535.0));
    }
  }
  return img;
}

}  // namespace aerie::sim
