#include "aerie/vision/tag_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace aerie::vision {

TrackingParams TrackingParams::read(const params::Reader& r) {
  using params::Bounds;
  TrackingParams p;
  p.enabled = r.boolean("enabled");
  p.full_search_every = static_cast<int>(r.integer("full_search_every", Bounds::closed(1, 10000)));
  p.margin_fraction = r.number("margin_fraction", Bounds::closed(0.0, 10.0));
  p.margin_px = r.number("margin_px", Bounds::closed(0.0, 1000.0));
  p.min_expected_side_px = r.number("min_expected_side_px", Bounds::closed(0.0, 10000.0));
  p.max_window_fraction = r.number("max_window_fraction", Bounds::open_closed(0.0, 1.0));
  r.finish();
  return p;
}

namespace {

cv::Rect2d box_of(const std::array<Eigen::Vector2d, 4>& corners) {
  double x0 = corners[0].x(), x1 = x0, y0 = corners[0].y(), y1 = y0;
  for (const auto& c : corners) {
    x0 = std::min(x0, c.x()), x1 = std::max(x1, c.x());
    y0 = std::min(y0, c.y()), y1 = std::max(y1, c.y());
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

bool contains(const std::vector<TagDetection>& found, int id) {
  return std::any_of(found.begin(), found.end(),
                     [id](const TagDetection& d) { return d.id == id; });
}

}  // namespace

TagTracker::TagTracker(const TagBundle& bundle, const CameraModel& pinhole, double reach_px,
                       const TrackingParams& params)
    : bundle_(bundle), pinhole_(pinhole), reach_px_(reach_px), params_(params) {}

std::vector<TagTracker::Predicted> TagTracker::predict(
    const std::optional<geometry::Pose>& T_CW) const {
  std::vector<Predicted> out;
  if (!T_CW || !T_WP_) {
    // No motion to predict with: where the tags were.
    for (const auto& d : last_) out.push_back({d.id, box_of(d.corners), true, true});
    return out;
  }
  const geometry::Pose T_CP = *T_CW * *T_WP_;
  const cv::Rect2d image(0, 0, pinhole_.width() - 1, pinhole_.height() - 1);
  for (const BundleTag& tag : bundle_.tags) {
    std::array<Eigen::Vector2d, 4> px;
    bool in_front = true;
    const auto corners = tag.corners_P();
    for (int k = 0; k < 4 && in_front; ++k) {
      const auto p = pinhole_.project(T_CP * corners[k]);
      in_front = p.has_value();
      if (p) px[k] = *p;
    }
    if (!in_front) continue;
    const cv::Rect2d box = box_of(px);
    if ((box & image).area() <= 0.0) continue;
    const bool whole_in_view = (box & image) == box;
    const bool big_enough = std::max(box.width, box.height) >= params_.min_expected_side_px;
    out.push_back(
        {tag.id, box, contains(last_, tag.id) && whole_in_view && big_enough, whole_in_view});
  }
  return out;
}

std::vector<cv::Rect> TagTracker::windows_around(const std::vector<Predicted>& tags) const {
  const int w = pinhole_.width(), h = pinhole_.height();
  std::vector<cv::Rect> windows;
  for (const Predicted& t : tags) {
    const double side = std::max(t.box.width, t.box.height);
    const double m = reach_px_ + std::max(params_.margin_px, params_.margin_fraction * side);
    const int x0 = std::max(0, static_cast<int>(std::floor(t.box.x - m)));
    const int y0 = std::max(0, static_cast<int>(std::floor(t.box.y - m)));
    const int x1 = std::min(w, static_cast<int>(std::ceil(t.box.br().x + m + 1)));
    const int y1 = std::min(h, static_cast<int>(std::ceil(t.box.br().y + m + 1)));
    if (x1 > x0 && y1 > y0) windows.emplace_back(x0, y0, x1 - x0, y1 - y0);
  }
  // Overlapping windows become their union.
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t i = 0; i < windows.size() && !merged; ++i) {
      for (size_t j = i + 1; j < windows.size() && !merged; ++j) {
        if ((windows[i] & windows[j]).area() == 0) continue;
        windows[i] |= windows[j];
        windows.erase(windows.begin() + static_cast<std::ptrdiff_t>(j));
        merged = true;
      }
    }
  }
  double area = 0.0;
  for (const cv::Rect& r : windows) area += r.area();
  if (area > params_.max_window_fraction * w * h) return {};
  return windows;
}

SearchPlan TagTracker::plan(const std::optional<geometry::Pose>& T_CW) const {
  SearchPlan plan;
  if (!params_.enabled || frames_since_whole_ + 1 >= params_.full_search_every) return plan;
  const std::vector<Predicted> tags = predict(T_CW);
  if (T_CW && T_WP_ &&
      std::none_of(tags.begin(), tags.end(), [](const Predicted& t) { return t.whole_in_view; })) {
    // The pad is known and no tag of it can be whole in view (the vehicle is
    // too low, or looking elsewhere): nothing a search could find.
    plan.whole_frame = false;
    return plan;
  }
  for (const Predicted& t : tags) {
    if (t.expected) plan.expected_ids.push_back(t.id);
  }
  if (plan.expected_ids.empty()) return plan;  // nothing a windowed search could be checked on
  plan.windows = windows_around(tags);
  plan.whole_frame = plan.windows.empty();
  return plan;
}

bool TagTracker::confirms(const SearchPlan& plan, const std::vector<TagDetection>& found) const {
  // Inside a window the search is the whole-frame search (TagDetector), so a
  // tag the windows miss could only be found elsewhere if the prediction
  // was wrong. It was right if an expected tag was found and every tag found
  // lies clear of its window's edge.
  const bool any_expected = std::any_of(found.begin(), found.end(), [&](const TagDetection& d) {
    return std::find(plan.expected_ids.begin(), plan.expected_ids.end(), d.id) !=
           plan.expected_ids.end();
  });
  if (plan.windows.empty()) return true;  // nothing in view
  if (!any_expected) return false;
  // The image's own edge cuts the whole-frame search the same way.
  const cv::Rect2d image(0, 0, pinhole_.width(), pinhole_.height());
  return std::all_of(found.begin(), found.end(), [&](const TagDetection& d) {
    const cv::Rect2d box = box_of(d.corners);
    const double reach = reach_px_;
    const cv::Rect2d needed =
        cv::Rect2d(box.x - reach, box.y - reach, box.width + 2 * reach, box.height + 2 * reach) &
        image;
    return std::any_of(plan.windows.begin(), plan.windows.end(),
                       [&](const cv::Rect& w) { return (needed & cv::Rect2d(w)) == needed; });
  });
}

void TagTracker::update(const std::vector<TagDetection>& found, bool whole_frame,
                        const std::optional<geometry::Pose>& T_WP) {
  last_ = found;
  if (T_WP) T_WP_ = T_WP;  // the pad stays where it was last measured
  frames_since_whole_ = whole_frame ? 0 : frames_since_whole_ + 1;
}

}  // namespace aerie::vision
