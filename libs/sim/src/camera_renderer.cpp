#include "aerie/sim/camera_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "aerie/vision/pad_drawing.hpp"
#include "ground_shader.hpp"

namespace aerie::sim {

using Eigen::Vector2d;
using Eigen::Vector3d;
using params::Bounds;

CameraSensorParams CameraSensorParams::read(const params::Reader& r) {
  CameraSensorParams p;
  p.full_well_e = r.number("full_well_e", Bounds::positive());
  p.read_noise_e = r.number("read_noise_e", Bounds::non_negative());
  p.max_gain = r.number("max_gain", Bounds::at_least(1.0));
  p.exposure_min_s = r.number("exposure_min_ms", Bounds::positive()) * 1e-3;
  p.exposure_max_s = r.number("exposure_max_ms", Bounds::positive()) * 1e-3;
  if (p.exposure_max_s <= p.exposure_min_s)
    r.fail("exposure_max_ms", "must exceed exposure_min_ms");
  p.target_mean_dn = r.number("target_mean_dn", Bounds::closed(10, 245));
  p.auto_exposure_rate = r.number("auto_exposure_rate", Bounds::closed(0, 1));
  p.lens_blur_px = r.number("lens_blur_px", Bounds::closed(0, 5));
  p.daylight_e_per_s = r.number("daylight_e_per_s", Bounds::positive());
  r.finish();
  return p;
}

namespace {

// The exposure loop below is also compiled for AVX2 and picked at load
// time: 8 floats a step instead of SSE2's 4. AVX2 alone does not enable FMA,
// so no multiply-add is fused and both versions give the same bits.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define AERIE_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define AERIE_SIMD_CLONES
#endif

// Albedo -> DN through per-level mean and noise tables, one pooled normal
// sample per pixel.
AERIE_SIMD_CLONES void expose(int n, const uint8_t* __restrict albedo, const float* __restrict mean,
                              const float* __restrict sigma, const float* __restrict noise,
                              uint8_t* __restrict out) {
  for (int i = 0; i < n; ++i) {
    const float v = mean[albedo[i]] + sigma[albedo[i]] * noise[i];
    out[i] = static_cast<uint8_t>(detail::clampf(v + 0.5f, 0.0f, 255.0f));
  }
}

detail::Texture8 texture8(const cv::Mat& level) {
  return {level.ptr<uint8_t>(0), static_cast<int>(level.step[0]), level.cols, level.rows};
}

std::vector<cv::Mat> pyramid(const cv::Mat& base) {
  std::vector<cv::Mat> levels{base};
  while (std::min(levels.back().rows, levels.back().cols) > 16) {
    cv::Mat next;
    cv::pyrDown(levels.back(), next);
    levels.push_back(next);
  }
  return levels;
}

// Periodic value noise: a random n x n grid, bilinearly interpolated with wrap.
void add_octave(cv::Mat& acc, int n, double amplitude, Rng& rng) {
  std::vector<double> grid(static_cast<size_t>(n) * n);
  for (auto& g : grid) g = rng.uniform(-1.0, 1.0);
  const int size = acc.rows;
  const double scale = static_cast<double>(n) / size;
  for (int r = 0; r < size; ++r) {
    const double gy = r * scale;
    const int y0 = static_cast<int>(gy);
    const double fy = gy - y0;
    const int y1 = (y0 + 1) % n;
    float* row = acc.ptr<float>(r);
    for (int c = 0; c < size; ++c) {
      const double gx = c * scale;
      const int x0 = static_cast<int>(gx);
      const double fx = gx - x0;
      const int x1 = (x0 + 1) % n;
      const double v = (1 - fy) * ((1 - fx) * grid[y0 * n + x0] + fx * grid[y0 * n + x1]) +
                       fy * ((1 - fx) * grid[y1 * n + x0] + fx * grid[y1 * n + x1]);
      row[c] += static_cast<float>(amplitude * v);
    }
  }
}

cv::Mat ground_texture(Rng& rng, int size) {
  // Soil and sparse vegetation: broad patches, medium clumps, fine grain.
  cv::Mat acc(size, size, CV_32FC1, cv::Scalar(0.33f));
  add_octave(acc, 8, 0.08, rng);
  add_octave(acc, 64, 0.07, rng);
  add_octave(acc, 256, 0.05, rng);
  add_octave(acc, 1024, 0.04, rng);
  for (int r = 0; r < size; ++r) {
    float* row = acc.ptr<float>(r);
    for (int c = 0; c < size; ++c) row[c] += static_cast<float>(0.03 * rng.normal());
  }
  // Stones: small bright and dark blobs.
  for (int i = 0; i < size * size / 4000; ++i) {
    const cv::Point center(static_cast<int>(rng.uniform(0, size)),
                           static_cast<int>(rng.uniform(0, size)));
    const int radius = static_cast<int>(rng.uniform(1, 6));
    cv::circle(acc, center, radius, cv::Scalar(rng.bernoulli(0.5) ? 0.55 : 0.15), cv::FILLED,
               cv::LINE_AA);
  }
  cv::Mat out;
  acc.convertTo(out, CV_8UC1, 255.0);
  return out;
}

}  // namespace

GroundScene::GroundScene(const vision::TagBundle& bundle, const vision::TagFamily& family,
                         const PadParams& pad, uint64_t seed)
    : pad_pose_(pad) {
  Rng rng = Rng(seed).derive("ground-texture");
  ground_.texel_m = 0.01;
  ground_.levels = pyramid(ground_texture(rng, 2048));
  // The renderer wraps ground coordinates into the tile itself; one extra
  // wrapped row and column let bilinear sampling cross the seam exactly.
  for (cv::Mat& level : ground_.levels) {
    cv::Mat padded;
    cv::copyMakeBorder(level, padded, 0, 1, 0, 1, cv::BORDER_WRAP);
    level = padded;
  }

  // The station in the pad frame: deck, charging surface, tags with borders.
  const double half_surface = 0.5 * pad.size_m;
  const vision::PadExtent e = vision::pad_extent(bundle, family, pad.size_m, 0.15);
  const double texel = 0.0015;
  pad_.texel_m = texel;
  pad_.origin_m = Vector2d(e.x0, e.y0);
  const int cols = static_cast<int>(std::ceil((e.x1 - e.x0) / texel));
  const int rows = static_cast<int>(std::ceil((e.y1 - e.y0) / texel));
  const vision::TagPainter painter(bundle, family);
  auto albedo = [&](double x, double y) -> double {
    if (const auto black = painter.black_at(x, y)) return *black ? 0.06 : 0.92;
    if (std::abs(x) < half_surface && std::abs(y) < half_surface) {
      // Contact patches: bright strips on a dark plate.
      const double phase = std::fmod(x + half_surface, 0.09);
      return phase < 0.05 ? 0.62 : 0.22;
    }
    return 0.85;  // the white board the tags are printed on
  };
  const double x0 = e.x0, y0 = e.y0;
  cv::Mat tex(rows, cols, CV_8UC1);
  constexpr int kSub = 3;  // 3 x 3 supersampling per texel
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      double sum = 0.0;
      for (int i = 0; i < kSub; ++i) {
        for (int j = 0; j < kSub; ++j) {
          sum += albedo(x0 + (c + (j + 0.5) / kSub) * texel, y0 + (r + (i + 0.5) / kSub) * texel);
        }
      }
      tex.at<uint8_t>(r, c) = cv::saturate_cast<uint8_t>(255.0 * sum / (kSub * kSub));
    }
  }
  pad_.levels = pyramid(tex);
}

