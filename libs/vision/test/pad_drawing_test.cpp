// The pad's tag painter: its short cut for level tags (skip the points
// outside a tag's square before transforming them) must not change a single
// point against the plain rule, for level, raised and tilted tags alike.

#include "aerie/vision/pad_drawing.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace v = aerie::vision;

namespace {

// The plain rule: the first tag whose bitmap square holds the point.
std::optional<bool> reference_black_at(const v::TagBundle& b, const v::TagFamily& f, double x,
                                       double y) {
  for (const auto& t : b.tags) {
    const Eigen::Vector3d q = t.T_PT.inverse() * Eigen::Vector3d(x, y, 0.0);
    const double cell = t.size_m / f.width_at_border();
    const double half = 0.5 * cell * f.total_width();
    if (std::abs(q.x()) >= half || std::abs(q.y()) >= half) continue;
    const int col = std::clamp(static_cast<int>((q.x() + half) / cell), 0, f.total_width() - 1);
    const int row = std::clamp(static_cast<int>((half - q.y()) / cell), 0, f.total_width() - 1);
    return f.bitmap(t.id).at<uint8_t>(row, col) < 128;
  }
  return std::nullopt;
}

v::BundleTag tag(int id, double size_m, const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  v::BundleTag t;
  t.id = id;
  t.size_m = size_m;
  t.T_PT.p = p;
  t.T_PT.q = q;
  return t;
}

TEST(TagPainter, AgreesWithThePlainRuleAtEveryPoint) {
  const auto family = v::TagFamily::create("tag36h11").value();
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  v::TagBundle b;
  b.tags = {
      tag(0, 0.10, {0.10, -0.05, 0.0}, Eigen::Quaterniond(AngleAxisd(0.5, Vector3d::UnitZ()))),
      tag(1, 0.08, {-0.20, 0.10, 0.02}, Eigen::Quaterniond::Identity()),  // raised
      tag(2, 0.12, {0.05, 0.20, 0.0},  // tilted 20 degrees about x
          Eigen::Quaterniond(AngleAxisd(0.35, Vector3d::UnitX())))};
  const v::TagPainter painter(b, *family);
  int on_a_tag = 0;
  for (int i = 0; i < 500; ++i) {
    for (int j = 0; j < 500; ++j) {
      const double x = -0.35 + 0.0014 * i, y = -0.35 + 0.0014 * j;
      const auto got = painter.black_at(x, y);
      ASSERT_EQ(got, reference_black_at(b, *family, x, y)) << "at " << x << ", " << y;
      on_a_tag += got.has_value();
    }
  }
  EXPECT_GT(on_a_tag, 10000);  // the grid does cross the tags
}

}  // namespace
