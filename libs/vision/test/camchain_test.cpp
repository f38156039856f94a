// Kalibr camchains as Kalibr writes them: several cameras, cam_overlaps,
// T_cn_cnm1 and rostopic in every section, and the IMU extrinsics either on
// every camera (camchain-imucam.yaml) or only through the chain.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "aerie/vision/camera_file.hpp"

namespace v = aerie::vision;
using Eigen::Vector3d;

namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}

// The downward camera of config/cameras/downward.yaml (cam0) and a second one
// 11 cm to its right along the image x axis, with the same orientation: a
// point at x in cam0 is at x - 0.11 in cam1.
const std::string kLens =
    "  camera_model: pinhole\n"
    "  distortion_model: radtan\n"
    "  distortion_coeffs: [-0.28, 0.07, 0.0002, 0.00002]\n"
    "  intrinsics: [458.0, 457.0, 367.0, 248.0]\n"
    "  resolution: [752, 480]\n";
const std::string kCam0Imu =
    "  T_cam_imu:\n  - [0.0, -1.0, 0.0, 0.0]\n  - [-1.0, 0.0, 0.0, 0.05]\n"
    "  - [0.0, 0.0, -1.0, -0.08]\n  - [0.0, 0.0, 0.0, 1.0]\n";
const std::string kCam1Imu =
    "  T_cam_imu:\n  - [0.0, -1.0, 0.0, -0.11]\n  - [-1.0, 0.0, 0.0, 0.05]\n"
    "  - [0.0, 0.0, -1.0, -0.08]\n  - [0.0, 0.0, 0.0, 1.0]\n";
const std::string kCam1FromCam0 =
    "  T_cn_cnm1:\n  - [1.0, 0.0, 0.0, -0.11]\n  - [0.0, 1.0, 0.0, 0.0]\n"
    "  - [0.0, 0.0, 1.0, 0.0]\n  - [0.0, 0.0, 0.0, 1.0]\n";

std::string cam0() {
  return "cam0:\n" + kCam0Imu + "  cam_overlaps: [1]\n" + kLens +
         "  rostopic: /cam0/image_raw\n  timeshift_cam_imu: -0.0016\n";
}
std::string cam1(const std::string& extrinsics) {
  return "cam1:\n" + extrinsics + "  cam_overlaps: [0]\n" + kLens +
         "  rostopic: /cam1/image_raw\n  timeshift_cam_imu: -0.0016\n";
}

// cam1's centre in the body frame: cam0's (0.05, 0, -0.08) plus 0.11 m along
// cam0's x axis, which points to the body's -y.
const Vector3d kCam1Centre_B(0.05, -0.11, -0.08);

