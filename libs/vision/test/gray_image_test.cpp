// msgs::GrayImage <-> cv::Mat (gray_image.hpp): a copy in, a view out.

#include "aerie/vision/gray_image.hpp"

#include <gtest/gtest.h>

namespace {

using aerie::vision::gray_image_of;
using aerie::vision::view_of;

TEST(GrayImage, ACopyKeepsEveryPixelInPlace) {
  cv::Mat m(3, 5, CV_8UC1);
  for (int v = 0; v < m.rows; ++v)
    for (int u = 0; u < m.cols; ++u) m.at<uint8_t>(v, u) = static_cast<uint8_t>(10 * v + u);
  const aerie::msgs::GrayImage g = gray_image_of(m);
  EXPECT_EQ(g.width_px, 5);
  EXPECT_EQ(g.height_px, 3);
  ASSERT_EQ(g.pixels.size(), 15u);
  EXPECT_EQ(g.at(4, 2), 24);
  EXPECT_EQ(g.at(0, 1), 10);
  // The view is the same pixels, not a copy of them.
  const cv::Mat back = view_of(g);
  EXPECT_EQ(back.data, g.pixels.data());
  EXPECT_EQ(cv::norm(back, m, cv::NORM_INF), 0.0);
}

TEST(GrayImage, ARegionOfALargerImageIsCopiedRowByRow) {
  cv::Mat big(4, 6, CV_8UC1);
  for (int i = 0; i < 24; ++i) big.data[i] = static_cast<uint8_t>(i);
  const cv::Mat roi = big(cv::Rect(1, 1, 3, 2));  // not continuous
  const aerie::msgs::GrayImage g = gray_image_of(roi);
  EXPECT_EQ(g.pixels, (std::vector<uint8_t>{7, 8, 9, 13, 14, 15}));
}

TEST(GrayImage, EmptyStaysEmpty) {
  EXPECT_TRUE(gray_image_of(cv::Mat()).empty());
  EXPECT_TRUE(view_of(aerie::msgs::GrayImage{}).empty());
}

}  // namespace
