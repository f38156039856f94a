#include "aerie/vision/pad_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace aerie::vision {

PadExtent pad_extent(const TagBundle& bundle, const TagFamily& family, double surface_m,
                     double margin_m) {
  const double h = 0.5 * surface_m;
  PadExtent e{-h, -h, h, h};
  const double border = static_cast<double>(family.total_width()) / family.width_at_border();
  for (const auto& t : bundle.tags) {
    // The bitmap square, rotated in the pad plane: bounded by its circumcircle.
    const double r = 0.5 * t.size_m * border * std::sqrt(2.0);
    e.x0 = std::min(e.x0, t.T_PT.p.x() - r);
    e.x1 = std::max(e.x1, t.T_PT.p.x() + r);
    e.y0 = std::min(e.y0, t.T_PT.p.y() - r);
    e.y1 = std::max(e.y1, t.T_PT.p.y() + r);
  }
  return {e.x0 - margin_m, e.y0 - margin_m, e.x1 + margin_m, e.y1 + margin_m};
}

TagPainter::TagPainter(const TagBundle& bundle, const TagFamily& family)
    : total_width_(family.total_width()) {
  for (const auto& t : bundle.tags) {
    Tag tag{t.T_PT.inverse(), t.size_m / family.width_at_border(), family.bitmap(t.id)};
    // Level: the tag's normal is the pad's, so a pad point's distance from
    // the tag centre in the plane is its distance in the tag frame, and the
    // bitmap square lies within its circumcircle. The margin covers rounding.
    const Eigen::Vector3d n_P = t.T_PT.q * Eigen::Vector3d::UnitZ();
    tag.level = std::abs(n_P.x()) < 1e-12 && std::abs(n_P.y()) < 1e-12;
    tag.x_P = t.T_PT.p.x();
    tag.y_P = t.T_PT.p.y();
    tag.reach_m = 0.5 * tag.cell_m * total_width_ * std::sqrt(2.0) + 1e-9;
    tags_.push_back(std::move(tag));
  }
}

std::optional<bool> TagPainter::black_at(double x_P, double y_P) const {
  for (const auto& t : tags_) {
    if (t.level && (std::abs(x_P - t.x_P) > t.reach_m || std::abs(y_P - t.y_P) > t.reach_m)) {
      continue;
    }
    const Eigen::Vector3d q = t.T_TP * Eigen::Vector3d(x_P, y_P, 0.0);
    const double half = 0.5 * t.cell_m * total_width_;
    if (std::abs(q.x()) >= half || std::abs(q.y()) >= half) continue;
    // Row 0 of the bitmap is the top of the printed tag (+y of the tag frame).
    const int col = std::clamp(static_cast<int>((q.x() + half) / t.cell_m), 0, total_width_ - 1);
    const int row = std::clamp(static_cast<int>((half - q.y()) / t.cell_m), 0, total_width_ - 1);
    return t.bitmap.at<uint8_t>(row, col) < 128;
  }
  return std::nullopt;
}

