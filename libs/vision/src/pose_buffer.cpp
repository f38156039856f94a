#include "aerie/vision/pose_buffer.hpp"

#include <algorithm>

namespace aerie::vision {

void PoseBuffer::add(Timestamp t, const geometry::Pose& T_WB) {
  if (!poses_.empty() && t <= poses_.back().first) return;
  poses_.emplace_back(t, T_WB);
  while (!poses_.empty() && poses_.front().first < t - span_) poses_.pop_front();
}

std::optional<geometry::Pose> PoseBuffer::at(Timestamp t) const {
  if (poses_.empty() || t < poses_.front().first || t > poses_.back().first) return std::nullopt;
  auto hi = std::lower_bound(poses_.begin(), poses_.end(), t,
                             [](const auto& e, Timestamp x) { return e.first < x; });
  if (hi->first == t) return hi->second;
  const auto lo = std::prev(hi);
  const double f = (t - lo->first).seconds() / (hi->first - lo->first).seconds();
  geometry::Pose out;
  out.p = lo->second.p + f * (hi->second.p - lo->second.p);
  out.q = lo->second.q.slerp(f, hi->second.q).normalized();
  return out;
}

}  // namespace aerie::vision
