#pragma once
/// The landing station as printed: the charging surface and the bundle's tag
/// bitmaps at true size, in the pad frame. Used for printable pads (`aerie pad
/// render`) and by the simulator's camera to texture the ground.

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "aerie/core/result.hpp"
#include "aerie/vision/tag_bundle.hpp"
#include "aerie/vision/tag_family.hpp"

namespace aerie::vision {

/// Axis-aligned extent of the charging surface and every tag (white border
/// included) in the pad frame, grown by `margin_m` [m].
struct PadExtent {
  double x0, y0, x1, y1;
};
[[nodiscard]] PadExtent pad_extent(const TagBundle& bundle, const TagFamily& family,
                                   double surface_m, double margin_m);

/// Which points of the pad frame are black or white tag cells.
class TagPainter {
 public:
  TagPainter(const TagBundle& bundle, const TagFamily& family);
  /// true: black cell, false: white cell (border included), nullopt: no tag there.
  [[nodiscard]] std::optional<bool> black_at(double x_P, double y_P) const;

 private:
  struct Tag {
    geometry::Pose T_TP;
    double cell_m;
    cv::Mat bitmap;
    /// For a tag lying flat in the pad plane: the centre and the half side of
    /// a square in the pad frame outside which the tag cannot be, so that
    /// most points skip the tag's pose transform.
    bool level = false;
    double x_P = 0.0, y_P = 0.0, reach_m = 0.0;
  };
  std::vector<Tag> tags_;
  int total_width_;
};

/// An SVG page in millimetres: tags as black cells on white, the charging
/// surface's outline, a cross on the landing point.
[[nodiscard]] std::string pad_svg(const TagBundle& bundle, const TagFamily& family,
                                  double surface_m = 0.9);
/// The largest raster drawn: 100 megapixels (the flight bundle at 200 dpi
/// is about 90).
inline constexpr double kMaxRasterPixels = 100e6;

/// The same as an 8-bit image at `dpi`; an error, before anything is
/// allocated, when it would exceed kMaxRasterPixels.
[[nodiscard]] Result<cv::Mat> pad_raster(const TagBundle& bundle, const TagFamily& family, int dpi,
                                         double surface_m = 0.9);

}  // namespace aerie::vision
