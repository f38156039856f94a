// The windowed tag search (TagDetector::detect over windows) and the tracker
// that plans it (TagTracker): what it searches, when it falls back to the
// whole frame, and that detection leaves the caller's image alone.

#include "aerie/vision/tag_tracker.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "aerie/core/random.hpp"
#include "aerie/geometry/rotation.hpp"
#include "aerie/vision/pad_drawing.hpp"

extern "C" {
#include <apriltag/apriltag.h>
}

namespace {

namespace v = aerie::vision;
namespace geo = aerie::geometry;

v::TagBundle flight_bundle() {
  return v::load_bundle_file(AERIE_SOURCE_DIR "/config/bundles/flight.yaml").value();
}

std::shared_ptr<v::TagFamily> family_of(const v::TagBundle& b) {
  return v::TagFamily::create(b.family).value();
}

// The printed pad at 30 dpi (the 48 cm tag about 57 px, the 15 cm ones 18 px),
// with a border of textured "ground" and a little blur, so that the
// detector has something to segment around the tags.
cv::Mat pad_image() {
  const v::TagBundle bundle = flight_bundle();
  const cv::Mat pad = v::pad_raster(bundle, *family_of(bundle), 30).value();
  cv::Mat image(pad.rows + 80, pad.cols + 80, CV_8UC1);
  aerie::Rng rng(3);
  for (int r = 0; r < image.rows; ++r)
    for (int c = 0; c < image.cols; ++c)
      image.at<uint8_t>(r, c) = static_cast<uint8_t>(rng.uniform(60.0, 140.0));
  pad.copyTo(image(cv::Rect(40, 40, pad.cols, pad.rows)));
  cv::GaussianBlur(image, image, cv::Size(3, 3), 0.6);
  return image;
}

cv::Rect box_around(const v::TagDetection& d, int margin) {
  cv::Rect box(cv::Point(static_cast<int>(d.corners[0].x()), static_cast<int>(d.corners[0].y())),
               cv::Size(1, 1));
  for (const auto& c : d.corners)
    box |= cv::Rect(static_cast<int>(c.x()), static_cast<int>(c.y()), 1, 1);
  return {box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin};
}

TEST(TagDetector, NeverChangesTheCallersImage) {
  const v::TagBundle bundle = flight_bundle();
  const cv::Mat image = pad_image();
  // The trap: libapriltag blurs the image it is given in place when
  // quad_sigma is set and there is no decimation.
  {
    cv::Mat copy = image.clone();
    const auto family = family_of(bundle);
    apriltag_detector_t* td = apriltag_detector_create();
    apriltag_detector_add_family_bits(td, family->raw(), 1);
    td->quad_decimate = 1.0f;
    td->quad_sigma = 0.8f;
    image_u8_t im{copy.cols, copy.rows, static_cast<int32_t>(copy.step[0]), copy.data};
    apriltag_detections_destroy(apriltag_detector_detect(td, &im));
    apriltag_detector_destroy(td);
    ASSERT_GT(cv::norm(copy, image, cv::NORM_INF), 0.0) << "libapriltag no longer blurs in place";
  }
  for (const float decimate : {1.0f, 2.0f}) {
    for (const float sigma : {0.0f, 0.8f}) {
      v::DetectorParams p;
      p.quad_decimate = decimate;
      p.quad_sigma = sigma;
      v::TagDetector detector(family_of(bundle), p);
      const cv::Mat before = image.clone();
      const auto found = detector.detect(image);
      EXPECT_EQ(cv::norm(image, before, cv::NORM_INF), 0.0)
          << "decimate " << decimate << " sigma " << sigma;
      EXPECT_EQ(found.size(), 4u);
      (void)detector.detect(image, {cv::Rect(0, 0, image.cols / 2, image.rows)});
      EXPECT_EQ(cv::norm(image, before, cv::NORM_INF), 0.0);
    }
  }
}

TEST(TagDetector, AWindowedSearchGivesTheWholeImagesCornersAndReadsNothingElse) {
  const v::TagBundle bundle = flight_bundle();
  const cv::Mat image = pad_image();
  v::DetectorParams p;
  p.quad_decimate = 2.0f;
  v::TagDetector detector(family_of(bundle), p);
  const auto whole = detector.detect(image);
  ASSERT_EQ(whole.size(), 4u);
  const int margin = static_cast<int>(detector.window_reach_px()) + 4;
  std::vector<cv::Rect> windows;
  for (const auto& d : whole) windows.push_back(box_around(d, margin));
  // Outside the windows, something else entirely: it must not matter.
  cv::Mat other(image.size(), CV_8UC1);
  cv::randu(other, 0, 255);
  const cv::Rect all(0, 0, image.cols, image.rows);
  for (const cv::Rect& w : windows) image(w & all).copyTo(other(w & all));
  for (int pass = 0; pass < 2; ++pass) {  // the second reuses the canvas
    const auto found = detector.detect(other, windows);
    ASSERT_EQ(found.size(), whole.size());
    for (const auto& w : whole) {
      const auto same = std::find_if(found.begin(), found.end(),
                                     [&](const v::TagDetection& d) { return d.id == w.id; });
      ASSERT_NE(same, found.end());
      for (int k = 0; k < 4; ++k) EXPECT_EQ(same->corners[k], w.corners[k]) << "tag " << w.id;
      EXPECT_EQ(same->refined, w.refined);
    }
  }
  // A window without the tag finds nothing of it.
  EXPECT_TRUE(detector.detect(image, {cv::Rect(0, 0, 20, 20)}).empty());
  EXPECT_TRUE(detector.detect(image, {}).empty());
}

// A downward pinhole 5 m above the pad, and the tracker around it.
struct TrackerRig {
  v::TagBundle bundle = flight_bundle();
  v::CameraModel pinhole{752, 480, 400, 400, 376, 240, v::Distortion::kNone, {}};
  geo::Pose T_WP{};  // the pad at the world origin
  v::TrackingParams params;
  // The camera looking straight down from `height` above (x_W, y_W).
  static geo::Pose T_CW_at(double x, double y, double height) {
    const geo::Pose T_WC{geo::quat_from_rpy(geo::kPi, 0, 0), Eigen::Vector3d(x, y, height)};
    return T_WC.inverse();
  }
  // What the camera sees of the bundle: every tag's projected corners.
  std::vector<v::TagDetection> seen(const geo::Pose& T_CW) const {
    std::vector<v::TagDetection> out;
    for (const auto& tag : bundle.tags) {
      v::TagDetection d;
      d.id = tag.id;
      bool visible = true;
      const auto corners = tag.corners_P();
      for (int k = 0; k < 4; ++k) {
        const auto px = pinhole.project(T_CW * (T_WP * corners[k]));
        visible = visible && px && px->x() > 0 && px->y() > 0 && px->x() < 751 && px->y() < 479;
        if (px) d.corners[k] = *px;
      }
      if (visible) out.push_back(d);
    }
    return out;
  }
};

TEST(TagTracker, SearchesWindowsAroundThePredictedTagsAfterAWholeFrame) {
  TrackerRig rig;
  v::TagTracker tracker(rig.bundle, rig.pinhole, 24.0, rig.params);
  const geo::Pose T_CW = TrackerRig::T_CW_at(0.85, 0.0, 5.0);
  EXPECT_TRUE(tracker.plan(T_CW).whole_frame) << "nothing seen yet";
  const auto seen = rig.seen(T_CW);
  ASSERT_EQ(seen.size(), 4u);
  tracker.update(seen, true, rig.T_WP);
  // The vehicle moved 10 cm: the windows follow it and hold every tag with
  // the detector's reach around it.
  const geo::Pose moved = TrackerRig::T_CW_at(0.95, 0.05, 5.0);
  const v::SearchPlan plan = tracker.plan(moved);
  ASSERT_FALSE(plan.whole_frame);
  EXPECT_EQ(plan.expected_ids.size(), 4u);
  double area = 0.0;
  for (const cv::Rect& w : plan.windows) area += w.area();
  EXPECT_LT(area, 0.2 * 752 * 480) << "the windows are most of the frame";
  EXPECT_TRUE(tracker.confirms(plan, rig.seen(moved)));
  // Missing every expected tag, or one found against a window's edge, is
  // not a confirmation.
  EXPECT_FALSE(tracker.confirms(plan, {}));
  auto shifted = rig.seen(moved);
  for (auto& c : shifted[0].corners) c += Eigen::Vector2d(60, 0);
  EXPECT_FALSE(tracker.confirms(plan, shifted));
}

TEST(TagTracker, SearchesTheWholeFrameOnScheduleAndWithoutAPose) {
  TrackerRig rig;
  rig.params.full_search_every = 4;
  v::TagTracker tracker(rig.bundle, rig.pinhole, 24.0, rig.params);
  const geo::Pose T_CW = TrackerRig::T_CW_at(0.85, 0.0, 5.0);
  tracker.update(rig.seen(T_CW), true, rig.T_WP);
  std::vector<bool> whole;
  for (int k = 0; k < 8; ++k) {
    const v::SearchPlan plan = tracker.plan(T_CW);
    whole.push_back(plan.whole_frame);
    tracker.update(rig.seen(T_CW), plan.whole_frame, rig.T_WP);
  }
  EXPECT_EQ(whole, (std::vector<bool>{false, false, false, true, false, false, false, true}));
  // Without the vehicle pose: windows where the tags were.
  const v::SearchPlan blind = tracker.plan(std::nullopt);
  EXPECT_FALSE(blind.whole_frame);
  EXPECT_EQ(blind.expected_ids.size(), 4u);
  // Disabled: always whole.
  rig.params.enabled = false;
  v::TagTracker off(rig.bundle, rig.pinhole, 24.0, rig.params);
  off.update(rig.seen(T_CW), true, rig.T_WP);
  EXPECT_TRUE(off.plan(T_CW).whole_frame);
}

TEST(TagTracker, SearchesNothingWhereNoTagOfTheKnownPadCanBeInView) {
  TrackerRig rig;
  v::TagTracker tracker(rig.bundle, rig.pinhole, 24.0, rig.params);
  tracker.update(rig.seen(TrackerRig::T_CW_at(0.85, 0.0, 5.0)), true, rig.T_WP);
  // 30 cm above the charging surface the tags are beside the view.
  const geo::Pose low = TrackerRig::T_CW_at(0.0, 0.0, 0.3);
  ASSERT_TRUE(rig.seen(low).empty());
  tracker.update({}, false, std::nullopt);
  const v::SearchPlan plan = tracker.plan(low);
  EXPECT_FALSE(plan.whole_frame);
  EXPECT_TRUE(plan.windows.empty());
  EXPECT_TRUE(tracker.confirms(plan, {}));
  // Back up where the tags are in view but none was seen last frame: the
  // whole frame.
  EXPECT_TRUE(tracker.plan(TrackerRig::T_CW_at(0.85, 0.0, 5.0)).whole_frame);
}

}  // namespace
