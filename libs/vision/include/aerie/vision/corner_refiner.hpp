#pragma once
/// Sub-pixel refinement of a detected tag's corners by fitting the tag's own
/// bitmap to the image (direct, intensity-based alignment).
///
/// libapriltag fits lines to the thresholded outline of the black border
/// square. For tags spanning fewer than about 25 px that outline is a few
/// pixels of blurred edge next to the data cells, and the corners measure
/// 0.2-0.3 px off, biased outwards -- a 0.5-1 % range error and up to 1 deg of
/// yaw for the 48 cm tag at 10-14 m (docs/vision.md). Every cell of the tag is
/// known from its id, so the whole pattern can be fitted instead:
///
///   I(x) ~ alpha + beta * B(u(x)),   u(x) = H(c)^-1 x
///
/// with H the homography from tag cells to pixels fixed by the four corners c,
/// and B the bitmap (0 black, 1 white; beyond it a fitted level s for what
/// the tag is mounted on) seen through a
/// Gaussian point-spread function of unknown sigma plus the pixel's own
/// aperture. B is evaluated in closed form: the PSF mapped into tag cells by
/// H's local scale is a Gaussian, and the probability mass it puts on each
/// cell is a product of two differences of normal CDFs (separable: the
/// correlation a sheared view would add is neglected). Levenberg-Marquardt
/// over (c, sigma, alpha, beta, s) minimises the photometric residual over
/// the pixels where B changes (the pattern's edges), inside the tag's white
/// border. The fit is kept only if it moves no corner further than
/// `max_shift_px` or 0.35 of a cell (on rendered frames no fit moves one that
/// far; on real photographs with in-camera sharpening some would).

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <optional>

namespace aerie::vision {

struct CornerRefinerParams {
  friend bool operator==(const CornerRefinerParams&, const CornerRefinerParams&) = default;
  int max_evaluations = 20;  ///< passes over the samples (one per trial step)
  int max_samples = 600;     ///< edge pixels used per tag (evenly thinned above)
  /// A fit that moves a corner further than this (the lesser of the two)
  /// does not describe the image -- it corrects a detector's sub-pixel bias,
  /// not its mistakes -- and is not kept.
  double max_shift_px = 1.0;
  double max_shift_cells = 0.35;
  double initial_sigma_px = 0.8;
  double min_contrast = 8.0;  ///< white minus black [grey levels] of a fit kept
};

struct RefinedCorners {
  std::array<Eigen::Vector2d, 4> corners;
  double sigma_px = 0.0;    ///< fitted blur of the pattern's edges
  double rms_before = 0.0;  ///< photometric residual RMS [grey levels]
  double rms_after = 0.0;
};

/// `bitmap`: the printed tag (`total_width`^2 cells, 0 black / 255 white, row
/// 0 at the top); `width_at_border`: cells across the black border square the
/// corners bound. `corners`: libapriltag's order (tag frame (-,-), (+,-),
/// (+,+), (-,+), +y towards row 0), integer pixel centres. Nothing when the
/// fit fails its checks (the caller keeps its corners).
[[nodiscard]] std::optional<RefinedCorners> refine_tag_corners(
    const cv::Mat& gray, const cv::Mat& bitmap, int width_at_border,
    const std::array<Eigen::Vector2d, 4>& corners, const CornerRefinerParams& params = {});

}  // namespace aerie::vision
