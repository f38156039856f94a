#include "aerie/vision/corner_refiner.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace aerie::vision {

using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

// The standard normal CDF and density, tabulated on [-kZMax, kZMax] and
// interpolated linearly (error below 1e-5): the fit evaluates them a few
// hundred thousand times per tag, and std::erfc would dominate its cost.
class NormalTable {
 public:
  static constexpr double kZMax = 6.0;
  static constexpr int kPerUnit = 64;
  NormalTable() {
    const int n = static_cast<int>(2 * kZMax * kPerUnit) + 2;
    std::vector<double> cdf(n), pdf(n);
    for (int i = 0; i < n; ++i) {
      const double z = -kZMax + static_cast<double>(i) / kPerUnit;
      cdf[i] = 0.5 * std::erfc(-z / std::sqrt(2.0));
      pdf[i] = std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
    }
    // Each knot with the step to the next, side by side: one cache line
    // per look-up.
    knots_.resize(n - 1);
    for (int i = 0; i + 1 < n; ++i)
      knots_[i] = {cdf[i], cdf[i + 1] - cdf[i], pdf[i], pdf[i + 1] - pdf[i]};
  }
  // CDF and density at z.
  void at(double z, double& cdf, double& pdf) const {
    if (z <= -kZMax) {
      cdf = 0.0, pdf = 0.0;
      return;
    }
    if (z >= kZMax) {
      cdf = 1.0, pdf = 0.0;
      return;
    }
    const double x = (z + kZMax) * kPerUnit;
    const int i = static_cast<int>(x);
    const double f = x - i;
    const Knot& k = knots_[i];
    cdf = k.cdf + f * k.d_cdf;
    pdf = k.pdf + f * k.d_pdf;
  }

 private:
  struct Knot {
    double cdf, d_cdf, pdf, d_pdf;
  };
  std::vector<Knot> knots_;
};

const NormalTable& normal_table() {
  static const NormalTable table;
  return table;
}

// Homography from tag cells (origin at the tag centre, +b towards bitmap row
// 0, the black border square spanning +-w/2) to pixels, fixed by the four
// corners. The unit square to quadrilateral map is Heckbert's closed form
// (Heckbert 1989, "Fundamentals of Texture Mapping and Image Warping").
std::optional<Matrix3d> cells_to_pixels(const std::array<Vector2d, 4>& c, double w) {
  const double sx = c[0].x() - c[1].x() + c[2].x() - c[3].x();
  const double sy = c[0].y() - c[1].y() + c[2].y() - c[3].y();
  const double dx1 = c[1].x() - c[2].x(), dx2 = c[3].x() - c[2].x();
  const double dy1 = c[1].y() - c[2].y(), dy2 = c[3].y() - c[2].y();
  const double den = dx1 * dy2 - dx2 * dy1;
  if (std::abs(den) < 1e-9) return std::nullopt;
  const double g = (sx * dy2 - dx2 * sy) / den;
  const double h = (dx1 * sy - sx * dy1) / den;
  Matrix3d square;
  square << c[1].x() - c[0].x() + g * c[1].x(), c[3].x() - c[0].x() + h * c[3].x(), c[0].x(),
      c[1].y() - c[0].y() + g * c[1].y(), c[3].y() - c[0].y() + h * c[3].y(), c[0].y(), g, h, 1.0;
  Matrix3d cells_to_square;
  cells_to_square << 1.0 / w, 0.0, 0.5, 0.0, 1.0 / w, 0.5, 0.0, 0.0, 1.0;
  return square * cells_to_square;
}

Vector2d apply(const Matrix3d& H, const Vector2d& x) {
  const Vector3d y = H * x.homogeneous();
  return y.head<2>() / y.z();
}

// 8 corner coordinates, sigma, alpha (black level), beta (white minus black),
// and the surround beyond the printed tag (0 black .. 1 white).
constexpr int kParams = 12;
using Params = Eigen::Matrix<double, kParams, 1>;
using Normal = Eigen::Matrix<double, kParams, kParams>;

std::array<Vector2d, 4> corners_of(const Params& p) {
  return {Vector2d(p[0], p[1]), Vector2d(p[2], p[3]), Vector2d(p[4], p[5]), Vector2d(p[6], p[7])};
}

class BitmapFit {
 public:
  BitmapFit(const cv::Mat& gray, const cv::Mat& bitmap, int width_at_border)
      : gray_(gray), total_(bitmap.cols), w_(width_at_border) {
    black_.resize(static_cast<size_t>(total_ * total_));
    for (int r = 0; r < total_; ++r) {
      for (int c = 0; c < total_; ++c) black_[r * total_ + c] = bitmap.at<uint8_t>(r, c) < 128;
    }
  }

