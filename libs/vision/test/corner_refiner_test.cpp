// The bitmap fit of corner_refiner.hpp on tags imaged independently of the
// simulator: the bitmap warped at 8x resolution by a known homography,
// blurred by a Gaussian, averaged down to pixels (each pixel integrates its
// area), with sensor noise.

#include "aerie/vision/corner_refiner.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "aerie/core/random.hpp"
#include "aerie/vision/tag_family.hpp"

namespace v = aerie::vision;
using Eigen::Vector2d;

namespace {

constexpr int kSuper = 8;

struct Imaged {
  cv::Mat gray;
  std::array<Vector2d, 4> corners;  // true, integer pixel centres
};

// A tag whose black border square has `side_px`, turned by `angle_rad`, its
// far edge foreshortened by `keystone` (fraction), centred near (cx, cy).
Imaged image_tag(const v::TagFamily& family, int id, double side_px, double angle_rad,
                 double keystone, double blur_px, double noise_dn, aerie::Rng& rng,
                 int surround = 255) {
  const cv::Mat bitmap = family.bitmap(id);
  const int total = bitmap.cols, w = family.width_at_border();
  const int size = 96;
  const Vector2d centre(47.3, 45.8);
  // Corners of the black border square in low-resolution pixels.
  const double h = 0.5 * side_px;
  const Vector2d local[4] = {{-h, h}, {h, h}, {h * (1 - keystone), -h}, {-h * (1 - keystone), -h}};
  Imaged out;
  for (int k = 0; k < 4; ++k) {
    const Vector2d r(std::cos(angle_rad) * local[k].x() - std::sin(angle_rad) * local[k].y(),
                     std::sin(angle_rad) * local[k].x() + std::cos(angle_rad) * local[k].y());
    out.corners[k] = centre + r;
  }
  // The bitmap's cell grid (cell (c, r) spans [c, c+1] x [r, r+1]) to the
  // high-resolution image: the black border square's corners, bitmap order
  // (-,-), (+,-), (+,+), (-,+) in the tag frame, +y towards row 0.
  const double lo = 0.5 * (total - w), hi = lo + w;
  const std::vector<cv::Point2f> cells{{float(lo), float(hi)},
                                       {float(hi), float(hi)},
                                       {float(hi), float(lo)},
                                       {float(lo), float(lo)}};
  std::vector<cv::Point2f> super;
  for (const auto& c : out.corners) {
    super.emplace_back(float((c.x() + 0.5) * kSuper - 0.5), float((c.y() + 0.5) * kSuper - 0.5));
  }
  const cv::Mat H = cv::getPerspectiveTransform(cells, super);
  cv::Mat bits(total * 64, total * 64, CV_8UC1);
  cv::resize(bitmap, bits, bits.size(), 0, 0, cv::INTER_NEAREST);
  // Bitmap pixel x has its centre at cell (x + 0.5) / 64.
  const cv::Mat scale =
      (cv::Mat_<double>(3, 3) << 1.0 / 64, 0, 0.5 / 64, 0, 1.0 / 64, 0.5 / 64, 0, 0, 1);
  cv::Mat big;
  cv::warpPerspective(bits, big, H * scale, cv::Size(size * kSuper, size * kSuper),
                      cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(surround));
  cv::Mat bigf;
  big.convertTo(bigf, CV_32F, 150.0 / 255.0, 40.0);  // black 40, white 190
  cv::GaussianBlur(bigf, bigf, cv::Size(0, 0), blur_px * kSuper);
  cv::Mat small;
  cv::resize(bigf, small, cv::Size(size, size), 0, 0, cv::INTER_AREA);
  for (int r = 0; r < size; ++r) {
    for (int c = 0; c < size; ++c) small.at<float>(r, c) += float(rng.normal(0.0, noise_dn));
  }
  small.convertTo(out.gray, CV_8UC1);
  return out;
}

double worst_error(const std::array<Vector2d, 4>& a, const std::array<Vector2d, 4>& b) {
  double e = 0.0;
  for (int k = 0; k < 4; ++k) e = std::max(e, (a[k] - b[k]).norm());
  return e;
}

// Started up to 0.3 px off (as libapriltag's corners of such tags are), the
// fit lands within a few hundredths of a pixel.
TEST(CornerRefiner, RecoversCornersOfSmallBlurredTags) {
  auto family = v::TagFamily::create("tag36h11").value();
  aerie::Rng rng(3);
  double worst = 0.0, total_sq = 0.0;
  int n = 0;
  for (double side : {12.0, 16.0, 22.0, 30.0}) {
    double worst_here = 0.0, sum_sq = 0.0;
    for (int trial = 0; trial < 6; ++trial) {
      const double angle = rng.uniform(-3.1, 3.1), keystone = rng.uniform(0.0, 0.08);
      const Imaged im =
          image_tag(*family, 5 + trial, side, angle, keystone, rng.uniform(0.5, 1.0), 1.5, rng);
      // Start where a detector would: up to 0.3 px off.
      std::array<Vector2d, 4> start = im.corners;
      for (auto& c : start) c += Vector2d(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
      const auto fit = v::refine_tag_corners(im.gray, family->bitmap(5 + trial),
                                             family->width_at_border(), start);
      ASSERT_TRUE(fit.has_value()) << side << " px";
      EXPECT_LT(fit->rms_after, fit->rms_before);
      const double e = worst_error(fit->corners, im.corners);
      worst_here = std::max(worst_here, e);
      for (int k = 0; k < 4; ++k) sum_sq += (fit->corners[k] - im.corners[k]).squaredNorm();
      ++n;
    }
    std::printf("%4.0f px: RMS corner error %.3f px, worst %.3f px\n", side,
                std::sqrt(sum_sq / 24.0), worst_here);
    worst = std::max(worst, worst_here);
    total_sq += sum_sq;
  }
  const double rms = std::sqrt(total_sq / (4.0 * n));
  std::printf("%d tags of 12-30 px: RMS corner error %.3f px, worst %.3f px\n", n, rms, worst);
  EXPECT_LT(rms, 0.03);
  EXPECT_LT(worst, 0.08);
}

// Beyond the tag's one-cell white border lies whatever the tag is mounted on:
// the fit has a level for it, so a black, grey or white surround is alike.
TEST(CornerRefiner, ToleratesASurroundThatIsNotWhite) {
  auto family = v::TagFamily::create("tag36h11").value();
  for (int surround : {0, 100, 255}) {
    aerie::Rng rng(9);
    double sum_sq = 0.0;
    int n = 0;
    for (double side : {12.0, 16.0, 22.0, 30.0}) {
      for (int trial = 0; trial < 4; ++trial) {
        const Imaged im =
            image_tag(*family, 3, side, rng.uniform(-3.1, 3.1), rng.uniform(0.0, 0.08),
                      rng.uniform(0.5, 1.0), 1.5, rng, surround);
        std::array<Vector2d, 4> start = im.corners;
        for (auto& c : start) c += Vector2d(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
        const auto fit =
            v::refine_tag_corners(im.gray, family->bitmap(3), family->width_at_border(), start);
        ASSERT_TRUE(fit.has_value()) << side << " px, surround " << surround;
        for (int k = 0; k < 4; ++k) sum_sq += (fit->corners[k] - im.corners[k]).squaredNorm();
        n += 4;
      }
    }
    const double rms = std::sqrt(sum_sq / n);
    std::printf("surround %3d grey levels: RMS corner error %.3f px\n", surround, rms);
    EXPECT_LT(rms, 0.03) << surround;
  }
}

TEST(CornerRefiner, FitsTheBlurOfTheImage) {
  auto family = v::TagFamily::create("tag36h11").value();
  aerie::Rng rng(5);
  for (double blur : {0.6, 1.0, 1.5}) {
    const Imaged im = image_tag(*family, 0, 24.0, 0.4, 0.0, blur, 0.5, rng);
    const auto fit =
        v::refine_tag_corners(im.gray, family->bitmap(0), family->width_at_border(), im.corners);
    ASSERT_TRUE(fit.has_value());
    EXPECT_NEAR(fit->sigma_px, blur, 0.1 * blur) << blur;
  }
}

TEST(CornerRefiner, RefusesWhatItCannotFit) {
  auto family = v::TagFamily::create("tag36h11").value();
  aerie::Rng rng(7);
  const Imaged im = image_tag(*family, 0, 20.0, 0.0, 0.0, 0.8, 1.0, rng);
  const cv::Mat bitmap = family->bitmap(0);
  const int w = family->width_at_border();
  // Degenerate corners, a colour image, a flat image, corners off the image.
  std::array<Vector2d, 4> line{Vector2d(10, 10), Vector2d(20, 20), Vector2d(30, 30),
                               Vector2d(40, 40)};
  EXPECT_FALSE(v::refine_tag_corners(im.gray, bitmap, w, line).has_value());
  cv::Mat colour;
  cv::cvtColor(im.gray, colour, cv::COLOR_GRAY2BGR);
  EXPECT_FALSE(v::refine_tag_corners(colour, bitmap, w, im.corners).has_value());
  const cv::Mat flat(im.gray.size(), CV_8UC1, cv::Scalar(128));
  EXPECT_FALSE(v::refine_tag_corners(flat, bitmap, w, im.corners).has_value());
  std::array<Vector2d, 4> away = im.corners;
  for (auto& c : away) c += Vector2d(500, 500);
  EXPECT_FALSE(v::refine_tag_corners(im.gray, bitmap, w, away).has_value());
  // The wrong tag's bitmap: the fit may converge, but must not move far.
  const auto wrong = v::refine_tag_corners(im.gray, family->bitmap(1), w, im.corners);
  if (wrong) {
    EXPECT_LT(worst_error(wrong->corners, im.corners), 1.0);
  }
}

}  // namespace
