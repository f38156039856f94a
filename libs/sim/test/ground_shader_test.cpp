// The renderer's shader: the AVX2 path gives the scalar path's bits, the
// bilinear sampling reads the texture where the ray meets the ground, and
// the pad texture covers the ground exactly where its footprint lies.
#include "../src/ground_shader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "aerie/core/random.hpp"

namespace aerie::sim::detail {
namespace {

struct Image {
  int cols, rows;
  std::vector<uint8_t> px;
  Texture8 view() const { return {px.data(), cols, cols, rows}; }
};

// A camera at height h looking straight down (camera z to world -z).
ShadeArgs looking_down(double h, const Image& ground, const Image& pad) {
  ShadeArgs a{};
  a.r00 = 1.0f, a.r11 = -1.0f, a.r22 = -1.0f;
  a.cz = static_cast<float>(h);
  a.g_scale = 1.0f;  // 1 m texels, the tile from the origin
  a.g_size = static_cast<float>(ground.cols - 1);
  a.g_inv_size = 1.0f / a.g_size;
  a.g_span = 7.0f * a.g_size;
  a.cy = 1.0f;
  a.p_scale = 1.0f;
  a.ground = ground.view();
  a.pad = pad.view();
  return a;
}

TEST(GroundShader, Avx2PathGivesTheScalarPathsBits) {
#if defined(__x86_64__)
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "this CPU has no AVX2 path to compare";
#endif
  Rng rng(7);
  Image ground{301, 301, {}}, pad{97, 61, {}};
  for (Image* im : {&ground, &pad}) {
    im->px.resize(static_cast<size_t>(im->cols) * im->rows);
    for (auto& v : im->px) v = static_cast<uint8_t>(rng.uniform(0.0, 256.0));
  }
  // Rays of a wide lens, some outside it, from cameras tilted up to beyond
  // the horizon, at many heights and pad placements.
  constexpr int n = 4099;  // not a multiple of 8: the scalar tail runs too
  std::vector<float> rx(n), ry(n), valid(n);
  for (int i = 0; i < n; ++i) {
    rx[i] = static_cast<float>(rng.uniform(-1.5, 1.5));
    ry[i] = static_cast<float>(rng.uniform(-1.0, 1.0));
    valid[i] = rng.bernoulli(0.95) ? 1.0f : 0.0f;
  }
  for (int trial = 0; trial < 200; ++trial) {
    ShadeArgs a = looking_down(rng.uniform(0.2, 30.0), ground, pad);
    const double tilt = rng.uniform(0.0, 1.8), yaw = rng.uniform(-3.2, 3.2);
    const double ct = std::cos(tilt), st = std::sin(tilt), cy = std::cos(yaw), sy = std::sin(yaw);
    // R = Rz(yaw) Rx(tilt) diag(1, -1, -1)
    a.r00 = static_cast<float>(cy), a.r01 = static_cast<float>(sy * ct);
    a.r02 = static_cast<float>(-sy * st);
    a.r10 = static_cast<float>(sy), a.r11 = static_cast<float>(-cy * ct);
    a.r12 = static_cast<float>(cy * st);
    a.r20 = 0.0f, a.r21 = static_cast<float>(-st), a.r22 = static_cast<float>(-ct);
    a.cx = static_cast<float>(rng.uniform(-500.0, 500.0));
    a.cyy = static_cast<float>(rng.uniform(-500.0, 500.0));
    a.g_x0 = static_cast<float>(std::floor(a.cx / a.g_size - 3.0) * a.g_size + 0.5);
    a.g_y0 = static_cast<float>(std::floor(a.cyy / a.g_size - 3.0) * a.g_size + 0.5);
    a.pad_x = a.cx + static_cast<float>(rng.uniform(-60.0, 60.0));
    a.pad_y = a.cyy + static_cast<float>(rng.uniform(-60.0, 60.0));
    const double pad_yaw = rng.uniform(-3.2, 3.2);
    a.cy = static_cast<float>(std::cos(pad_yaw)), a.sy = static_cast<float>(std::sin(pad_yaw));
    a.ox = -48.0f, a.oy = -30.0f, a.p_off = 0.5f;
    a.p_scale = static_cast<float>(rng.uniform(0.3, 3.0));
    std::vector<uint8_t> fast(n), plain(n);
    const bool with_pad = trial % 4 != 0;
    shade(n, rx.data(), ry.data(), valid.data(), a, with_pad, fast.data());
    shade_scalar(n, rx.data(), ry.data(), valid.data(), a, with_pad, plain.data());
    int differ = 0;
    for (int i = 0; i < n; ++i) differ += fast[i] != plain[i];
    ASSERT_EQ(differ, 0) << "trial " << trial;
  }
}

TEST(GroundShader, SamplesTheTextureBilinearlyWhereTheRayMeetsTheGround) {
  // Ground albedo = column index: the albedo seen is the ground x in texels.
  Image ground{256, 8, {}}, pad{4, 4, std::vector<uint8_t>(16, 0)};
  ground.px.resize(256 * 8);
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 256; ++c) ground.px[r * 256 + c] = static_cast<uint8_t>(c);
  const double h = 10.0;
  ShadeArgs a = looking_down(h, ground, pad);
  a.cx = 100.0f, a.cyy = 3.0f;
  std::vector<float> rx, ry, valid;
  for (double x = 2.0; x < 250.0; x += 0.37) {
    rx.push_back(static_cast<float>((x - a.cx) / h));
    ry.push_back(0.0f);
    valid.push_back(1.0f);
  }
  std::vector<uint8_t> out(rx.size());
  shade(static_cast<int>(rx.size()), rx.data(), ry.data(), valid.data(), a, false, out.data());
  for (size_t i = 0; i < rx.size(); ++i) {
    const double x = a.cx + h * rx[i];
    EXPECT_NEAR(out[i], x, 0.51) << "at x = " << x;
  }
}

TEST(GroundShader, PadCoversTheGroundWhereItsFootprintLies) {
  Image ground{64, 64, std::vector<uint8_t>(64 * 64, 50)};
  Image pad{20, 10, std::vector<uint8_t>(200, 200)};
  ShadeArgs a = looking_down(5.0, ground, pad);
  a.cx = 30.0f, a.cyy = 30.0f;
  a.g_x0 = 0.0f, a.g_y0 = 0.0f;
  a.pad_x = 30.0f, a.pad_y = 30.0f;  // pad frame origin below the camera, no yaw
  a.ox = 0.0f, a.oy = 0.0f, a.p_off = 0.0f;
  // Ground points straight below, along +x: the pad spans x in [0, 19) m.
  std::vector<float> rx, ry, valid;
  for (double x = -5.1; x <= 25.0; x += 0.25) {  // never on an edge
    rx.push_back(static_cast<float>(x / 5.0));
    ry.push_back(-0.5f / 5.0f);  // world y = +0.5 (camera y is world -y)
    valid.push_back(1.0f);
  }
  std::vector<uint8_t> out(rx.size());
  shade(static_cast<int>(rx.size()), rx.data(), ry.data(), valid.data(), a, true, out.data());
  for (size_t i = 0; i < rx.size(); ++i) {
    const double x = 5.0 * rx[i];
    EXPECT_EQ(out[i], x >= 0.0 && x < 19.0 ? 200 : 50) << "at x = " << x;
  }
  // Without the pad, ground everywhere.
  shade(static_cast<int>(rx.size()), rx.data(), ry.data(), valid.data(), a, false, out.data());
  for (const uint8_t v : out) EXPECT_EQ(v, 50);
}

}  // namespace
}  // namespace aerie::sim::detail
