#pragma once
/// The renderer's per-pixel step: where each pixel's ray meets the ground
/// plane, and the albedo there, sampled bilinearly from the ground texture
/// and, over the pad's window, from the pad texture. One pass writes the
/// albedo directly, with no coordinate maps in between.
///
/// Bilinear sampling is in fixed point (8-bit fractions, exact integer
/// arithmetic); the coordinates are plain IEEE float operations in one
/// fixed order, never fused into multiply-adds (this file is compiled with
/// -ffp-contract=off). The AVX2 path and the scalar path therefore give the
/// same bits, and a run is the same whichever the machine has.

#include <cstdint>

namespace aerie::sim::detail {

/// Clamp by value (std::clamp's references keep loops from vectorising).
inline float clampf(float x, float lo, float hi) {
  x = x < lo ? lo : x;
  return x > hi ? hi : x;
}

/// An 8-bit texture (a view of one mip level).
struct Texture8 {
  const uint8_t* data = nullptr;
  int step = 0;  ///< bytes per row
  int cols = 0, rows = 0;
};

struct ShadeArgs {
  float r00, r01, r02, r10, r11, r12, r20, r21, r22;      // R_WC
  float cx, cyy, cz;                                      // camera position in W
  float g_x0, g_y0, g_scale, g_span, g_size, g_inv_size;  // ground texture placement
  float pad_x, pad_y, cy, sy, ox, oy, p_off, p_scale;     // pad texture placement
  Texture8 ground, pad;
};

/// Albedo of n consecutive pixels whose rays are (rays_x, rays_y), with
/// `valid` 1 where the lens gives a ray. With `with_pad`, a pixel whose
/// bilinear footprint lies inside the pad texture takes the pad's albedo.
/// Rays that miss the ground get the ground's albedo below the camera; the
/// caller paints them as sky.
void shade(int n, const float* rays_x, const float* rays_y, const float* valid, const ShadeArgs& a,
           bool with_pad, uint8_t* albedo);

/// The same, never using the AVX2 path (for tests: it must agree bit for bit).
void shade_scalar(int n, const float* rays_x, const float* rays_y, const float* valid,
                  const ShadeArgs& a, bool with_pad, uint8_t* albedo);

}  // namespace aerie::sim::detail
