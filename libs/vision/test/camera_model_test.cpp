#include "aerie/vision/camera_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "aerie/core/random.hpp"
#include "aerie/vision/undistorter.hpp"

namespace v = aerie::vision;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

std::vector<v::CameraModel> models() {
  return {
      v::CameraModel(752, 480, 400, 400, 376, 240, v::Distortion::kFov, {0.92}),
      v::CameraModel(752, 480, 420, 418, 370, 245, v::Distortion::kRadtan,
                     {-0.28, 0.07, 1e-3, -5e-4}),
      v::CameraModel(752, 480, 300, 300, 376, 240, v::Distortion::kEquidistant,
                     {0.01, -0.005, 0.002, -0.0005}),
      v::CameraModel(752, 480, 400, 400, 376, 240, v::Distortion::kNone, {}),
  };
}

TEST(CameraModel, ProjectUnprojectRoundTripsTo1e9ForEveryModel) {
  aerie::Rng rng(1);
  for (const auto& m : models()) {
    int checked = 0;
    for (int i = 0; i < 5000; ++i) {
      const Vector2d px(rng.uniform(0, m.width()), rng.uniform(0, m.height()));
      const Vector3d ray = m.unproject(px);
      EXPECT_NEAR(ray.norm(), 1.0, 1e-12);
      const auto back = m.project(ray * rng.uniform(0.5, 20.0));
      ASSERT_TRUE(back.has_value()) << v::to_string(m.distortion());
      ASSERT_LT((*back - px).norm(), 1e-9)
          << v::to_string(m.distortion()) << " at " << px.transpose();
      // And from 3D: a point in view goes to a pixel and back to its ray.
      const Vector3d p(rng.uniform(-1, 1), rng.uniform(-0.6, 0.6), 1.0);
      if (const auto q = m.project(p)) {
        EXPECT_LT((m.unproject(*q) - p.normalized()).norm(), 1e-9);
        ++checked;
      }
    }
    EXPECT_GT(checked, 1000);
  }
}

TEST(CameraModel, DefaultLensHasAbout100DegreesAcross) {
  const v::CameraModel m(752, 480, 400, 400, 376, 240, v::Distortion::kFov, {0.92});
  EXPECT_NEAR(2.0 * m.horizontal_half_fov() * 180.0 / M_PI, 100.0, 2.0);
}

TEST(Undistorter, MapMatchesTheModel) {
  for (const auto& m : models()) {
    const v::Undistorter u(m, m.rectified());
    for (int vv = 10; vv < 480; vv += 47) {
      for (int uu = 10; uu < 752; uu += 61) {
        // Target pixel -> ray of the pinhole -> raw pixel by the model.
        const Vector3d ray((uu - m.pu()) / m.fu(), (vv - m.pv()) / m.fv(), 1.0);
        const auto expected = m.project(ray);
        if (!expected) continue;
        const cv::Point2f src = u.source_of(uu, vv);
        EXPECT_NEAR(src.x, expected->x(), 1e-3);
        EXPECT_NEAR(src.y, expected->y(), 1e-3);
      }
    }
  }
}

TEST(Undistorter, StraightLinesComeOutStraight) {
  // A grid of straight lines drawn through the distorted lens is straight after undistortion.
  const v::CameraModel m(752, 480, 400, 400, 376, 240, v::Distortion::kFov, {0.92});
  cv::Mat raw(480, 752, CV_8UC1, cv::Scalar(255));
  // Draw the image of the 3D line X = 0.3 Z (a vertical line) point by point.
  for (double y = -0.55; y <= 0.55; y += 0.0005) {
    const auto px = m.project(Vector3d(0.3, y, 1.0));
    if (px)
      raw.at<uint8_t>(static_cast<int>(std::lround(px->y())),
                      static_cast<int>(std::lround(px->x()))) = 0;
  }
  const v::Undistorter u(m, m.rectified());
  cv::Mat out;
  u.undistort(raw, out);
  // Every dark pixel of the output lies within 1 px of the column u = pu + 0.3 fu.
  const double col = m.pu() + 0.3 * m.fu();
  int dark = 0;
  for (int r = 0; r < out.rows; ++r) {
    for (int c = 0; c < out.cols; ++c) {
      if (out.at<uint8_t>(r, c) < 128) {
        ++dark;
        EXPECT_LT(std::abs(c - col), 1.5) << r;
      }
    }
  }
  EXPECT_GT(dark, 100);
}

}  // namespace
