#include "aerie/sim/thermal_field.hpp"

#include <algorithm>
#include <cmath>

namespace aerie::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

// SplitMix64's finaliser (Steele et al., "Fast splittable pseudorandom number
// generators", 2014): a well-mixed hash of a lattice point.
uint64_t mix(uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The lattice value in [-1, 1] at integer point (i, j) of one noise layer.
double lattice(int64_t i, int64_t j, uint64_t layer_seed) {
  const uint64_t h = mix(layer_seed ^ mix(static_cast<uint64_t>(i) * 0x632be59bd9b4e019ULL ^
                                          static_cast<uint64_t>(j)));
  return static_cast<double>(h >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

double smooth(double s) {
  return s * s * (3.0 - 2.0 * s);
}

// Value noise in [-1, 1] with unit lattice spacing, C1 across cells.
double value_noise(double x, double y, uint64_t layer_seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto i = static_cast<int64_t>(fx), j = static_cast<int64_t>(fy);
  const double sx = smooth(x - fx), sy = smooth(y - fy);
  const double a = lattice(i, j, layer_seed), b = lattice(i + 1, j, layer_seed);
  const double c = lattice(i, j + 1, layer_seed), d = lattice(i + 1, j + 1, layer_seed);
  return (a + (b - a) * sx) * (1.0 - sy) + (c + (d - c) * sx) * sy;
}

// A fractal sum of `octaves` value-noise layers, the first with lattice
// spacing `scale_m`, each next at half the spacing and half the weight;
// normalised to about [-1, 1].
double fractal(double x_m, double y_m, double scale_m, int octaves, uint64_t seed) {
  double sum = 0.0, weight = 1.0, total = 0.0, s = scale_m;
  for (int o = 0; o < octaves; ++o) {
    sum += weight * value_noise(x_m / s, y_m / s, mix(seed + static_cast<uint64_t>(o)));
    total += weight;
    weight *= 0.5;
    s *= 0.5;
  }
  return sum / total;
}

}  // namespace

ThermalField::ThermalField(const ThermalFieldParams& p) : p_(p) {}

double ThermalField::daily_factor(double t_s) const {
  // The surface peaks about two hours after solar noon.
  const double hour = p_.start_hour + t_s / 3600.0;
  return std::sin(2.0 * kPi * (hour - 8.0) / 24.0);
}

std::array<float, 2> ThermalField::layers_at(double x_m, double y_m) const {
  const double material = fractal(x_m, y_m, p_.material_scale_m, 4, mix(p_.seed) ^ 0x5eedULL);
  // Rock where the material layer is high, blended over a band.
  const double rock = std::clamp((material - 0.05) / 0.3, 0.0, 1.0);
  const double swing = p_.swing_low_k + (p_.swing_high_k - p_.swing_low_k) * smooth(rock);
  const double offset = p_.offset_k * fractal(x_m, y_m, 3.0, 4, mix(p_.seed) ^ 0x0ff5e7ULL);
  return {static_cast<float>(offset), static_cast<float>(swing)};
}

const ThermalField::Tile& ThermalField::find_tile(uint64_t key, int64_t tx, int64_t ty) {
  auto it = tiles_.find(key);
  if (it == tiles_.end()) {
    if (tiles_.size() >= kMaxTiles) tiles_.clear();
    auto t = std::make_unique<Tile>();
    constexpr int n = kTileCells + 1;
    t->corners.resize(2 * n * n);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const double x = (static_cast<double>(tx) * kTileCells + i) * kCell_m;
        const double y = (static_cast<double>(ty) * kTileCells + j) * kCell_m;
        const auto l = layers_at(x, y);
        t->corners[2 * (j * n + i)] = l[0];
        t->corners[2 * (j * n + i) + 1] = l[1];
      }
    }
    it = tiles_.emplace(key, std::move(t)).first;
  }
  last_key_ = key;
  last_ = it->second.get();
  return *last_;
}

double ThermalField::temperature_k(double x_m, double y_m, double t_s) {
  return temperature_at(x_m, y_m, daily_factor(t_s));
}

}  // namespace aerie::sim
