#pragma once
/// AprilTag detection through the unmodified libapriltag (paper §4.1: "the
/// unmodified AprilTag 2 implementation"), wrapped: an 8-bit grayscale image in,
/// the detected tags with their corners out.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "aerie/core/params.hpp"
#include "aerie/vision/tag_family.hpp"

struct apriltag_detector;

namespace aerie::vision {

struct DetectorParams {
  friend bool operator==(const DetectorParams&, const DetectorParams&) = default;
  float quad_decimate = 2.0f;  ///< >1 trades small-tag range for speed
  float quad_sigma = 0.0f;     ///< Gaussian blur before quad detection [px]
  bool refine_edges = true;
  double decode_sharpening = 0.25;
  int threads = 1;
  int max_hamming = 1;                ///< reject decodes with more corrected bits
  double min_decision_margin = 20.0;  ///< reject weak decodes
  /// Fit each detected tag's bitmap to the image to refine its corners
  /// (corner_refiner.hpp); where the fit fails, libapriltag's corners stay.
  bool refine_corners = true;
  /// Only tags whose longest side is below this are refined [px]. Above it
  /// libapriltag's own edge refinement is already good to 0.05-0.1 px, and
  /// the fit's isotropic, separable blur model leaves an error of the same
  /// order that repeats from frame to frame under strong perspective (at 1 m,
  /// near the image edge), where libapriltag's errors average out.
  double refine_max_side_px = 32.0;

  /// The vehicle's settings with every pixel searched for quads
  /// (quad_decimate 1): what the analysis tools (`aerie detect`, the bundle
  /// study) and the detection-range tests use, where the vehicle in flight
  /// trades small-tag range for speed.
  [[nodiscard]] static DetectorParams full_resolution() {
    DetectorParams p;
    p.quad_decimate = 1.0f;
    return p;
  }

  [[nodiscard]] static DetectorParams read(const params::Reader& r);
};

/// libapriltag reports pixel coordinates with pixel centres at half-integers;
/// `TagDetection` uses integer pixel centres (OpenCV's convention).
inline constexpr double kLibraryPixelOffset = 0.5;

struct TagDetection {
  int id = 0;
  /// Corners in pixels (integer pixel centres), libapriltag's order:
  /// counter-clockwise around the tag starting at the bottom-left of the
  /// printed bitmap.
  std::array<Eigen::Vector2d, 4> corners;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  int hamming = 0;
  double decision_margin = 0.0;
  bool refined = false;  ///< corners from the bitmap fit, not libapriltag's
};

class TagDetector {
 public:
  TagDetector(std::shared_ptr<TagFamily> family, const DetectorParams& params);
  ~TagDetector();
  TagDetector(const TagDetector&) = delete;
  TagDetector& operator=(const TagDetector&) = delete;

  /// Detects tags in an 8-bit single-channel image (continuous or not). The
  /// image is never modified.
  [[nodiscard]] std::vector<TagDetection> detect(const cv::Mat& gray) const;
  /// How far around a tag libapriltag looks [px]: a pixel's threshold comes
  /// from the extremes of the 3 x 3 tiles of 4 decimated pixels around its
  /// own tile (apriltag_quad_thresh.c), up to 11 decimated pixels away.
  [[nodiscard]] double window_reach_px() const;
  /// Detects tags inside `windows` of `gray` only: nothing outside them is
  /// read. A tag whose box lies window_reach_px() inside a window gets
  /// exactly the corners a search of the whole image gives, because the windows are searched in
  /// place in an image of the whole size that is flat grey elsewhere: libapriltag's arithmetic is
  /// not exactly translation-invariant (a cut-out search moves corners by up to 0.06 px), and flat
  /// pixels cost it almost nothing.
  [[nodiscard]] std::vector<TagDetection> detect(const cv::Mat& gray,
                                                 const std::vector<cv::Rect>& windows);

  [[nodiscard]] const TagFamily& family() const { return *family_; }
  [[nodiscard]] const DetectorParams& params() const { return params_; }

 private:
  // The bitmap fit of one detection's corners (in `gray`'s pixels).
  void refine(const cv::Mat& gray, TagDetection& d) const;

  std::shared_ptr<TagFamily> family_;
  DetectorParams params_;
  std::vector<cv::Mat> bitmaps_;  // by id, for the corner refinement
  apriltag_detector* detector_;
  cv::Mat canvas_;                 // the windowed search's image
  std::vector<cv::Rect> painted_;  // the windows copied into it last time
};

}  // namespace aerie::vision
