#include "aerie/vision/tag_detector.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "aerie/core/check.hpp"
#include "aerie/vision/corner_refiner.hpp"

extern "C" {
#include <apriltag/apriltag.h>
}

namespace aerie::vision {

namespace {

// The tag centre under perspective: where the quadrilateral's diagonals meet.
std::optional<Eigen::Vector2d> diagonals_intersection(const std::array<Eigen::Vector2d, 4>& c) {
  const Eigen::Vector2d d1 = c[2] - c[0], d2 = c[3] - c[1], r = c[1] - c[0];
  const double den = d1.x() * d2.y() - d1.y() * d2.x();
  if (std::abs(den) < 1e-12) return std::nullopt;
  const double t = (r.x() * d2.y() - r.y() * d2.x()) / den;
  return c[0] + t * d1;
}

}  // namespace

using params::Bounds;

DetectorParams DetectorParams::read(const params::Reader& r) {
  DetectorParams p;
  p.quad_decimate = static_cast<float>(r.number("quad_decimate", Bounds::closed(1, 8)));
  p.quad_sigma = static_cast<float>(r.number("quad_sigma", Bounds::closed(0, 5)));
  p.refine_edges = r.boolean("refine_edges");
  p.decode_sharpening = r.number("decode_sharpening", Bounds::closed(0, 2));
  p.threads = static_cast<int>(r.integer("threads", Bounds::closed(1, 64)));
  p.max_hamming = static_cast<int>(r.integer("max_hamming", Bounds::closed(0, 3)));
  p.min_decision_margin = r.number("min_decision_margin", Bounds::non_negative());
  p.refine_corners = r.boolean("refine_corners");
  p.refine_max_side_px = r.number("refine_max_side_px", Bounds::positive());
  r.finish();
  return p;
}

TagDetector::TagDetector(std::shared_ptr<TagFamily> family, const DetectorParams& params)
    : family_(std::move(family)), params_(params), detector_(apriltag_detector_create()) {
  apriltag_detector_add_family_bits(detector_, family_->raw(), params.max_hamming);
  detector_->quad_decimate = params.quad_decimate;
  detector_->quad_sigma = params.quad_sigma;
  detector_->refine_edges = params.refine_edges;
  detector_->decode_sharpening = params.decode_sharpening;
  detector_->nthreads = params.threads;
  detector_->debug = false;
  if (params.refine_corners) {
    bitmaps_.reserve(static_cast<size_t>(family_->count()));
    for (int id = 0; id < family_->count(); ++id) bitmaps_.push_back(family_->bitmap(id));
  }
}

TagDetector::~TagDetector() {
  apriltag_detector_destroy(detector_);
}

double TagDetector::window_reach_px() const {
  constexpr double kTileReach = 12.0;  // decimated pixels, with the pixel itself
  return kTileReach * std::ceil(std::max(1.0f, params_.quad_decimate));
}

std::vector<TagDetection> TagDetector::detect(const cv::Mat& gray,
                                              const std::vector<cv::Rect>& windows) {
  AERIE_CHECK(gray.type() == CV_8UC1, "the detector takes an 8-bit grey image");
  // Flat: libapriltag leaves tiles with less contrast than its
  // min_white_black_diff unsegmented.
  constexpr uint8_t kFlat = 128;
  if (canvas_.size() != gray.size()) {
    canvas_.create(gray.size(), CV_8UC1);
    canvas_.setTo(kFlat);
    painted_.clear();
  }
  const cv::Rect image(0, 0, gray.cols, gray.rows);
  for (const cv::Rect& w : painted_) canvas_(w).setTo(kFlat);
  painted_.clear();
  cv::Point far(0, 0);  // the canvas is searched up to the windows' far corner
  for (const cv::Rect& window : windows) {
    const cv::Rect w = window & image;
    if (w.area() == 0) continue;
    gray(w).copyTo(canvas_(w));
    painted_.push_back(w);
    far = {std::max(far.x, w.br().x), std::max(far.y, w.br().y)};
  }
  if (painted_.empty()) return {};
  // Cut at the right and bottom only: the pixel coordinates stay those of
  // the whole image.
  return detect(canvas_(cv::Rect(0, 0, far.x, far.y)));
}

std::vector<TagDetection> TagDetector::detect(const cv::Mat& gray) const {
  AERIE_CHECK(gray.type() == CV_8UC1, "the detector takes an 8-bit grey image");
  // Without decimation libapriltag blurs (or sharpens) the image it is given
  // in place when quad_sigma is set (apriltag.c, apriltag_detector_detect):
  // it gets a copy then, so that the caller's image and the corner fit below
  // see the frame as it was.
  const bool blurs_in_place = params_.quad_decimate <= 1.0f && params_.quad_sigma != 0.0f;
  const cv::Mat searched = blurs_in_place ? gray.clone() : gray;
  image_u8_t im{searched.cols, searched.rows, static_cast<int32_t>(searched.step[0]),
                const_cast<uint8_t*>(searched.ptr<uint8_t>(0))};
  zarray_t* found = apriltag_detector_detect(detector_, &im);
  std::vector<TagDetection> out;
  out.reserve(static_cast<size_t>(zarray_size(found)));
  // libapriltag's pixel coordinates put pixel centres at half-integers;
  // aerie (and OpenCV) put them at integers. Measured on rendered frames
  // with known corners (quad_decimate 1, refine_edges on, 800 corners): the
  // library's corners sit +0.499 px off in both axes, so the half pixel is
  // removed here. (Without refine_edges the offset measures +0.456 px.)
  const Eigen::Vector2d shift(kLibraryPixelOffset, kLibraryPixelOffset);
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* det = nullptr;
    zarray_get(found, i, &det);
    if (det->hamming > params_.max_hamming || det->decision_margin < params_.min_decision_margin) {
      continue;
    }
    TagDetection d;
    d.id = det->id;
    d.hamming = det->hamming;
    d.decision_margin = det->decision_margin;
    d.center = Eigen::Vector2d(det->c[0], det->c[1]) - shift;
    for (int k = 0; k < 4; ++k) d.corners[k] = Eigen::Vector2d(det->p[k][0], det->p[k][1]) - shift;
    refine(gray, d);
    out.push_back(d);
  }
  apriltag_detections_destroy(found);
  return out;
}

void TagDetector::refine(const cv::Mat& gray, TagDetection& d) const {
  double side = 0.0;
  for (int k = 0; k < 4; ++k) side = std::max(side, (d.corners[(k + 1) % 4] - d.corners[k]).norm());
  if (!params_.refine_corners || side >= params_.refine_max_side_px || d.id < 0 ||
      d.id >= static_cast<int>(bitmaps_.size())) {
    return;
  }
  const auto fit = refine_tag_corners(gray, bitmaps_[d.id], family_->width_at_border(), d.corners);
  if (!fit) return;
  d.corners = fit->corners;
  d.center = diagonals_intersection(d.corners).value_or(d.center);
  d.refined = true;
}

}  // namespace aerie::vision
