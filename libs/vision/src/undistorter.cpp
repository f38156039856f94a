#include "aerie/vision/undistorter.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace aerie::vision {

Undistorter::Undistorter(const CameraModel& raw, const CameraModel& target)
    : raw_(raw), target_(target) {
  map_x_.create(target.height(), target.width(), CV_32FC1);
  map_y_.create(target.height(), target.width(), CV_32FC1);
  for (int v = 0; v < target.height(); ++v) {
    for (int u = 0; u < target.width(); ++u) {
      const Eigen::Vector2d x((u - target.pu()) / target.fu(), (v - target.pv()) / target.fv());
      const auto px = raw.project(Eigen::Vector3d(x.x(), x.y(), 1.0));
      map_x_.at<float>(v, u) = px ? static_cast<float>(px->x()) : -1.0f;
      map_y_.at<float>(v, u) = px ? static_cast<float>(px->y()) : -1.0f;
    }
  }
  cv::convertMaps(map_x_, map_y_, map_fixed_, map_interp_, CV_16SC2);
}

bool Undistorter::sees_raw(const Eigen::Vector2d& px, double margin_px) const {
  const int u = static_cast<int>(std::lround(px.x())), v = static_cast<int>(std::lround(px.y()));
  if (u < 0 || v < 0 || u >= target_.width() || v >= target_.height()) return false;
  const float x = map_x_.at<float>(v, u), y = map_y_.at<float>(v, u);
  return x >= margin_px && y >= margin_px && x <= raw_.width() - 1 - margin_px &&
         y <= raw_.height() - 1 - margin_px;
}

std::vector<TagDetection> Undistorter::inside(std::vector<TagDetection> detections,
                                              double margin_px) const {
  std::erase_if(detections, [&](const TagDetection& d) {
    for (const auto& c : d.corners) {
      if (!sees_raw(c, margin_px)) return true;
    }
    return false;
  });
  return detections;
}

void Undistorter::undistort(const cv::Mat& raw, cv::Mat& pinhole) const {
  cv::remap(raw, pinhole, map_fixed_, map_interp_, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
            cv::Scalar(0));
}

void Undistorter::undistort(const cv::Mat& raw, cv::Mat& pinhole, const cv::Rect& window) const {
  pinhole.create(target_.height(), target_.width(), raw.type());
  const cv::Rect w = window & cv::Rect(0, 0, target_.width(), target_.height());
  if (w.area() == 0) return;
  cv::Mat dst = pinhole(w);
  cv::remap(raw, dst, map_fixed_(w), map_interp_(w), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
            cv::Scalar(0));
}

}  // namespace aerie::vision
