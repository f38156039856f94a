#pragma once
/// Where to look for the bundle in the next frame. libapriltag's cost grows
/// with the textured ground it has to segment, not with the tags, so once
/// the bundle has been found the next frame is searched only in windows
/// around where its tags are predicted: the pad pose in the world from the
/// last frame, seen from the vehicle pose of this one. The whole frame is
/// searched every `full_search_every` frames (32, 4.6 s at the 7 Hz camera:
/// a net for a wrong prediction that a window still confirms, since a
/// window that finds nothing where tags were expected already falls back
/// to the whole frame), whenever there is no prediction, and again on the same frame
/// whenever the windowed search does not confirm the prediction. Inside a
/// window the search is exactly the whole-frame search, so a confirmed
/// tracked frame reports what a whole-frame search would. Where no tag of
/// the pad, as last measured, can be whole in view, nothing is searched.

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "aerie/core/params.hpp"
#include "aerie/geometry/pose.hpp"
#include "aerie/vision/camera_model.hpp"
#include "aerie/vision/tag_bundle.hpp"
#include "aerie/vision/tag_detector.hpp"

namespace aerie::vision {

struct TrackingParams {
  friend bool operator==(const TrackingParams&, const TrackingParams&) = default;
  bool enabled = true;         ///< false: every frame is a whole-frame search
  int full_search_every = 32;  ///< frames; 1 = every frame
  /// Around each predicted tag, beyond the detector's reach
  /// (TagDetector::window_reach_px): this fraction of its longest side, at
  /// least `margin_px`. The prediction moves with the vehicle's estimated
  /// motion, so the margin is for the estimate's drift over one frame.
  double margin_fraction = 0.3;
  double margin_px = 8.0;
  /// Tags predicted smaller than this are not expected to be found (they
  /// are still searched when inside a window) [px, longest side].
  double min_expected_side_px = 12.0;
  /// Above this fraction of the frame the windows are dropped for one
  /// whole-frame search (cheaper than many overlapping windows).
  double max_window_fraction = 0.5;

  /// Reads the vehicle file's `vision.tracking` section (finished).
  [[nodiscard]] static TrackingParams read(const params::Reader& r);
};

/// One frame's search: whole frame, or these windows (disjoint; none when
/// no tag of the known pad can be whole in view).
struct SearchPlan {
  bool whole_frame = true;
  std::vector<cv::Rect> windows;
  std::vector<int> expected_ids;  ///< tags seen last frame and predicted well in view
};

class TagTracker {
 public:
  /// `pinhole`: the distortion-free camera the detector searches in;
  /// `reach_px`: how far around a tag it looks (TagDetector::window_reach_px).
  TagTracker(const TagBundle& bundle, const CameraModel& pinhole, double reach_px,
             const TrackingParams& params);

  /// The search for the next frame. `T_CW`: the camera pose at its exposure
  /// (from the vehicle estimate), when known.
  [[nodiscard]] SearchPlan plan(const std::optional<geometry::Pose>& T_CW) const;
  /// True when a windowed search confirms its prediction: it found a tag it
  /// expected, and every tag it found lies clear of its window's edge. If
  /// not, the frame is searched again whole.
  [[nodiscard]] bool confirms(const SearchPlan& plan, const std::vector<TagDetection>& found) const;
  /// What the frame gave: its detections, whether the whole frame was
  /// searched, and the pad pose in the world when it was estimated.
  void update(const std::vector<TagDetection>& found, bool whole_frame,
              const std::optional<geometry::Pose>& T_WP);

 private:
  struct Predicted {
    int id;
    cv::Rect2d box;
    bool expected;  // seen last frame, whole in view and big enough
    bool whole_in_view;
  };
  [[nodiscard]] std::vector<Predicted> predict(const std::optional<geometry::Pose>& T_CW) const;
  [[nodiscard]] std::vector<cv::Rect> windows_around(const std::vector<Predicted>& tags) const;

  TagBundle bundle_;
  CameraModel pinhole_;
  double reach_px_;
  TrackingParams params_;
  std::vector<TagDetection> last_;      // the last frame's detections
  std::optional<geometry::Pose> T_WP_;  // the pad pose last measured
  int frames_since_whole_ = 0;
};

}  // namespace aerie::vision
