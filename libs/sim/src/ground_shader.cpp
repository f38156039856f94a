#include "ground_shader.hpp"

#include <cstring>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define AERIE_HAVE_AVX2_PATH 1
#endif

namespace aerie::sim::detail {
namespace {

// Bilinear weights in 1/256 of a texel.
constexpr int kFracBits = 8;
constexpr float kFracScale = 256.0f;
// Keeps a wrapped ground coordinate off the seam column's far side.
constexpr float kSeamMargin = 0.004f;

// Texel (u, v), both in [0, cols - 1) x [0, rows - 1): the four texels
// around it weighted in fixed point, rounded to the nearest level.
inline int bilinear(const Texture8& t, float u, float v) {
  const int U = static_cast<int>(u * kFracScale), V = static_cast<int>(v * kFracScale);
  const int fx = U & 255, fy = V & 255;
  const uint8_t* p = t.data + (V >> kFracBits) * t.step + (U >> kFracBits);
  const int top = p[0] * (256 - fx) + p[1] * fx;
  const int bottom = p[t.step] * (256 - fx) + p[t.step + 1] * fx;
  return (top * (256 - fy) + bottom * fy + 32768) >> 16;
}

inline uint8_t shade_one(float rx, float ry, float valid, const ShadeArgs& a, bool with_pad) {
  const float wx = a.r00 * rx + a.r01 * ry + a.r02;
  const float wy = a.r10 * rx + a.r11 * ry + a.r12;
  const float wz = a.r20 * rx + a.r21 * ry + a.r22;
  const bool hit = wz < -1e-6f && valid > 0.0f;
  const float s = hit ? (-a.cz) / wz : 0.0f;
  const float x = a.cx + s * wx, y = a.cyy + s * wy;
  if (with_pad && hit) {
    const float dx = x - a.pad_x, dy = y - a.pad_y;
    const float u = (a.cy * dx + a.sy * dy - a.ox - a.p_off) * a.p_scale;
    const float v = (-a.sy * dx + a.cy * dy - a.oy - a.p_off) * a.p_scale;
    if (u >= 0.0f && u < static_cast<float>(a.pad.cols - 1) && v >= 0.0f &&
        v < static_cast<float>(a.pad.rows - 1)) {
      return static_cast<uint8_t>(bilinear(a.pad, u, v));
    }
  }
  // Ground texels, shifted to be positive near the camera (far grazing rays
  // are clamped), then wrapped into the tile by truncation.
  float u = clampf((x - a.g_x0) * a.g_scale, 0.0f, a.g_span);
  float v = clampf((y - a.g_y0) * a.g_scale, 0.0f, a.g_span);
  u = u - a.g_size * static_cast<float>(static_cast<int>(u * a.g_inv_size));
  v = v - a.g_size * static_cast<float>(static_cast<int>(v * a.g_inv_size));
  u = clampf(u, 0.0f, a.g_size - kSeamMargin);
  v = clampf(v, 0.0f, a.g_size - kSeamMargin);
  return static_cast<uint8_t>(bilinear(a.ground, u, v));
}

#ifdef AERIE_HAVE_AVX2_PATH
// The same operations as shade_one, eight pixels at a time.
__attribute__((target("avx2"))) inline __m256i bilinear8(const Texture8& t, __m256 u, __m256 v) {
  const __m256 k = _mm256_set1_ps(kFracScale);
  const __m256i U = _mm256_cvttps_epi32(_mm256_mul_ps(u, k));
  const __m256i V = _mm256_cvttps_epi32(_mm256_mul_ps(v, k));
  const __m256i m255 = _mm256_set1_epi32(255), k256 = _mm256_set1_epi32(256);
  const __m256i fx = _mm256_and_si256(U, m255), fy = _mm256_and_si256(V, m255);
  const __m256i off = _mm256_add_epi32(
      _mm256_mullo_epi32(_mm256_srli_epi32(V, kFracBits), _mm256_set1_epi32(t.step)),
      _mm256_srli_epi32(U, kFracBits));
  // The two texels of each row as one 16-bit load per lane (scalar loads:
  // AVX2 gathers are slower than these on CPUs with the gather-data-
  // sampling mitigation).
  alignas(32) int o[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(o), off);
  const uint8_t* r0 = t.data;
  const uint8_t* r1 = t.data + t.step;
  const auto pair = [](const uint8_t* p) {
    uint16_t w;
    std::memcpy(&w, p, 2);
    return static_cast<int>(w);
  };
  const __m256i w0 =
      _mm256_setr_epi32(pair(r0 + o[0]), pair(r0 + o[1]), pair(r0 + o[2]), pair(r0 + o[3]),
                        pair(r0 + o[4]), pair(r0 + o[5]), pair(r0 + o[6]), pair(r0 + o[7]));
  const __m256i w1 =
      _mm256_setr_epi32(pair(r1 + o[0]), pair(r1 + o[1]), pair(r1 + o[2]), pair(r1 + o[3]),
                        pair(r1 + o[4]), pair(r1 + o[5]), pair(r1 + o[6]), pair(r1 + o[7]));
  // Texels and weights as 16-bit pairs, (t0, t1) and (256 - fx, fx): one
  // multiply-add per row gives t0 (256 - fx) + t1 fx exactly.
  const __m256i spread =
      _mm256_setr_epi8(0, -128, 1, -128, 4, -128, 5, -128, 8, -128, 9, -128, 12, -128, 13, -128, 0,
                       -128, 1, -128, 4, -128, 5, -128, 8, -128, 9, -128, 12, -128, 13, -128);
  const __m256i wx = _mm256_or_si256(_mm256_sub_epi32(k256, fx), _mm256_slli_epi32(fx, 16));
  const __m256i top = _mm256_madd_epi16(_mm256_shuffle_epi8(w0, spread), wx);
  const __m256i bottom = _mm256_madd_epi16(_mm256_shuffle_epi8(w1, spread), wx);
  const __m256i sum =
      _mm256_add_epi32(_mm256_add_epi32(_mm256_mullo_epi32(top, _mm256_sub_epi32(k256, fy)),
                                        _mm256_mullo_epi32(bottom, fy)),
                       _mm256_set1_epi32(32768));
  return _mm256_srli_epi32(sum, 16);
}

__attribute__((target("avx2"))) inline __m256 clamp8(__m256 x, __m256 lo, __m256 hi) {
  return _mm256_min_ps(_mm256_max_ps(x, lo), hi);
}

#define AERIE_AVX2 __attribute__((target("avx2")))

AERIE_AVX2 inline __m256 b8(float f) {
  return _mm256_set1_ps(f);
}

// c0 rx + c1 ry + c2, in that order.
AERIE_AVX2 inline __m256 row3(float c0, float c1, float c2, __m256 rx, __m256 ry) {
  return _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(b8(c0), rx), _mm256_mul_ps(b8(c1), ry)), b8(c2));
}

