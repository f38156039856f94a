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
  const Tile& tile(int64_t tx, int64_t ty);
  ThermalFieldParams p_;
  std::unordered_map<uint64_t, std::unique_ptr<Tile>> tiles_;
  uint64_t last_key_ = ~uint64_t{0};
  const Tile* last_ = nullptr;
};

}  // namespace aerie::sim
