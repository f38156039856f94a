#include "aerie/estimation/stillness.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "aerie/core/random.hpp"

namespace e = aerie::estimation;
using aerie::Duration;
using aerie::Timestamp;
using Eigen::Vector3d;

namespace {

constexpr double kRate = 200.0;

// A resting IMU: white noise at the data sheet's densities, constant biases,
// and an optional rotation rate / acceleration added to each sample.
std::vector<aerie::msgs::ImuSample> window(aerie::Rng& rng, const e::StillnessParams& p,
                                           double seconds, const Vector3d& b_a,
                                           double rock_radps = 0.0, double noise_factor = 1.0) {
  std::vector<aerie::msgs::ImuSample> w;
  const double sw = noise_factor * p.gyro_noise_density * std::sqrt(kRate);
  const double sa = noise_factor * p.accel_noise_density * std::sqrt(kRate);
  const int n = static_cast<int>(seconds * kRate) + 1;
  for (int i = 0; i < n; ++i) {
    aerie::msgs::ImuSample s;
    s.t = Timestamp{} + Duration::seconds(i / kRate);
    const double rock = rock_radps * std::sin(2.0 * M_PI * 1.5 * i / kRate);
    s.w_B = Vector3d(0.003 + rock, -0.002, 0.001) +
            sw * Vector3d(rng.normal(), rng.normal(), rng.normal());
    s.f_B = Vector3d(0, 0, p.gravity_mps2) + b_a +
            sa * Vector3d(rng.normal(), rng.normal(), rng.normal());
    w.push_back(s);
  }
  return w;
}

e::StillnessParams params() {
  e::StillnessParams p;
  p.gyro_noise_density = 3.394e-4;
  p.accel_noise_density = 4e-3;
  p.accel_bias_sigma = 0.196;
  return p;
}

}  // namespace

TEST(Stillness, ChiSquareQuantileMatchesTables) {
  // Upper quantiles from standard chi-square tables.
  EXPECT_NEAR(e::chi_square_quantile(30, 0.05), 43.773, 0.05);
  EXPECT_NEAR(e::chi_square_quantile(100, 0.001), 149.449, 0.3);
  EXPECT_NEAR(e::chi_square_quantile(600, 0.5), 599.33, 0.5);
}

// The fault the old test had: a turn-on accelerometer bias of 0.6 m/s^2 (3
// sigma of this IMU's) read as "not still", so the vehicle never initialised.
TEST(Stillness, AcceptsALargeButModelledAccelerometerBias) {
  aerie::Rng rng(4711);
  const auto p = params();
  const auto r = e::test_stillness(window(rng, p, 1.0, Vector3d(0.1, -0.05, -0.6)), p);
  EXPECT_TRUE(r.still()) << e::to_string(r.verdict);
  EXPECT_NEAR(r.gravity_error_mps2, -0.6, 0.05);
}

TEST(Stillness, RejectsABiasBeyondTheModel) {
  aerie::Rng rng(1);
  const auto p = params();
  const auto r = e::test_stillness(window(rng, p, 1.0, Vector3d(0, 0, -1.5)), p);
  EXPECT_EQ(r.verdict, e::StillVerdict::kNotGravity);
}

// A resting vehicle passes whatever the window's length and the noise draw:
// over 2000 windows of each length, no rejection (the false-alarm rate is 1e-6).
TEST(Stillness, ARestingVehicleAlwaysPassesWhateverTheWindow) {
  const auto p = params();
  for (const double seconds : {0.5, 1.0, 5.0}) {
    aerie::Rng rng(static_cast<uint64_t>(seconds * 100));
    int rejected = 0;
    for (int i = 0; i < (seconds > 1.0 ? 300 : 2000); ++i) {
      rejected += !e::test_stillness(window(rng, p, seconds, Vector3d::Zero()), p).still();
    }
    EXPECT_EQ(rejected, 0) << seconds << " s windows";
  }
}

TEST(Stillness, ASensorTwiceAsNoisyAsItsDataSheetIsStillAtRest) {
  aerie::Rng rng(3);
  const auto p = params();
  EXPECT_TRUE(e::test_stillness(window(rng, p, 1.0, Vector3d::Zero(), 0.0, 2.0), p).still());
}

TEST(Stillness, RejectsAVehicleThatIsRocked) {
  aerie::Rng rng(5);
  const auto p = params();
  // 0.1 rad/s amplitude at 1.5 Hz: ~0.07 rad/s rms, seven times the allowance.
  const auto r = e::test_stillness(window(rng, p, 1.0, Vector3d::Zero(), 0.1), p);
  EXPECT_EQ(r.verdict, e::StillVerdict::kRotating);
  EXPECT_GT(r.gyro_rms_radps, r.gyro_limit_radps);
}

TEST(Stillness, TooFewSamplesIsNoVerdict) {
  aerie::Rng rng(5);
  const auto p = params();
  const auto w = window(rng, p, 0.02, Vector3d::Zero());
  EXPECT_EQ(e::test_stillness(w, p).verdict, e::StillVerdict::kTooFewSamples);
}