  // Chooses the pixels that carry the corners' information: inside the
  // tag's white border (half a cell in from its edge, so that what lies
  // beyond the printed tag barely enters) and where the blurred pattern
  // changes. False if too few.
  bool select_samples(const Params& p, int max_samples) {
    const auto H = cells_to_pixels(corners_of(p), w_);
    if (!H) return false;
    const Matrix3d Hi = H->inverse();
    const double m = 0.5 * total_ - 0.5;
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (const Vector2d& u : {Vector2d(-m, -m), Vector2d(m, -m), Vector2d(m, m), Vector2d(-m, m)}) {
      const Vector2d x = apply(*H, u);
      x0 = std::min(x0, x.x()), x1 = std::max(x1, x.x());
      y0 = std::min(y0, x.y()), y1 = std::max(y1, x.y());
    }
    const int c0 = std::max(0, static_cast<int>(std::floor(x0)));
    const int c1 = std::min(gray_.cols - 1, static_cast<int>(std::ceil(x1)));
    const int r0 = std::max(0, static_cast<int>(std::floor(y0)));
    const int r1 = std::min(gray_.rows - 1, static_cast<int>(std::ceil(y1)));
    set_scale(*H, Hi, p[8]);
    std::vector<Vector2d> all;
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const Vector2d u = apply(Hi, Vector2d(c, r));
        if (std::abs(u.x()) > m || std::abs(u.y()) > m) continue;
        if (near_edge(u)) all.emplace_back(c, r);
      }
    }
    if (all.size() < 24) return false;
    const size_t stride = (all.size() + max_samples - 1) / static_cast<size_t>(max_samples);
    samples_.clear();
    intensity_.clear();
    for (size_t i = 0; i < all.size(); i += stride) {
      samples_.push_back(all[i]);
      intensity_.push_back(
          gray_.at<uint8_t>(static_cast<int>(all[i].y()), static_cast<int>(all[i].x())));
    }
    return true;
  }

  // Sum of squared residuals at p, and the normal equations (J^T J, J^T r).
  std::optional<double> evaluate(const Params& p, Normal& jtj, Params& jtr) {
    const auto H = cells_to_pixels(corners_of(p), w_);
    if (!H || !(p[8] > 0.0)) return std::nullopt;
    const Matrix3d Hi = H->inverse();
    set_scale(*H, Hi, p[8]);
    // d u / d corner coordinate: the inverse homography's change for a
    // small step of each coordinate, D_k = (Hi_k - Hi) / eps, taken through
    // the perspective division to first order: with y = Hi x~ and
    // u = y_xy / y_z, du = ((D_k x~)_xy - u (D_k x~)_z) / y_z.
    std::array<Matrix3d, 8> D;
    constexpr double kEps = 1e-4;
    for (int k = 0; k < 8; ++k) {
      Params q = p;
      q[k] += kEps;
      const auto Hk = cells_to_pixels(corners_of(q), w_);
      if (!Hk) return std::nullopt;
      D[k] = (Hk->inverse() - Hi) / kEps;
    }
    jtj.setZero();
    jtr.setZero();
    const double dsigma_eff = p[8] / sigma_eff_;
    double cost = 0.0;
    Params J;
    for (size_t i = 0; i < samples_.size(); ++i) {
      const Vector3d x = samples_[i].homogeneous();
      const Vector3d y = Hi * x;
      const double inv_z = 1.0 / y.z();
      const Vector2d u = y.head<2>() * inv_z;
      const Pattern b = pattern(u, p[11]);
      const double r = p[9] + p[10] * b.value - intensity_[i];
      cost += r * r;
      for (int k = 0; k < 8; ++k) {
        const Vector3d d = D[k] * x;
        const Vector2d du = (d.head<2>() - u * d.z()) * inv_z;
        J[k] = p[10] * (b.d_a * du.x() + b.d_b * du.y());
      }
      J[8] = p[10] * (b.d_sa * ka_ + b.d_sb * kb_) * dsigma_eff;
      J[9] = 1.0;
      J[10] = b.value;
      J[11] = p[10] * b.d_surround;
      // The upper triangle of J J^T, by hand: Eigen's rankUpdate is an
      // out-of-line kernel that costs more than the 78 products here.
      for (int c = 0; c < kParams; ++c) {
        for (int row = 0; row <= c; ++row) jtj(row, c) += J[c] * J[row];
      }
      jtr += J * r;
    }
    jtj = jtj.selfadjointView<Eigen::Upper>();
    return cost;
  }

  // alpha, beta by linear least squares for the corners, sigma and surround of p.
  void fit_levels(Params& p) {
    const auto H = cells_to_pixels(corners_of(p), w_);
    if (!H) return;
    const Matrix3d Hi = H->inverse();
    set_scale(*H, Hi, p[8]);
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    Eigen::Vector2d y = Eigen::Vector2d::Zero();
    for (size_t i = 0; i < samples_.size(); ++i) {
      const Eigen::Vector2d row(1.0, pattern(apply(Hi, samples_[i]), p[11]).value);
      A += row * row.transpose();
      y += row * intensity_[i];
    }
    const Eigen::Vector2d ab = A.ldlt().solve(y);
    p[9] = ab[0], p[10] = ab[1];
  }

  [[nodiscard]] size_t sample_count() const { return samples_.size(); }

 private:
  // The PSF's spread in cells along a and b: the Jacobian of pixels -> cells
  // at the tag centre (the tag is small enough for one scale), applied to an
  // isotropic Gaussian of sigma plus the pixel aperture (variance 1/12).
  void set_scale(const Matrix3d& H, const Matrix3d& Hi, double sigma) {
    const Vector2d centre = apply(H, Vector2d::Zero());
    constexpr double h = 1e-3;
    const Vector2d du_dx = (apply(Hi, centre + Vector2d(h, 0)) - apply(Hi, centre)) / h;
    const Vector2d du_dy = (apply(Hi, centre + Vector2d(0, h)) - apply(Hi, centre)) / h;
    ka_ = std::hypot(du_dx.x(), du_dy.x());
    kb_ = std::hypot(du_dx.y(), du_dy.y());
    sigma_eff_ = std::sqrt(sigma * sigma + 1.0 / 12.0);
    sa_ = ka_ * sigma_eff_;
    sb_ = kb_ * sigma_eff_;
  }

  // True when black and white cells (white beyond the bitmap) both lie
  // within three spreads of u: the pattern changes there.
  [[nodiscard]] bool near_edge(const Vector2d& u) const {
    const double half = 0.5 * total_;
    const int a0 = static_cast<int>(std::floor(u.x() + half - 3.0 * sa_));
    const int a1 = static_cast<int>(std::floor(u.x() + half + 3.0 * sa_));
    const int r0 = static_cast<int>(std::floor(-u.y() + half - 3.0 * sb_));
    const int r1 = static_cast<int>(std::floor(-u.y() + half + 3.0 * sb_));
    bool any_black = false, any_white = false;
    for (int r = r0; r <= r1; ++r) {
      for (int c = a0; c <= a1; ++c) {
        const bool inside = r >= 0 && r < total_ && c >= 0 && c < total_;
        const bool black = inside && black_[r * total_ + c];
        any_black |= black;
        any_white |= !black;
      }
    }
    return any_black && any_white;
  }

  // The blurred pattern at tag point u -- the PSF mass on white cells plus
  // `surround` times the mass beyond the bitmap -- and its derivatives by u,
  // by the spreads and by the surround level.
  struct Pattern {
    double value, d_a, d_b, d_sa, d_sb, d_surround;
  };
  [[nodiscard]] Pattern pattern(const Vector2d& u, double surround) const {
    constexpr int kMaxCells = 16;
    const NormalTable& n = normal_table();
    const double half = 0.5 * total_;
    // Per axis: mass, d mass / d centre and d mass / d spread of each cell
    // of the window within 4 spreads of u, and the same for the whole
    // bitmap's extent [-half, half].
    struct Axis {
      int first = 0, count = 0;
      double p[kMaxCells], dp_du[kMaxCells], dp_ds[kMaxCells];
      double in, din_du, din_ds;
    };
    auto axis = [&](double centre, double s, Axis& out) {
      const double lo = centre + half - 4.0 * s, hi = centre + half + 4.0 * s;
      out.first = std::max(0, static_cast<int>(std::floor(lo)));
      const int last = std::min(total_ - 1, static_cast<int>(std::floor(hi)));
      out.count = std::clamp(last - out.first + 1, 0, kMaxCells);
      const double inv_s = 1.0 / s;
      double z_prev = (out.first - half - centre) * inv_s, cdf_prev, pdf_prev;
      n.at(z_prev, cdf_prev, pdf_prev);
      for (int k = 0; k < out.count; ++k) {
        const double z = (out.first + k + 1 - half - centre) * inv_s;
        double cdf, pdf;
        n.at(z, cdf, pdf);
        out.p[k] = cdf - cdf_prev;
        out.dp_du[k] = (pdf_prev - pdf) * inv_s;
        out.dp_ds[k] = (z_prev * pdf_prev - z * pdf) * inv_s;
        z_prev = z, cdf_prev = cdf, pdf_prev = pdf;
      }
      const double z0 = (-half - centre) * inv_s, z1 = (half - centre) * inv_s;
      double c0, f0, c1, f1;
      n.at(z0, c0, f0);
      n.at(z1, c1, f1);
      out.in = c1 - c0;
      out.din_du = (f0 - f1) * inv_s;
      out.din_ds = (z0 * f0 - z1 * f1) * inv_s;
    };
    Axis a, v;
    axis(u.x(), sa_, a);
    axis(-u.y(), sb_, v);  // rows count downwards from +b
    double mass = 0.0, dm_da = 0.0, dm_dv = 0.0, dm_dsa = 0.0, dm_dsv = 0.0;
    for (int j = 0; j < v.count; ++j) {
      const uint8_t* row = &black_[(v.first + j) * total_];
      double s = 0.0, s_du = 0.0, s_ds = 0.0;
      for (int i = 0; i < a.count; ++i) {
        // 0 or 1 as a factor, not a branch: adding 0 changes no bit.
        const double black = row[a.first + i];
        s += black * a.p[i], s_du += black * a.dp_du[i], s_ds += black * a.dp_ds[i];
      }
      mass += s * v.p[j];
      dm_da += s_du * v.p[j];
      dm_dsa += s_ds * v.p[j];
      dm_dv += s * v.dp_du[j];
      dm_dsv += s * v.dp_ds[j];
    }
    // value = surround + (1 - surround) * in - black, in = in_a * in_v.
    const double in = a.in * v.in, k = 1.0 - surround;
    Pattern out;
    out.value = surround + k * in - mass;
    out.d_a = k * a.din_du * v.in - dm_da;
    out.d_b = -(k * a.in * v.din_du - dm_dv);  // v = -b
    out.d_sa = k * a.din_ds * v.in - dm_dsa;
    out.d_sb = k * a.in * v.din_ds - dm_dsv;
    out.d_surround = 1.0 - in;
    return out;
  }

  const cv::Mat& gray_;
  int total_;
  double w_;
  std::vector<uint8_t> black_;
  std::vector<Vector2d> samples_;
  std::vector<double> intensity_;
  double ka_ = 1.0, kb_ = 1.0, sa_ = 1.0, sb_ = 1.0, sigma_eff_ = 1.0;
};

}  // namespace

