// The payload's thermal camera and the ground-temperature field it sees:
// overlapping captures agree, the noise is the camera's NETD, the sun warms
// rock more than vegetation, and the vehicle file's section is strict.
#include "aerie/sim/thermal_camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "aerie/core/params.hpp"

namespace aerie::sim {
namespace {

geometry::Pose level_at(double x, double y, double z) {
  return {Eigen::Quaterniond::Identity(), Eigen::Vector3d(x, y, z)};
}

double kelvin(uint16_t c) {
  return c * msgs::kThermalKelvinPerCount;
}

TEST(ThermalCamera, OverlappingCapturesAgreeWhereTheySeeTheSameGround) {
  ThermalCameraParams p;
  ThermalCamera cam(p, ThermalFieldParams{}, Rng(4));
  const double f = 0.5 * p.width_px / std::tan(0.5 * p.hfov_deg * M_PI / 180.0);
  // Moving forward by 36 pixels' worth of ground shifts the image down by
  // exactly 36 rows (the image's top is the vehicle's front).
  const int shift = 36;
  const double h = 10.0, dx = h * shift / f;
  const Timestamp t = Timestamp::from_seconds(100.0);
  const msgs::ThermalImage a = cam.capture(t, level_at(0, 0, h));
  const msgs::ThermalImage b = cam.capture(t, level_at(dx, 0, h));
  double sum = 0.0, sq = 0.0, spread = 0.0;
  int n = 0;
  double lo = 1e9, hi = -1e9;
  for (int v = 0; v + shift < p.height_px; ++v) {
    for (int u = 0; u < p.width_px; ++u) {
      const double ta = kelvin(a.counts[v * p.width_px + u]);
      const double tb = kelvin(b.counts[(v + shift) * p.width_px + u]);
      sum += tb - ta;
      sq += (tb - ta) * (tb - ta);
      lo = std::min(lo, ta);
      hi = std::max(hi, ta);
      ++n;
    }
  }
  spread = hi - lo;
  const double mean = sum / n, rms = std::sqrt(sq / n);
  EXPECT_LT(std::abs(mean), 0.005);
  // Two independent noises of 0.05 K each (plus the 0.01 K quantisation).
  EXPECT_NEAR(rms, std::sqrt(2.0) * p.netd_k, 0.012);
  // And the scene is not flat: the agreement means something.
  EXPECT_GT(spread, 3.0);
}

TEST(ThermalCamera, TheSunWarmsRockMoreThanVegetation) {
  ThermalFieldParams fp;
  ThermalField field(fp);
  // Morning (9 h) against 14 h, the day's peak, over a patch of ground.
  const double noon_s = 5.0 * 3600.0;
  EXPECT_NEAR(field.daily_factor(noon_s), 1.0, 1e-9);
  double least = 1e9, most = -1e9;
  for (int i = 0; i < 400; ++i) {
    const double x = (i % 20) * 3.1, y = (i / 20) * 2.9;
    const double warming = field.temperature_k(x, y, noon_s) - field.temperature_k(x, y, 0.0);
    least = std::min(least, warming);
    most = std::max(most, warming);
  }
  // The swing's half-amplitudes are 4 K and 14 K; from sin(pi/12) to 1.
  const double rise = 1.0 - field.daily_factor(0.0);
  EXPECT_GT(least, 0.0);
  EXPECT_LT(least, 1.5 * fp.swing_low_k * rise);
  EXPECT_GT(most, 0.8 * fp.swing_high_k * rise);
}

TEST(ThermalCamera, TheCachedTilesGiveTheFieldsOwnLayers) {
  ThermalField field(ThermalFieldParams{});
  for (double x : {-13.0, -0.125, 0.0, 7.875, 8.0, 123.5}) {
    for (double y : {-40.25, 0.0, 3.0, 16.0}) {
      const auto l = field.layers_at(x, y);
      EXPECT_NEAR(field.temperature_at(x, y, 0.5), 293.15 + l[0] + 0.5 * l[1], 1e-4)
          << x << ", " << y;
    }
  }
}

TEST(ThermalCamera, TheSameSeedGivesTheSameBits) {
  ThermalCameraParams p;
  ThermalCamera a(p, ThermalFieldParams{}, Rng(9)), b(p, ThermalFieldParams{}, Rng(9));
  const geometry::Pose T{Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())),
                         Eigen::Vector3d(5, -3, 8)};
  EXPECT_EQ(a.capture(Timestamp::from_seconds(1), T).counts,
            b.capture(Timestamp::from_seconds(1), T).counts);
}

TEST(ThermalCamera, TheVehicleFileSectionIsStrict) {
  auto read = [](const std::string& yaml) {
    return ThermalCameraParams::read(params::Reader::from_string(yaml, "v.yaml"));
  };
  const std::string ok = "rate_hz: 1\nhfov_deg: 48\nnetd_k: 0.05\n";
  EXPECT_EQ(read(ok + "resolution: [320, 256]\n").width_px, 320);
  EXPECT_THROW(read(ok + "resolution: [20000, 20000]\n"), params::ConfigError);
  EXPECT_THROW(read(ok + "resolution: [320.5, 256]\n"), params::ConfigError);
  EXPECT_THROW(read("rate_hz: 0\nhfov_deg: 48\nnetd_k: 0.05\nresolution: [320, 256]\n"),
               params::ConfigError);
}

}  // namespace
}  // namespace aerie::sim
