#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "aerie/geometry/rotation.hpp"
#include "aerie/vision/camera_file.hpp"
#include "aerie/vision/tag_bundle.hpp"

namespace v = aerie::vision;
using Eigen::Vector3d;

namespace {

std::string cfg(const std::string& rel) {
  return std::string(AERIE_SOURCE_DIR) + "/config/" + rel;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}

TEST(CameraFile, LoadsTheDefaultCameraLookingDown) {
  auto c = v::load_camera_file(cfg("cameras/downward.yaml"));
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->model.width(), 752);
  EXPECT_EQ(c->model.distortion(), v::Distortion::kFov);
  // Optical axis straight down in the body frame; image up = forward.
  EXPECT_LT((c->T_BC.q * Vector3d::UnitZ() - Vector3d(0, 0, -1)).norm(), 1e-12);
  EXPECT_LT((c->T_BC.q * Vector3d(0, -1, 0) - Vector3d(1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((c->T_BC.p - Vector3d(0.05, 0, -0.08)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(c->rate_hz, 7.0);
}

TEST(CameraFile, BadCameraFilesNameFileLineAndKey) {
  const std::string head =
      "cam0:\n  camera_model: pinhole\n  intrinsics: [400, 400, 376, 240]\n"
      "  resolution: [752, 480]\n  T_cam_imu: [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]\n";
  auto err = [&](const std::string& name, const std::string& tail) {
    const std::string p = write_temp(name, head + tail);
    auto c = v::load_camera_file(p);
    return std::make_pair(p, c.ok() ? std::string("ok") : c.error().message);
  };
  auto [p1, e1] = err("c1.yaml", "  distortion_model: kb4\n  distortion_coeffs: [0.1]\n");
  EXPECT_EQ(
      e1,
      p1 + ":6: cam0.distortion_model: expected one of fov, radtan, equidistant, none, got 'kb4'");
  auto [p2, e2] = err("c2.yaml", "  distortion_model: radtan\n  distortion_coeffs: [0.1]\n");
  EXPECT_EQ(e2, p2 + ":7: cam0.distortion_coeffs: expected a list of 4 numbers, got a list");
  auto [p3, e3] =
      err("c3.yaml", "  distortion_model: fov\n  distortion_coeffs: [0.9]\n  fps: 10\n");
  EXPECT_NE(e3.find(p3 + ":8: cam0.fps: unknown key"), std::string::npos) << e3;
  const std::string p4 = write_temp(
      "c4.yaml",
      "cam0:\n  camera_model: pinhole\n  distortion_model: fov\n"
      "  distortion_coeffs: [0.9]\n  intrinsics: [400, 400, 376, 240]\n  resolution: [752, 480]\n"
      "  T_cam_imu: [[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]\n");
  auto c4 = v::load_camera_file(p4);
  ASSERT_FALSE(c4.ok());
  EXPECT_EQ(c4.error().message, p4 + ":7: cam0.T_cam_imu: expected a rigid transform (orthonormal "
                                     "rotation, last row 0 0 0 1)");
  auto [p5, e5] = err("c5.yaml", "  distortion_model: fov\n  distortion_coeffs: [4.0]\n");
  EXPECT_EQ(e5, p5 + ":7: cam0.distortion_coeffs: the fov parameter w must be in (0, pi)");
}

TEST(TagBundle, LoadsBothConfigBundlesWithTheirCorners) {
  auto f = v::load_bundle_file(cfg("bundles/flight.yaml"));
  ASSERT_TRUE(f.ok()) << f.error().message;
  EXPECT_EQ(f->tags.size(), 4u);
  EXPECT_EQ(f->family, "tag36h11");
  const auto c = f->find(0)->corners_P();
  EXPECT_LT((c[0] - Vector3d(0.85 - 0.24, 0.12 - 0.24, 0)).norm(), 1e-12);  // bottom-left first
  EXPECT_LT((c[2] - Vector3d(0.85 + 0.24, 0.12 + 0.24, 0)).norm(), 1e-12);
  auto i = v::load_bundle_file(cfg("bundles/improved.yaml"));
  ASSERT_TRUE(i.ok()) << i.error().message;
  EXPECT_EQ(i->tags.size(), 8u);
  // The written YAML reads back to the same layout.
  const std::string p = write_temp("b_round.yaml", f->to_yaml());
  auto back = v::load_bundle_file(p);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_LT((back->find(3)->T_PT.p - f->find(3)->T_PT.p).norm(), 1e-9);
}

TEST(TagBundle, BadBundleFilesNameFileLineAndKey) {
  auto err = [&](const std::string& name, const std::string& text) {
    const std::string p = write_temp(name, text);
    auto b = v::load_bundle_file(p);
    return std::make_pair(p, b.ok() ? std::string("ok") : b.error().message);
  };
  auto [p1, e1] = err("b1.yaml", "family: tag99\ntag_bundles:\n  - name: x\n    layout: []\n");
  EXPECT_EQ(e1, p1 + ":1: family: unknown tag family 'tag99' (expected tag36h11, tag25h9, tag16h5 "
                     "or tagStandard41h12)");
  auto [p2, e2] = err("b2.yaml",
                      "tag_bundles:\n  - name: x\n    layout:\n"
                      "      - {id: 0, size: -1, x: 0, y: 0, z: 0, qw: 1, qx: 0, qy: 0, qz: 0}\n");
  EXPECT_EQ(e2, p2 + ":4: tag_bundles[0].layout[0].size: expected a number in (0, 2], got '-1'");
  auto [p3, e3] = err("b3.yaml",
                      "tag_bundles:\n  - name: x\n    layout:\n"
                      "      - {id: 0, size: 1, x: 0, y: 0, z: 0, qw: 1, qx: 0, qy: 0, qz: 0}\n"
                      "      - {id: 0, size: 1, x: 1, y: 0, z: 0, qw: 1, qx: 0, qy: 0, qz: 0}\n");
  EXPECT_EQ(e3, p3 + ":5: tag_bundles[0].layout[1].id: tag id appears twice in the bundle");
  auto [p4, e4] = err("b4.yaml",
                      "tag_bundles:\n  - name: x\n    layout:\n"
                      "      - {id: 0, size: 1, x: 0, y: 0, qw: 1, qx: 0, qy: 0, qz: 0}\n");
  EXPECT_EQ(
      e4,
      p4 + ":4: missing required key 'tag_bundles[0].layout[0].z' in 'tag_bundles[0].layout[0]'");
  auto [p5, e5] = err("b5.yaml",
                      "tag_bundles:\n  - name: x\n    layout:\n"
                      "      - {id: 0, size: 1, x: 0, y: 0, z: 0, qw: 2, qx: 0, qy: 0, qz: 0}\n");
  EXPECT_EQ(e5, p5 + ":4: tag_bundles[0].layout[0].qw: the quaternion must have unit norm");
  auto [p6, e6] = err("b6.yaml",
                      "tag_bundles:\n  - name: x\n    layout:\n"
                      "      - {id: 900, size: 1, x: 0, y: 0, z: 0, qw: 1, qx: 0, qy: 0, qz: 0}\n");
  EXPECT_EQ(e6, p6 + ":4: tag_bundles[0].layout[0].id: expected an integer in [0, 586], got '900'");
}

}  // namespace