CameraRenderer::CameraRenderer(const vision::CameraModel& model, const GroundScene& scene,
                               const CameraSensorParams& params, Rng rng)
    : model_(model), scene_(scene), p_(params), rng_(std::move(rng)) {
  const int n = model.width() * model.height();
  ray_x_.resize(n);
  ray_y_.resize(n);
  ray_valid_.resize(n);
  for (int v = 0; v < model.height(); ++v) {
    for (int u = 0; u < model.width(); ++u) {
      const Vector3d ray = model.unproject(Vector2d(u, v));
      const int i = v * model.width() + u;
      ray_valid_[i] = ray.z() > 1e-6 ? 1.0f : 0.0f;
      const bool border = u == 0 || v == 0 || u == model.width() - 1 || v == model.height() - 1;
      if (border) border_rays_.push_back(i);
      ray_x_[i] = static_cast<float>(ray.x() / ray.z());
      ray_y_[i] = static_cast<float>(ray.y() / ray.z());
    }
  }
  noise_pool_.resize(static_cast<size_t>(n) * 6);
  for (auto& x : noise_pool_) x = static_cast<float>(rng_.normal());
  exposure_s_ =
      std::clamp(p_.target_mean_dn / 255.0 * p_.full_well_e / (0.35 * p_.daylight_e_per_s),
                 p_.exposure_min_s, p_.exposure_max_s);
}