std::optional<RefinedCorners> refine_tag_corners(const cv::Mat& gray, const cv::Mat& bitmap,
                                                 int width_at_border,
                                                 const std::array<Vector2d, 4>& corners,
                                                 const CornerRefinerParams& params) {
  if (gray.type() != CV_8UC1 || bitmap.rows != bitmap.cols || bitmap.cols < width_at_border ||
      bitmap.cols > 14) {
    return std::nullopt;
  }
  Params p;
  for (int k = 0; k < 4; ++k) p.segment<2>(2 * k) = corners[k];
  p[8] = params.initial_sigma_px;
  p[11] = 1.0;  // a tag printed on white
  BitmapFit fit(gray, bitmap, width_at_border);
  if (!fit.select_samples(p, params.max_samples)) return std::nullopt;
  fit.fit_levels(p);
  // Levenberg-Marquardt with Marquardt's diagonal scaling. Each evaluation
  // gives the cost and the normal equations at once, so an accepted step
  // costs one pass over the samples.
  double lambda = 1e-3;
  Normal jtj, jtj_q;
  Params jtr, jtr_q;
  const auto first = fit.evaluate(p, jtj, jtr);
  if (!first) return std::nullopt;
  const double cost0 = *first;
  double cost = cost0;
  int evaluations = 1;
  while (evaluations < params.max_evaluations) {
    Normal A = jtj;
    A.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-9);
    const Params step = -A.ldlt().solve(jtr);
    const Params q = p + step;
    const auto c = fit.evaluate(q, jtj_q, jtr_q);
    ++evaluations;
    if (c && *c < cost) {
      p = q, cost = *c, jtj = jtj_q, jtr = jtr_q;
      lambda = std::max(1e-7, lambda / 3.0);
      if (step.head<8>().cwiseAbs().maxCoeff() < 2e-3) break;
    } else {
      lambda *= 8.0;
      if (lambda > 1e6) break;
    }
  }
  RefinedCorners out;
  out.corners = corners_of(p);
  out.sigma_px = p[8];
  const double n = static_cast<double>(fit.sample_count());
  out.rms_before = std::sqrt(cost0 / n);
  out.rms_after = std::sqrt(cost / n);
  double side = 0.0;
  for (int k = 0; k < 4; ++k) side = std::max(side, (corners[(k + 1) % 4] - corners[k]).norm());
  const double max_shift =
      std::min(params.max_shift_px, params.max_shift_cells * side / width_at_border);
  for (int k = 0; k < 4; ++k) {
    if ((out.corners[k] - corners[k]).norm() > max_shift) return std::nullopt;
  }
  if (!(p[10] >= params.min_contrast) || p[8] < 0.1 || p[8] > 5.0) return std::nullopt;
  return out;
}

}  // namespace aerie::vision