TEST(Camchain, ImucamStereoGivesEitherCamera) {
  const std::string p = write_temp("stereo_imucam.yaml", cam0() + cam1(kCam1Imu + kCam1FromCam0));
  auto c0 = v::load_camera_file(p);
  ASSERT_TRUE(c0.ok()) << c0.error().message;
  EXPECT_LT((c0->T_BC.p - Vector3d(0.05, 0, -0.08)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(c0->timeshift_s, -0.0016);
  auto c1 = v::load_camera_file(p, "cam1");
  ASSERT_TRUE(c1.ok()) << c1.error().message;
  EXPECT_LT((c1->T_BC.p - kCam1Centre_B).norm(), 1e-12);
  EXPECT_EQ(c1->model.distortion(), v::Distortion::kRadtan);
}

TEST(Camchain, ACameraWithoutItsOwnImuExtrinsicsIsChainedToCam0) {
  const std::string p = write_temp("stereo_chain.yaml", cam0() + cam1(kCam1FromCam0));
  auto c1 = v::load_camera_file(p, "cam1");
  ASSERT_TRUE(c1.ok()) << c1.error().message;
  EXPECT_LT((c1->T_BC.p - kCam1Centre_B).norm(), 1e-12);
}

TEST(Camchain, InconsistentOrIncompleteChainsAreRefusedByKey) {
  auto err = [](const std::string& name, const std::string& text, const std::string& id) {
    const std::string p = write_temp(name, text);
    auto c = v::load_camera_file(p, id);
    return std::make_pair(p, c.ok() ? std::string("ok") : c.error().message);
  };
  // cam1's T_cam_imu says 11 cm, its T_cn_cnm1 says 20 cm.
  std::string wrong = kCam1FromCam0;
  wrong.replace(wrong.find("-0.11"), 5, "-0.20");
  auto [p1, e1] = err("cc1.yaml", cam0() + cam1(kCam1Imu + wrong), "cam0");
  EXPECT_NE(e1.find(p1 + ":21: cam1.T_cn_cnm1: disagrees with the T_cam_imu of cam1 and cam0"),
            std::string::npos)
      << e1;
  auto [p2, e2] = err("cc2.yaml", cam0() + cam1(kCam1Imu), "cam2");
  EXPECT_NE(e2.find(p2 + ":1: camera 'cam2' is not in this camchain (it has cam0-cam1)"),
            std::string::npos)
      << e2;
  // Kalibr's camera-only camchain.yaml has no IMU extrinsics at all.
  std::string no_imu = cam0();
  no_imu.erase(no_imu.find("  T_cam_imu"), kCam0Imu.size());
  auto [p3, e3] = err("cc3.yaml", no_imu + cam1(kCam1FromCam0), "cam1");
  EXPECT_NE(e3.find("cam1.T_cam_imu: missing, and no T_cn_cnm1 chain leads to a camera"),
            std::string::npos)
      << e3;
  auto [p4, e4] = err("cc4.yaml", "cam0:\n" + kCam0Imu + kCam1FromCam0 + kLens, "cam0");
  EXPECT_NE(e4.find("cam0.T_cn_cnm1: cam0 has no previous camera"), std::string::npos) << e4;
  std::string self = cam1(kCam1Imu);
  self.replace(self.find("cam_overlaps: [0]"), 17, "cam_overlaps: [1]");
  auto [p5, e5] = err("cc5.yaml", cam0() + self, "cam0");
  EXPECT_NE(e5.find("cam1.cam_overlaps: expected indices of the other cameras"), std::string::npos)
      << e5;
  // A gap in the numbering leaves cam2 an unknown key.
  std::string gap = cam1(kCam1Imu);
  gap.replace(0, 4, "cam2");
  std::string alone = cam0();
  alone.erase(alone.find("  cam_overlaps: [1]\n"), 19);
  auto [p6, e6] = err("cc6.yaml", alone + gap, "cam0");
  EXPECT_NE(e6.find("cam2: unknown key"), std::string::npos) << e6;
  std::string omni = cam0();
  omni.replace(omni.find("pinhole"), 7, "omni");
  auto [p7, e7] = err("cc7.yaml", omni, "cam0");
  EXPECT_NE(e7.find("cam0.camera_model: only 'pinhole' is supported, got 'omni'"),
            std::string::npos)
      << e7;
}

TEST(Camchain, SizesAndIntrinsicsAreBoundedBeforeUse) {
  auto err = [](const std::string& name, const std::string& from, const std::string& to) {
    std::string text = cam0();
    text.replace(text.find(from), from.size(), to);
    const std::string p = write_temp(name, text);
    auto c = v::load_camera_file(p);
    return c.ok() ? std::string("ok") : c.error().message;
  };
  EXPECT_NE(err("cs1.yaml", "[752, 480]", "[20000, 20000]")
                .find("cam0.resolution: expected numbers in [8, 8192], got '20000'"),
            std::string::npos);
  EXPECT_NE(err("cs2.yaml", "458.0, 457.0", "1e300, 457.0")
                .find("cam0.intrinsics: focal lengths must be in (0, 100000] pixels"),
            std::string::npos);
  EXPECT_NE(err("cs3.yaml", "367.0, 248.0", "367.0, 900.0")
                .find("cam0.intrinsics: the principal point must lie inside the 752x480 image"),
            std::string::npos);
}

}  // namespace