// A ground coordinate in texels, wrapped into the tile (as in shade_one).
AERIE_AVX2 inline __m256 wrap8(__m256 c, float x0, const ShadeArgs& a) {
  const __m256 zero = _mm256_setzero_ps();
  __m256 t = clamp8(_mm256_mul_ps(_mm256_sub_ps(c, b8(x0)), b8(a.g_scale)), zero, b8(a.g_span));
  const __m256 tiles = _mm256_cvtepi32_ps(_mm256_cvttps_epi32(_mm256_mul_ps(t, b8(a.g_inv_size))));
  t = _mm256_sub_ps(t, _mm256_mul_ps(b8(a.g_size), tiles));
  return clamp8(t, zero, b8(a.g_size - kSeamMargin));
}

// (c0 dx + c1 dy - origin - offset) * scale, in that order.
AERIE_AVX2 inline __m256 pad8(float c0, float c1, float origin, __m256 dx, __m256 dy,
                              const ShadeArgs& a) {
  const __m256 t = _mm256_add_ps(_mm256_mul_ps(b8(c0), dx), _mm256_mul_ps(b8(c1), dy));
  return _mm256_mul_ps(_mm256_sub_ps(_mm256_sub_ps(t, b8(origin)), b8(a.p_off)), b8(a.p_scale));
}