std::string pad_svg(const TagBundle& bundle, const TagFamily& family, double surface_m) {
  const PadExtent e = pad_extent(bundle, family, surface_m, 0.05);
  const double w = (e.x1 - e.x0) * 1000.0, h = (e.y1 - e.y0) * 1000.0;
  // Page coordinates in mm, y down: (x - x0, y1 - y).
  auto X = [&](double x) { return (x - e.x0) * 1000.0; };
  auto Y = [&](double y) { return (e.y1 - y) * 1000.0; };
  std::ostringstream os;
  os.precision(6);
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
     << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "mm\" height=\"" << h
     << "mm\" viewBox=\"0 0 " << w << " " << h << "\">\n"
     << "<title>" << bundle.name << " (" << bundle.family << "), true scale</title>\n"
     << "<rect x=\"0\" y=\"0\" width=\"" << w << "\" height=\"" << h << "\" fill=\"white\"/>\n";
  const double s = 0.5 * surface_m;
  os << "<rect x=\"" << X(-s) << "\" y=\"" << Y(s) << "\" width=\"" << surface_m * 1000
     << "\" height=\"" << surface_m * 1000
     << "\" fill=\"none\" stroke=\"#888\" stroke-width=\"1\"/>\n"
     << "<path d=\"M " << X(-0.02) << " " << Y(0) << " H " << X(0.02) << " M " << X(0) << " "
     << Y(-0.02) << " V " << Y(0.02) << "\" stroke=\"#888\" stroke-width=\"1\"/>\n";
  const int tw = family.total_width();
  for (const auto& t : bundle.tags) {
    const cv::Mat bits = family.bitmap(t.id);
    const double cell = t.size_m / family.width_at_border() * 1000.0;
    const double half = 0.5 * cell * tw;
    const double yaw_deg =
        -std::atan2(2 * (t.T_PT.q.w() * t.T_PT.q.z()), 1 - 2 * t.T_PT.q.z() * t.T_PT.q.z()) *
        180.0 / M_PI;
    os << "<g transform=\"translate(" << X(t.T_PT.p.x()) << " " << Y(t.T_PT.p.y()) << ") rotate("
       << yaw_deg << ")\">\n";
    for (int r = 0; r < tw; ++r) {
      for (int c = 0; c < tw; ++c) {
        if (bits.at<uint8_t>(r, c) >= 128) continue;
        os << "<rect x=\"" << (-half + c * cell) << "\" y=\"" << (-half + r * cell) << "\" width=\""
           << cell << "\" height=\"" << cell << "\" fill=\"black\"/>\n";
      }
    }
    os << "</g>\n<text x=\"" << X(t.T_PT.p.x()) << "\" y=\"" << Y(t.T_PT.p.y()) + half + 8
       << "\" font-size=\"6\" text-anchor=\"middle\" fill=\"#888\">id " << t.id << ", "
       << t.size_m * 1000 << " mm</text>\n";
  }
  os << "</svg>\n";
  return os.str();
}

Result<cv::Mat> pad_raster(const TagBundle& bundle, const TagFamily& family, int dpi,
                           double surface_m) {
  const PadExtent e = pad_extent(bundle, family, surface_m, 0.05);
  const double px_per_m = dpi / 0.0254;
  const double cols_d = std::ceil((e.x1 - e.x0) * px_per_m);
  const double rows_d = std::ceil((e.y1 - e.y0) * px_per_m);
  if (!(cols_d * rows_d <= kMaxRasterPixels)) {
    const int most = static_cast<int>(dpi * std::sqrt(kMaxRasterPixels / (cols_d * rows_d)));
    char why[200];
    std::snprintf(why, sizeof why,
                  "at %d dpi the pad would be %.0f x %.0f pixels, over the limit of %.0f "
                  "megapixels; use at most %d dpi, or the SVG",
                  dpi, cols_d, rows_d, kMaxRasterPixels / 1e6, most);
    return Error{why};
  }
  const int cols = static_cast<int>(cols_d);
  const int rows = static_cast<int>(rows_d);
  cv::Mat img(rows, cols, CV_8UC1, cv::Scalar(255));
  const TagPainter painter(bundle, family);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const auto black = painter.black_at(e.x0 + (c + 0.5) / px_per_m, e.y1 - (r + 0.5) / px_per_m);
      if (black && *black) img.at<uint8_t>(r, c) = 0;
    }
  }
  const double s = 0.5 * surface_m;
  cv::rectangle(
      img,
      cv::Point(static_cast<int>((-s - e.x0) * px_per_m), static_cast<int>((e.y1 - s) * px_per_m)),
      cv::Point(static_cast<int>((s - e.x0) * px_per_m), static_cast<int>((e.y1 + s) * px_per_m)),
      cv::Scalar(136), 1);
  return img;
}

}  // namespace aerie::vision
