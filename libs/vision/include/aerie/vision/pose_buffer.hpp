#pragma once
/// A short history of vehicle poses, so that a measurement made from an image
/// is combined with the pose the vehicle had when the image was exposed, not
/// the pose it has when the detection finishes (latency compensation, §4.1).

#include <deque>
#include <optional>

#include "aerie/core/timestamp.hpp"
#include "aerie/geometry/pose.hpp"

namespace aerie::vision {

class PoseBuffer {
 public:
  explicit PoseBuffer(Duration span = Duration::seconds(2.0)) : span_(span) {}

  /// Adds T_WB at t (times must increase); drops poses older than the span.
  void add(Timestamp t, const geometry::Pose& T_WB);
  /// T_WB at t, interpolated (linear position, slerp attitude); nullopt
  /// outside the buffered interval.
  [[nodiscard]] std::optional<geometry::Pose> at(Timestamp t) const;
  [[nodiscard]] size_t size() const { return poses_.size(); }
  void clear() { poses_.clear(); }

 private:
  Duration span_;
  std::deque<std::pair<Timestamp, geometry::Pose>> poses_;
};

}  // namespace aerie::vision
