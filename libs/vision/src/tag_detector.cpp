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

std::vector<TagDetection> TagDetector::detect(const cv::Mat& gray) const {
  AERIE_CHECK(gray.type() == CV_8UC1, "the detector takes an 8-bit grey image");
  image_u8_t im{gray.cols, gray.rows, static_cast<int32_t>(gray.step[0]),
                const_cast<uint8_t*>(gray.ptr<uint8_t>(0))};
  zarray_t* found = apriltag_detector_detect(detector_, &im);
  std::vector<TagDetection> out;
  out.reserve(static_cast<size_t>(zarray_size(found)));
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
    // libapriltag's pixel coordinates put pixel centres at half-integers;
    // aerie (and OpenCV) put them at integers. Measured on rendered frames
    // with known corners (quad_decimate 1, refine_edges on, 800 corners): the
    // library's corners sit +0.499 px off in both axes, so the half pixel is
    // removed here. (Without refine_edges the offset measures +0.456 px.)
    const Eigen::Vector2d shift(kLibraryPixelOffset, kLibraryPixelOffset);
    d.center = Eigen::Vector2d(det->c[0], det->c[1]) - shift;
    for (int k = 0; k < 4; ++k) d.corners[k] = Eigen::Vector2d(det->p[k][0], det->p[k][1]) - shift;
    double side = 0.0;
    for (int k = 0; k < 4; ++k)
      side = std::max(side, (d.corners[(k + 1) % 4] - d.corners[k]).norm());
    if (params_.refine_corners && side < params_.refine_max_side_px && d.id >= 0 &&
        d.id < static_cast<int>(bitmaps_.size())) {
      const auto fit =
          refine_tag_corners(gray, bitmaps_[d.id], family_->width_at_border(), d.corners);
      if (fit) {
        d.corners = fit->corners;
        d.center = diagonals_intersection(d.corners).value_or(d.center);
        d.refined = true;
      }
    }
    out.push_back(d);
  }
  apriltag_detections_destroy(found);
  return out;
}

}  // namespace aerie::vision