void CameraRenderer::sample_scene(const geometry::Pose& T_WC, cv::Mat& albedo) {
  const Eigen::Matrix3f R = T_WC.q.toRotationMatrix().cast<float>();
  const Eigen::Vector3f c = T_WC.p.cast<float>();
  const auto& ground = scene_.ground();
  const auto& pad = scene_.pad();
  const PadParams& pp = scene_.pad_pose();

  // Mip levels from the footprint of the central pixel.
  const Vector3d axis = T_WC.q * Vector3d::UnitZ();
  const double slant = axis.z() < -1e-3 ? T_WC.p.z() / -axis.z() : 1e3;
  const double footprint = std::max(1e-6, slant / model_.fu());
  auto level = [&](const GroundScene::Texture& t) {
    // The finest level whose texels are no smaller than the pixel footprint
    // (the pyramid's Gaussian prefilter does the anti-aliasing).
    const double l = std::floor(std::log2(footprint / t.texel_m));
    return std::clamp(static_cast<int>(l), 0, static_cast<int>(t.levels.size()) - 1);
  };
  const int lg = level(ground), lp = level(pad);
  const float g_scale = static_cast<float>(1.0 / (ground.texel_m * std::ldexp(1.0, lg)));
  const float g_size =
      static_cast<float>(ground.levels[lg].cols - 1);  // the tile, without the seam copy
  const float g_inv_size = 1.0f / g_size;
  // A whole number of tiles below the camera position, minus three tiles.
  const double tile_m = g_size / g_scale;
  const float g_x0 =
      static_cast<float>(std::floor(T_WC.p.x() / tile_m - 3.0) * tile_m + 0.5 * ground.texel_m);
  const float g_y0 =
      static_cast<float>(std::floor(T_WC.p.y() / tile_m - 3.0) * tile_m + 0.5 * ground.texel_m);
  const float g_span = 7.0f * g_size;
  const float p_scale = static_cast<float>(1.0 / (pad.texel_m * std::ldexp(1.0, lp)));
  const float p_off = static_cast<float>(0.5 * pad.texel_m);
  const float cy = static_cast<float>(std::cos(pp.yaw_rad)),
              sy = static_cast<float>(std::sin(pp.yaw_rad));
  const float pad_x = static_cast<float>(pp.x_m), pad_y = static_cast<float>(pp.y_m);
  const float ox = static_cast<float>(pad.origin_m.x()), oy = static_cast<float>(pad.origin_m.y());

  const int n = model_.width() * model_.height();
  const float* rays_x = ray_x_.data();
  const float* rays_y = ray_y_.data();
  const detail::ShadeArgs args{R(0, 0),
                               R(0, 1),
                               R(0, 2),
                               R(1, 0),
                               R(1, 1),
                               R(1, 2),
                               R(2, 0),
                               R(2, 1),
                               R(2, 2),
                               c.x(),
                               c.y(),
                               c.z(),
                               g_x0,
                               g_y0,
                               g_scale,
                               g_span,
                               g_size,
                               g_inv_size,
                               pad_x,
                               pad_y,
                               cy,
                               sy,
                               ox,
                               oy,
                               p_off,
                               p_scale,
                               texture8(ground.levels[lg]),
                               texture8(pad.levels[lp])};
  const float* __restrict valid = ray_valid_.data();
  // Sky is possible only if some border ray points above the horizon.
  bool any_sky = false;
  for (const int i : border_rays_) {
    const float wz = R(2, 0) * ray_x_[i] + R(2, 1) * ray_y_[i] + R(2, 2);
    any_sky |= !(wz < -1e-6f && valid[i] > 0.0f);
  }
  // Only the pixels that can see the pad need its texture: the box of the
  // projections of points along the texture's outline (the whole image if
  // any of them is not in front of the camera).
  int r0 = 0, r1 = model_.height() - 1, c0 = 0, c1 = model_.width() - 1;
  {
    const geometry::Pose T_CW = T_WC.inverse();
    const double w_m = pad.texel_m * pad.levels[0].cols, h_m = pad.texel_m * pad.levels[0].rows;
    const double cyaw = std::cos(pp.yaw_rad), syaw = std::sin(pp.yaw_rad);
    double u_lo = 1e9, u_hi = -1e9, v_lo = 1e9, v_hi = -1e9;
    bool all_in_front = true;
    constexpr int kPerEdge = 8;
    for (int k = 0; k < 4 * kPerEdge && all_in_front; ++k) {
      const int edge = k / kPerEdge;
      const double f = static_cast<double>(k % kPerEdge) / kPerEdge;
      const double a = edge == 0 ? f : edge == 1 ? 1.0 : edge == 2 ? 1.0 - f : 0.0;
      const double b = edge == 0 ? 0.0 : edge == 1 ? f : edge == 2 ? 1.0 : 1.0 - f;
      const double xp = pad.origin_m.x() + a * w_m, yp = pad.origin_m.y() + b * h_m;
      const Vector3d p_W(pp.x_m + cyaw * xp - syaw * yp, pp.y_m + syaw * xp + cyaw * yp, 0.0);
      const auto pix = model_.project(T_CW * p_W);
      if (!pix) {
        all_in_front = false;
        break;
      }
      u_lo = std::min(u_lo, pix->x()), u_hi = std::max(u_hi, pix->x());
      v_lo = std::min(v_lo, pix->y()), v_hi = std::max(v_hi, pix->y());
    }
    if (all_in_front) {
      // A margin for the bowing of edges under lens distortion.
      // The bounds are clamped as doubles first: a pad far outside the view
      // projects to pixels beyond int range, and its box may miss the image.
      const double margin = 0.05 * std::max(u_hi - u_lo, v_hi - v_lo) + 2.0;
      const auto clamp_px = [](double x, int hi) {
        return static_cast<int>(std::clamp(x, -1.0, static_cast<double>(hi) + 1.0));
      };
      c0 = std::max(0, clamp_px(u_lo - margin, model_.width()));
      c1 = std::min(model_.width() - 1, clamp_px(u_hi + margin, model_.width()));
      r0 = std::max(0, clamp_px(v_lo - margin, model_.height()));
      r1 = std::min(model_.height() - 1, clamp_px(v_hi + margin, model_.height()));
    }
  }
  // Ground alone outside the pad's window, ground and pad inside it.
  const int w = model_.width();
  uint8_t* out = albedo.ptr<uint8_t>(0);
  const auto span = [&](int first, int count, bool with_pad) {
    if (count > 0)
      detail::shade(count, rays_x + first, rays_y + first, valid + first, args, with_pad,
                    out + first);
  };
  if (r1 < r0 || c1 < c0) {
    span(0, n, false);
  } else {
    span(0, r0 * w, false);
    for (int r = r0; r <= r1; ++r) {
      span(r * w, c0, false);
      span(r * w + c0, c1 - c0 + 1, true);
      span(r * w + c1 + 1, w - 1 - c1, false);
    }
    span((r1 + 1) * w, n - (r1 + 1) * w, false);
  }
  if (any_sky) {
    uint8_t* a = albedo.ptr<uint8_t>(0);
    for (int i = 0; i < n; ++i) {
      const float wz = R(2, 0) * ray_x_[i] + R(2, 1) * ray_y_[i] + R(2, 2);
      if (!(wz < -1e-6f && valid[i] > 0.0f)) a[i] = 230;  // bright sky
    }
  }
}

