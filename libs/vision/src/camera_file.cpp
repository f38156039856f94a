#include "aerie/vision/camera_file.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace aerie::vision {

using params::Bounds;

CameraConfig read_camera(const params::Reader& root) {
  const params::Reader cam = root.section("cam0");
  CameraConfig c;
  (void)cam.choice("camera_model", {"pinhole"});
  const std::string dm = cam.choice("distortion_model", {"fov", "radtan", "equidistant", "none"});
  Distortion d = Distortion::kNone;
  size_t n = 0;
  if (dm == "fov") d = Distortion::kFov, n = 1;
  if (dm == "radtan") d = Distortion::kRadtan, n = 4;
  if (dm == "equidistant") d = Distortion::kEquidistant, n = 4;
  const std::vector<double> coeffs =
      n > 0 ? cam.numbers("distortion_coeffs", n) : cam.number_list("distortion_coeffs", 0);
  if (n == 0 && !coeffs.empty()) cam.fail("distortion_coeffs", "expected an empty list for 'none'");
  if (d == Distortion::kFov && !(coeffs[0] > 0.0 && coeffs[0] < M_PI)) {
    cam.fail("distortion_coeffs", "the fov parameter w must be in (0, pi)");
  }
  const auto k = cam.numbers("intrinsics", 4);
  if (!(k[0] > 0 && k[1] > 0)) cam.fail("intrinsics", "focal lengths must be > 0");
  const auto res = cam.numbers("resolution", 2, Bounds::closed(8, 20000));
  const int w = static_cast<int>(res[0]), h = static_cast<int>(res[1]);
  if (w != res[0] || h != res[1]) cam.fail("resolution", "expected integer pixel counts");
  c.model = CameraModel(w, h, k[0], k[1], k[2], k[3], d, coeffs);

  const auto T = cam.matrix("T_cam_imu", 4, 4);
  Eigen::Matrix4d T_CB;
  for (int r = 0; r < 4; ++r) {
    for (int col = 0; col < 4; ++col) T_CB(r, col) = T[4 * r + col];
  }
  const Eigen::Matrix3d R = T_CB.topLeftCorner<3, 3>();
  if ((R * R.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0.0 ||
      (T_CB.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9) {
    cam.fail("T_cam_imu", "expected a rigid transform (orthonormal rotation, last row 0 0 0 1)");
  }
  geometry::Pose T_cb{Eigen::Quaterniond(R).normalized(), T_CB.topRightCorner<3, 1>()};
  c.T_BC = T_cb.inverse();
  c.timeshift_s = cam.number_or("timeshift_cam_imu", 0.0);
  (void)cam.optional_text("rostopic");
  c.rate_hz = cam.number_or("rate_hz", 10.0, Bounds::closed(0.1, 500));
  c.latency_s = cam.number_or("latency_ms", 50.0, Bounds::non_negative()) * 1e-3;
  cam.finish();
  root.finish();
  return c;
}

Result<CameraConfig> load_camera_file(const std::string& path) {
  return params::load<CameraConfig>(path, [](params::Reader& r) { return read_camera(r); });
}

}  // namespace aerie::vision
