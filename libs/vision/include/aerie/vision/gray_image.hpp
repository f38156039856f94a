#pragma once
/// Between the plain images of msgs (msgs::GrayImage, which carries no
/// OpenCV into whatever includes it) and OpenCV's, where the vision works.

#include <opencv2/core.hpp>

#include "aerie/msgs/camera_frame.hpp"

namespace aerie::vision {

/// An OpenCV header over the image's pixels, no copy: valid while `image`
/// lives and is not resized. Not to be written through.
[[nodiscard]] inline cv::Mat view_of(const msgs::GrayImage& image) {
  if (image.empty()) return {};
  return cv::Mat(image.height_px, image.width_px, CV_8UC1,
                 const_cast<uint8_t*>(image.pixels.data()));
}

/// A copy of an 8-bit single-channel OpenCV image.
[[nodiscard]] inline msgs::GrayImage gray_image_of(const cv::Mat& m) {
  CV_Assert(m.empty() || m.type() == CV_8UC1);
  msgs::GrayImage out;
  out.width_px = m.cols;
  out.height_px = m.rows;
  out.pixels.resize(m.total());
  for (int r = 0; r < m.rows; ++r) {
    const uint8_t* row = m.ptr<uint8_t>(r);
    std::copy(row, row + m.cols, out.pixels.begin() + static_cast<std::ptrdiff_t>(r) * m.cols);
  }
  return out;
}

}  // namespace aerie::vision