// lo <= x < hi, as a lane mask.
AERIE_AVX2 inline __m256 within8(__m256 x, float lo, float hi) {
  return _mm256_and_ps(_mm256_cmp_ps(x, b8(lo), _CMP_GE_OQ), _mm256_cmp_ps(x, b8(hi), _CMP_LT_OQ));
}

AERIE_AVX2 int shade_avx2(int n, const float* rays_x, const float* rays_y, const float* valid,
                          const ShadeArgs& a, bool with_pad, uint8_t* albedo) {
  const __m256 zero = _mm256_setzero_ps();
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 rx = _mm256_loadu_ps(rays_x + i), ry = _mm256_loadu_ps(rays_y + i);
    const __m256 wx = row3(a.r00, a.r01, a.r02, rx, ry);
    const __m256 wy = row3(a.r10, a.r11, a.r12, rx, ry);
    const __m256 wz = row3(a.r20, a.r21, a.r22, rx, ry);
    const __m256 hit = _mm256_and_ps(_mm256_cmp_ps(wz, b8(-1e-6f), _CMP_LT_OQ),
                                     _mm256_cmp_ps(_mm256_loadu_ps(valid + i), zero, _CMP_GT_OQ));
    const __m256 wz_safe = _mm256_blendv_ps(b8(-1.0f), wz, hit);
    const __m256 s = _mm256_and_ps(_mm256_div_ps(b8(-a.cz), wz_safe), hit);
    const __m256 x = _mm256_add_ps(b8(a.cx), _mm256_mul_ps(s, wx));
    const __m256 y = _mm256_add_ps(b8(a.cyy), _mm256_mul_ps(s, wy));
    __m256 inside = _mm256_setzero_ps();
    __m256i value = _mm256_setzero_si256();
    if (with_pad) {
      const __m256 dx = _mm256_sub_ps(x, b8(a.pad_x)), dy = _mm256_sub_ps(y, b8(a.pad_y));
      const __m256 u = pad8(a.cy, a.sy, a.ox, dx, dy, a);
      const __m256 v = pad8(-a.sy, a.cy, a.oy, dx, dy, a);
      inside =
          _mm256_and_ps(hit, _mm256_and_ps(within8(u, 0.0f, static_cast<float>(a.pad.cols - 1)),
                                           within8(v, 0.0f, static_cast<float>(a.pad.rows - 1))));
      // Lanes outside sample texel (0, 0), and are not used.
      if (_mm256_movemask_ps(inside) != 0)
        value = bilinear8(a.pad, _mm256_and_ps(u, inside), _mm256_and_ps(v, inside));
    }
    // The ground, unless the pad covers all eight pixels.
    if (_mm256_movemask_ps(inside) != 0xff) {
      const __m256i ground = bilinear8(a.ground, wrap8(x, a.g_x0, a), wrap8(y, a.g_y0, a));
      value = _mm256_blendv_epi8(ground, value, _mm256_castps_si256(inside));
    }
    // 8 x int32 (0..255) -> 8 bytes.
    const __m256i w = _mm256_packus_epi32(value, value);
    const __m256i bytes = _mm256_packus_epi16(w, w);
    const int lo = _mm_cvtsi128_si32(_mm256_castsi256_si128(bytes));
    const int hi = _mm_cvtsi128_si32(_mm256_extracti128_si256(bytes, 1));
    std::memcpy(albedo + i, &lo, 4);
    std::memcpy(albedo + i + 4, &hi, 4);
  }
  return i;
}
#undef AERIE_AVX2
#endif

}  // namespace

void shade_scalar(int n, const float* rays_x, const float* rays_y, const float* valid,
                  const ShadeArgs& a, bool with_pad, uint8_t* albedo) {
  for (int i = 0; i < n; ++i) albedo[i] = shade_one(rays_x[i], rays_y[i], valid[i], a, with_pad);
}

void shade(int n, const float* rays_x, const float* rays_y, const float* valid, const ShadeArgs& a,
           bool with_pad, uint8_t* albedo) {
  int done = 0;
#ifdef AERIE_HAVE_AVX2_PATH
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2) done = shade_avx2(n, rays_x, rays_y, valid, a, with_pad, albedo);
#endif
  shade_scalar(n - done, rays_x + done, rays_y + done, valid + done, a, with_pad, albedo + done);
}

}  // namespace aerie::sim::detail
