#pragma once
/// Seeded random numbers. Every random draw in aerie comes from an `Rng` passed
/// in explicitly, so the same scenario and seed give bit-identical output.
///
/// The generator is xoshiro256** (Blackman & Vigna, "Scrambled linear
/// pseudorandom number generators", 2021), seeded through SplitMix64. Normal
/// deviates use the Box-Muller transform on our own uniform draws, so results
/// do not depend on the standard library's distribution implementations.

#include <array>
#include <cstdint>
#include <string_view>

namespace aerie {

class Rng {
 public:
  explicit Rng(uint64_t seed);

  /// An independent generator for a named consumer (e.g. "imu.gyro"). It depends
  /// only on this generator's seed and the name, never on how many numbers were
  /// drawn, so adding a consumer does not perturb the streams of the others.
  [[nodiscard]] Rng derive(std::string_view name) const;

  [[nodiscard]] uint64_t next_u64();
  /// Uniform in [0, 1).
  [[nodiscard]] double uniform();
  /// Uniform in [lo, hi).
  [[nodiscard]] double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal deviate.
  [[nodiscard]] double normal();
  /// Normal deviate with the given mean and standard deviation.
  [[nodiscard]] double normal(double mean, double stddev) { return mean + stddev * normal(); }
  /// True with probability p.
  [[nodiscard]] bool bernoulli(double p) { return uniform() < p; }

  [[nodiscard]] uint64_t seed() const { return seed_; }

 private:
  uint64_t seed_;
  std::array<uint64_t, 4> s_{};
  double spare_normal_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace aerie
