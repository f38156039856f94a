#pragma once
/// The ground's surface temperature, the scene the payload's thermal camera
/// sees (paper §3: a FLIR Ax5-series camera; §8.2, Fig. "Thermal images": a
/// rock formation cool in the morning and heated up at noon).
///
/// The field is a pure function of the ground point, the time of day and a
/// seed, so every capture of the same spot agrees with every other one up to
/// the sensor's noise and the sun's progress in between. It has two layers of
/// value noise (fractal sums of smoothly interpolated lattice values): the
/// materials (vegetation, soil and rock, whose daily swing grows from
/// `swing_low_k` to `swing_high_k`) and small offsets from moisture and
/// shade. The daily swing follows the sun with a two-hour lag, peaking at 14 h
/// local solar time.
///
/// Sampling is through cached tiles of both layers, `kTileCells` cells of
/// `kCell_m` each way, so a capture costs a few nanoseconds per pixel.

#include <array>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

namespace aerie::sim {

struct ThermalFieldParams {
  uint64_t seed = 1;
  double mean_k = 293.15;        ///< the ground's daily mean temperature
  double offset_k = 3.0;         ///< peak of the small moisture and shade offsets
  double swing_low_k = 4.0;      ///< half the daily swing of vegetation
  double swing_high_k = 14.0;    ///< half the daily swing of bare rock
  double start_hour = 9.0;       ///< local solar time at t = 0 [h]
  double material_scale_m = 12;  ///< size of the material patches
};

class ThermalField {
 public:
  explicit ThermalField(const ThermalFieldParams& p);
  /// Surface temperature [K] at the ground point (x, y) of W at `t_s` (seconds
  /// since the start of the run), bilinear between the tile cells.
  [[nodiscard]] double temperature_k(double x_m, double y_m, double t_s);
  /// The same with the day's factor given (one per capture).
  [[nodiscard]] double temperature_at(double x_m, double y_m, double daily);
  /// The day's factor in [-1, 1] that multiplies the swing at `t_s`.
  [[nodiscard]] double daily_factor(double t_s) const;
  /// The layers at one cell corner, computed without the cache: base offset
  /// and swing [K] (what the tiles hold).
  [[nodiscard]] std::array<float, 2> layers_at(double x_m, double y_m) const;

  static constexpr int kTileCells = 64;
  static constexpr double kCell_m = 0.125;
  /// At most this many tiles are kept (each 2 x 65 x 65 floats); the cache is
  /// emptied when it is full (tiles are recomputed identically).
  static constexpr size_t kMaxTiles = 2048;

 private:
  struct Tile {
    // (kTileCells + 1)^2 corners: base offset and swing, interleaved.
    std::vector<float> corners;
  };
  /// The tile (tx, ty), computed on first use; the last one is kept at hand.
  const Tile& tile(int64_t tx, int64_t ty) {
    const uint64_t key =
        (static_cast<uint64_t>(tx) << 32) ^ (static_cast<uint64_t>(ty) & 0xffffffffULL);
    return key == last_key_ ? *last_ : find_tile(key, tx, ty);
  }
  const Tile& find_tile(uint64_t key, int64_t tx, int64_t ty);
  ThermalFieldParams p_;
  std::unordered_map<uint64_t, std::unique_ptr<Tile>> tiles_;
  uint64_t last_key_ = ~uint64_t{0};
  const Tile* last_ = nullptr;
};

// Inline: the camera calls it once per pixel.
inline double ThermalField::temperature_at(double x_m, double y_m, double daily) {
  const double gx = x_m * (1.0 / kCell_m), gy = y_m * (1.0 / kCell_m);
  // Floor by truncation and a correction: std::floor is a libm call on
  // x86-64's baseline (no SSE4.1 rounding), twice per pixel.
  auto floor_of = [](double g) {
    const auto i = static_cast<int64_t>(g);
    return static_cast<double>(i) > g ? i - 1 : i;
  };
  const int64_t cx = floor_of(gx), cy = floor_of(gy);
  const auto fx = static_cast<double>(cx), fy = static_cast<double>(cy);
  // kTileCells is 64: the tile by an arithmetic shift (floor division, also
  // below zero), the cell within it by a mask.
  static_assert(kTileCells == 64);
  const int64_t tx = cx >> 6, ty = cy >> 6;
  const int i = static_cast<int>(cx & 63), j = static_cast<int>(cy & 63);
  const Tile& t = tile(tx, ty);
  constexpr int n = kTileCells + 1;
  const float* c00 = &t.corners[static_cast<size_t>(2 * (j * n + i))];
  const float* c01 = c00 + 2 * n;
  const double sx = gx - fx, sy = gy - fy;
  double layer[2];
  for (int k = 0; k < 2; ++k) {
    const double lo = c00[k] + (c00[k + 2] - c00[k]) * sx;
    const double hi = c01[k] + (c01[k + 2] - c01[k]) * sx;
    layer[k] = lo + (hi - lo) * sy;
  }
  return p_.mean_k + layer[0] + layer[1] * daily;
}

}  // namespace aerie::sim