void CameraRenderer::apply_motion_blur(const geometry::Pose& open, const geometry::Pose& close,
                                       cv::Mat& img) const {
  // Image motion of the ground point seen at the image centre.
  const Vector3d axis = open.q * Vector3d::UnitZ();
  if (axis.z() > -1e-3) return;
  const Vector3d ground = open.p + axis * (open.p.z() / -axis.z());
  const auto a = model_.project(open.inverse() * ground);
  const auto b = model_.project(close.inverse() * ground);
  if (!a || !b) return;
  const Vector2d d = *b - *a;
  const double len = d.norm();
  if (len < 0.5) return;
  const int half = static_cast<int>(std::ceil(0.5 * len)) + 1;
  cv::Mat k = cv::Mat::zeros(2 * half + 1, 2 * half + 1, CV_32FC1);
  const int samples = static_cast<int>(std::ceil(len * 4.0)) + 1;
  for (int s = 0; s < samples; ++s) {
    const Vector2d p = d * (static_cast<double>(s) / (samples - 1) - 0.5) + Vector2d(half, half);
    const int x0 = static_cast<int>(std::floor(p.x())), y0 = static_cast<int>(std::floor(p.y()));
    const double fx = p.x() - x0, fy = p.y() - y0;
    k.at<float>(y0, x0) += static_cast<float>((1 - fx) * (1 - fy));
    k.at<float>(y0, x0 + 1) += static_cast<float>(fx * (1 - fy));
    k.at<float>(y0 + 1, x0) += static_cast<float>((1 - fx) * fy);
    k.at<float>(y0 + 1, x0 + 1) += static_cast<float>(fx * fy);
  }
  k /= cv::sum(k)[0];
  cv::filter2D(img, img, -1, k, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
}

void CameraRenderer::apply_radiometry(const cv::Mat& albedo, double illumination, cv::Mat& out) {
  // Albedo -> photo-electrons -> DN with shot and read noise, gain, 8 bits.
  const double dn_per_e = 255.0 / p_.full_well_e * gain_;
  const double e_per_level = p_.daylight_e_per_s * illumination * exposure_s_ / 255.0;
  float mean[256], sigma[256];
  for (int a = 0; a < 256; ++a) {
    const double e = a * e_per_level;
    mean[a] = static_cast<float>(e * dn_per_e);
    sigma[a] = static_cast<float>(std::sqrt(e + p_.read_noise_e * p_.read_noise_e) * dn_per_e);
  }
  const int n = albedo.rows * albedo.cols;
  const size_t offset =
      static_cast<size_t>(rng_.uniform(0.0, static_cast<double>(noise_pool_.size() - n)));
  out.create(albedo.rows, albedo.cols, CV_8UC1);
  expose(n, albedo.ptr<uint8_t>(0), mean, sigma, noise_pool_.data() + offset, out.ptr<uint8_t>(0));
}

cv::Mat CameraRenderer::render(const geometry::Pose& T_WC_open, const geometry::Pose& T_WC_close,
                               double illumination) {
  geometry::Pose mid;
  mid.p = 0.5 * (T_WC_open.p + T_WC_close.p);
  mid.q = T_WC_open.q.slerp(0.5, T_WC_close.q);
  albedo_.create(model_.height(), model_.width(), CV_8UC1);
  sample_scene(mid, albedo_);
  apply_motion_blur(T_WC_open, T_WC_close, albedo_);
  if (p_.lens_blur_px > 0.05) {
    // 3 sigma fits the kernel for the sub-pixel PSFs of a focused lens.
    const int k =
        p_.lens_blur_px < 0.7 ? 3 : 2 * static_cast<int>(std::ceil(3.0 * p_.lens_blur_px)) + 1;
    cv::GaussianBlur(albedo_, blurred_, cv::Size(k, k), p_.lens_blur_px);
  } else {
    blurred_ = albedo_;
  }
  cv::Mat out;
  apply_radiometry(blurred_, illumination, out);
  // Auto-exposure: towards the target mean, but never letting the brightest
  // 0.5 % of the frame clip (the tags' white must not saturate: a clipped
  // edge moves the detected corners inwards). Exposure first, then gain. The
  // statistics come from a 1-in-16 subsample.
  int hist[256] = {0};
  double sum = 0.0;
  int count = 0;
  for (int r = 0; r < out.rows; r += 4) {
    const uint8_t* row = out.ptr<uint8_t>(r);
    for (int c = 0; c < out.cols; c += 4) {
      ++hist[row[c]];
      sum += row[c];
      ++count;
    }
  }
  int p995 = 255;
  for (int v = 255, above = 0; v >= 0; --v) {
    above += hist[v];
    if (above > count / 200) {
      p995 = v;
      break;
    }
  }
  const double mean = std::max(1.0, sum / count);
  const double wanted = std::min(p_.target_mean_dn / mean, 230.0 / std::max(1, p995));
  const double factor = std::pow(wanted, p_.auto_exposure_rate);
  const double total = exposure_s_ * gain_ * factor;
  exposure_s_ = std::clamp(total, p_.exposure_min_s, p_.exposure_max_s);
  gain_ = std::clamp(total / exposure_s_, 1.0, p_.max_gain);
  return out;
}

}  // namespace aerie::sim
