#include "aerie/vision/camera_file.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <optional>
#include <vector>

namespace aerie::vision {

using params::Bounds;

namespace {

/// One camera section as the file gives it; the extrinsics are optional here
/// because a camchain may give them only through the chain.
struct CamSection {
  CameraModel model;
  std::optional<geometry::Pose> T_CI;      ///< T_cam_imu: IMU (body) frame into this camera
  std::optional<geometry::Pose> T_CnCnm1;  ///< T_cn_cnm1: previous camera into this one
  double timeshift_s = 0.0;
  double rate_hz = 10.0;
  double latency_s = 0.05;
};

geometry::Pose rigid_transform(const params::Reader& cam, const char* key) {
  const auto T = cam.matrix(key, 4, 4);
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r) {
    for (int col = 0; col < 4; ++col) M(r, col) = T[4 * r + col];
  }
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  if ((R * R.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0.0 ||
      (M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9) {
    cam.fail(key, "expected a rigid transform (orthonormal rotation, last row 0 0 0 1)");
  }
  if (M.topRightCorner<3, 1>().norm() > 100.0) {
    cam.fail(key, "the translation is over 100 m, not a camera mounted on the vehicle");
  }
  return {Eigen::Quaterniond(R).normalized(), M.topRightCorner<3, 1>()};
}

CameraModel read_lens(const params::Reader& cam) {
  const std::string model = cam.text("camera_model");
  if (model != "pinhole") {
    cam.fail("camera_model", "only 'pinhole' is supported, got '" + model +
                                 "' (Kalibr's omni, eucm and ds models are not)");
  }
  const std::string dm = cam.choice("distortion_model", {"fov", "radtan", "equidistant", "none"});
  Distortion d = Distortion::kNone;
  size_t n = 0;
  if (dm == "fov") d = Distortion::kFov, n = 1;
  if (dm == "radtan") d = Distortion::kRadtan, n = 4;
  if (dm == "equidistant") d = Distortion::kEquidistant, n = 4;
  const std::vector<double> coeffs =
      n > 0 ? cam.numbers("distortion_coeffs", n, Bounds::closed(-100, 100))
            : cam.number_list("distortion_coeffs", 0);
  if (n == 0 && !coeffs.empty()) cam.fail("distortion_coeffs", "expected an empty list for 'none'");
  if (d == Distortion::kFov && !(coeffs[0] > 0.0 && coeffs[0] < M_PI)) {
    cam.fail("distortion_coeffs", "the fov parameter w must be in (0, pi)");
  }
  // The size is checked before anything is allocated from it.
  const auto res = cam.numbers("resolution", 2, Bounds::closed(8, 8192));
  const int w = static_cast<int>(res[0]), h = static_cast<int>(res[1]);
  if (w != res[0] || h != res[1]) cam.fail("resolution", "expected integer pixel counts");
  const auto k = cam.numbers("intrinsics", 4);
  if (!(k[0] > 0 && k[1] > 0 && k[0] <= 1e5 && k[1] <= 1e5)) {
    cam.fail("intrinsics", "focal lengths must be in (0, 100000] pixels");
  }
  if (!(k[2] >= 0 && k[2] <= w && k[3] >= 0 && k[3] <= h)) {
    cam.fail("intrinsics", "the principal point must lie inside the " + std::to_string(w) + "x" +
                               std::to_string(h) + " image");
  }
  return CameraModel(w, h, k[0], k[1], k[2], k[3], d, coeffs);
}

CamSection read_section(const params::Reader& cam, int index, int count) {
  CamSection s;
  s.model = read_lens(cam);
  if (cam.has("T_cam_imu")) s.T_CI = rigid_transform(cam, "T_cam_imu");
  if (cam.has("T_cn_cnm1")) {
    if (index == 0) cam.fail("T_cn_cnm1", "cam0 has no previous camera to be relative to");
    s.T_CnCnm1 = rigid_transform(cam, "T_cn_cnm1");
  }
  const std::vector<double> overlaps =
      cam.has("cam_overlaps") ? cam.number_list("cam_overlaps", 0, Bounds::closed(0, count - 1))
                              : std::vector<double>{};
  for (double o : overlaps) {
    if (o != std::floor(o) || static_cast<int>(o) == index) {
      cam.fail("cam_overlaps", "expected indices of the other cameras of the chain (0-" +
                                   std::to_string(count - 1) + ", not " + std::to_string(index) +
                                   " itself)");
    }
  }
  s.timeshift_s = cam.number_or("timeshift_cam_imu", 0.0, Bounds::closed(-10, 10));
  (void)cam.optional_text("rostopic");
  s.rate_hz = cam.number_or("rate_hz", 10.0, Bounds::closed(0.1, 500));
  s.latency_s = cam.number_or("latency_ms", 50.0, Bounds::closed(0, 1000)) * 1e-3;
  cam.finish();
  return s;
}

bool close(const geometry::Pose& a, const geometry::Pose& b) {
  return (a.p - b.p).norm() < 1e-3 && a.q.angularDistance(b.q) < 1e-3;
}

}  // namespace

CameraConfig read_camera(const params::Reader& root, const std::string& camera_id) {
  int count = 0;
  while (count < kMaxCameras && root.has("cam" + std::to_string(count))) ++count;
  if (count == 0) (void)root.section("cam0");  // the usual "missing key" message
  std::vector<CamSection> cams;
  for (int i = 0; i < count; ++i) {
    cams.push_back(read_section(root.section("cam" + std::to_string(i)), i, count));
  }
  root.finish();  // anything else (cam17, a gap, a stray key) is an unknown key

  int chosen = -1;
  for (int i = 0; i < count; ++i) {
    if (camera_id == "cam" + std::to_string(i)) chosen = i;
  }
  if (chosen < 0) {
    root.fail("camera '" + camera_id + "' is not in this camchain (it has cam0" +
              (count > 1 ? "-cam" + std::to_string(count - 1) : std::string()) + ")");
  }
  // Where a camera gives both its T_cam_imu and its T_cn_cnm1, they must agree.
  for (int i = 1; i < count; ++i) {
    if (cams[i].T_CI && cams[i - 1].T_CI && cams[i].T_CnCnm1 &&
        !close(*cams[i].T_CnCnm1, *cams[i].T_CI * cams[i - 1].T_CI->inverse())) {
      root.section("cam" + std::to_string(i))
          .fail("T_cn_cnm1", "disagrees with the T_cam_imu of cam" + std::to_string(i) +
                                 " and cam" + std::to_string(i - 1) + " (by over 1 mm or 1 mrad)");
    }
  }
  // The chosen camera's extrinsics: its own T_cam_imu, or chained from the
  // nearest earlier camera that has one: T_cn_imu = T_cn_cnm1 * T_cnm1_imu.
  std::optional<geometry::Pose> T_CI;
  geometry::Pose chain;  // identity
  for (int i = chosen; i >= 0 && !T_CI; --i) {
    if (cams[i].T_CI) {
      T_CI = chain * *cams[i].T_CI;
    } else if (cams[i].T_CnCnm1) {
      chain = chain * *cams[i].T_CnCnm1;
    } else {
      break;
    }
  }
  if (!T_CI) {
    root.section(camera_id).fail(
        "T_cam_imu",
        "missing, and no T_cn_cnm1 chain leads to a camera that has it "
        "(use Kalibr's camchain-imucam.yaml, which has the IMU extrinsics)");
  }
  const CamSection& s = cams[chosen];
  CameraConfig c;
  c.model = s.model;
  c.T_BC = T_CI->inverse();
  c.timeshift_s = s.timeshift_s;
  c.rate_hz = s.rate_hz;
  c.latency_s = s.latency_s;
  return c;
}

Result<CameraConfig> load_camera_file(const std::string& path, const std::string& camera_id) {
  return params::load<CameraConfig>(path,
                                    [&](params::Reader& r) { return read_camera(r, camera_id); });
}

}  // namespace aerie::vision
