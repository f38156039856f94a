#include "aerie/estimation/estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include "aerie/core/random.hpp"

namespace e = aerie::estimation;
using aerie::Duration;
using aerie::Timestamp;
using Eigen::Vector3d;

namespace {

// A vehicle resting at p_WB, its sensors synthesised at 200/10/50/50 Hz with
// white noise (seeded), and the GPS off by `gps_error_W`. The receiver's white
// noise is `gps_noise_scale` times 0.3 m / 0.5 m / 0.05 m/s, and it reports
// `gps_reported_scale` times the model's accuracy (0: reports none).
struct StillVehicle {
  e::EstimatorParams p;
  e::Site site;
  Vector3d p_WB = Vector3d(0, 0, 0.1);
  Vector3d gps_error_W = Vector3d::Zero();
  Vector3d accel_jump_B = Vector3d::Zero();  ///< a step of the accelerometer's bias
  /// While set, the IMU repeats this output (a stuck sensor).
  std::optional<aerie::msgs::ImuSample> stuck_imu;
  /// > 0: a landmark (the pad in view) fixes the position at 20 Hz with this noise.
  double landmark_sigma_m = 0.0;
  double gps_noise_scale = 1.0, gps_reported_scale = 0.0;
  /// Vibration (a loose mount): white noise added to every IMU sample, rms.
  double vibration_mps2 = 0.0, vibration_radps = 0.0;
  aerie::Rng rng{7};
  Timestamp t;
  int k = 0;

  StillVehicle() {
    site.lat_deg = 34.2, site.lon_deg = -118.17, site.alt_m = 350;
    site.field_W_ut = Vector3d(4.9, 23.7, -40.3);
  }
  void run(e::Estimator& est, double seconds) {
    GeographicLib::LocalCartesian local(site.lat_deg, site.lon_deg, site.alt_m);
    const int steps = static_cast<int>(seconds * 200);
    for (int i = 0; i < steps; ++i) {
      t += Duration::milliseconds(5);
      ++k;
      if (k % 20 == 0) {
        aerie::msgs::GpsFix g;
        g.t = t;
        g.fix = aerie::msgs::GpsFixType::kFix3d;
        const double k_n = gps_noise_scale;
        const Vector3d a =
            p_WB + p.gps_antenna_B + gps_error_W +
            k_n * Vector3d(0.3 * rng.normal(), 0.3 * rng.normal(), 0.5 * rng.normal());
        local.Reverse(a.x(), a.y(), a.z(), g.lat_deg, g.lon_deg, g.alt_m);
        g.v_W = k_n * Vector3d(0.05 * rng.normal(), 0.05 * rng.normal(), 0.05 * rng.normal());
        const double k_r = gps_reported_scale;
        g.h_acc_m = k_r * std::hypot(p.gps_noise_h_m, p.process.gps_bias_sigma.x());
        g.v_acc_m = k_r * std::hypot(p.gps_noise_v_m, p.process.gps_bias_sigma.z());
        g.vel_acc_mps = k_r * 0.05;
        est.add_gps(g);
      }
      if (k % 4 == 0) {
        aerie::msgs::BaroSample b;
        b.t = t;
        const double h = site.alt_m + p_WB.z() + 0.15 * rng.normal();
        b.pressure_pa = 101325.0 * std::pow(1.0 - 2.25577e-5 * h, 5.25588);
        est.add_baro(b);
      }
      if (landmark_sigma_m > 0.0 && k % 10 == 5) {
        const Vector3d n(rng.normal(), rng.normal(), rng.normal());
        est.add_position(t, p_WB + landmark_sigma_m * n,
                         Eigen::Matrix3d::Identity() * landmark_sigma_m * landmark_sigma_m);
      }
      if (k % 4 == 2) {
        aerie::msgs::MagSample m;
        m.t = t;
        m.m_B_uT = site.field_W_ut + p.mag_hard_iron_ut +
                   0.3 * Vector3d(rng.normal(), rng.normal(), rng.normal());
        est.add_mag(m);
      }
      aerie::msgs::ImuSample s;
      s.t = t;
      s.w_B = 3e-4 * Vector3d(rng.normal(), rng.normal(), rng.normal());
      s.f_B = Vector3d(0, 0, p.gravity_mps2) + accel_jump_B +
              4e-3 * std::sqrt(200.0) * Vector3d(rng.normal(), rng.normal(), rng.normal());
      if (vibration_mps2 > 0.0) {  // (no draws otherwise: the other tests keep their noise)
        s.f_B += vibration_mps2 * Vector3d(rng.normal(), rng.normal(), rng.normal());
        s.w_B += vibration_radps * Vector3d(rng.normal(), rng.normal(), rng.normal());
      }
      if (stuck_imu) {
        s.w_B = stuck_imu->w_B;
        s.f_B = stuck_imu->f_B;
      }
      est.add_imu(s);
    }
  }
};

// §4.2, last paragraph: the pad seen by the camera puts the vehicle back
// where the pad is, and the GPS error that had moved the estimate is now
// known (b_G), so the biased fixes that follow do not pull it away again.
TEST(Estimator, PadRelocalisationCorrectsTheGpsDrift) {
  StillVehicle v;
  v.gps_error_W = Vector3d(1.5, -1.0, 0.0);  // the receiver's slowly wandering error
  e::Estimator est(v.p, v.site);             // no known pad: initialise at the mean fix
  v.run(est, 5.0);
  ASSERT_TRUE(est.initialised());
  v.run(est, 20.0);
  const Vector3d before = est.ekf().state().p_WB - v.p_WB;
  EXPECT_GT(before.head<2>().norm(), 1.2) << "the estimate should sit on the biased GPS";
  // The landing camera: 5 s of pad-relative fixes at 7 Hz, 3 cm noise.
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity() * 0.03 * 0.03;
  for (int i = 0; i < 35; ++i) {
    v.run(est, 1.0 / 7.0);
    est.add_position(v.t, v.p_WB, R);
  }
  const Vector3d after = est.ekf().state().p_WB - v.p_WB;
  EXPECT_LT(after.head<2>().norm(), 0.1);
  EXPECT_NEAR(est.ekf().state().b_G.x(), 1.5, 0.3);
  EXPECT_NEAR(est.ekf().state().b_G.y(), -1.0, 0.3);
  // The biased fixes go on; the estimate stays on the pad.
  v.run(est, 20.0);
  EXPECT_LT((est.ekf().state().p_WB - v.p_WB).head<2>().norm(), 0.2);
}

// An accelerometer bias that jumps far beyond what the model lets it wander:
// the estimate runs away, every fix is rejected, position and velocity, and
// after gps_reset_s the filter is reset to the receiver (as PX4's EKF2 does)
// and holds there. Without the jump nothing is reset.
TEST(Estimator, AFilterThatRejectsEveryFixIsResetToTheReceiver) {
  StillVehicle v;
  e::Estimator est(v.p, v.site);
  v.run(est, 5.0);
  ASSERT_TRUE(est.initialised());
  v.run(est, 10.0);
  EXPECT_EQ(est.health().gps_resets, 0);
  v.accel_jump_B = Vector3d(4.0, 0.0, 0.0);
  v.run(est, 30.0);
  EXPECT_GE(est.health().gps_resets, 1);
  EXPECT_LT((est.ekf().state().p_WB - v.p_WB).head<2>().norm(), 2.0);
}

// A stuck IMU repeats a sample that says the vehicle turns at 0.2 rad/s.
// Integrated, it would turn the estimate 5.7 degrees in half a second; the
// estimator replaces the repeats (from the first, once the test trips) by a
// vehicle that holds its attitude, and says the rates are not measured.
TEST(Estimator, AStuckImuIsNotIntegrated) {
  StillVehicle v;
  e::Estimator est(v.p, v.site);
  v.run(est, 5.0);
  ASSERT_TRUE(est.initialised());
  const Eigen::Quaterniond before = est.ekf().state().q_WB;
  aerie::msgs::ImuSample frozen;
  frozen.w_B = Vector3d(0.2, 0.0, 0.0);
  frozen.f_B = Vector3d(0.0, 0.0, v.p.gravity_mps2);
  v.stuck_imu = frozen;
  v.run(est, 0.5);
  EXPECT_TRUE(est.health().imu_stuck);
  EXPECT_FALSE(est.estimate().rates_measured);
  EXPECT_EQ(est.estimate().w_WB_B, Vector3d::Zero());
  const double turned_deg = est.ekf().state().q_WB.angularDistance(before) * 180.0 / M_PI;
  EXPECT_LT(turned_deg, 0.3) << "the frozen rate was integrated";
  v.stuck_imu.reset();
  v.run(est, 0.1);
  EXPECT_FALSE(est.health().imu_stuck);
  EXPECT_TRUE(est.estimate().rates_measured);
}

// What a 0.5 m/s^2 step of the accelerometer's vertical bias does to a
// vehicle at rest with the pad in view (a landmark fixing the position to
// 2 cm: the filter's height covariance is small, and so are its gates), with
// the consistency test and the landmark reset on or off.
struct AccelStepRun {
  double worst_height_error_m = 0.0;
  double bias_after_mps2 = 0.0;
  int landmark_resets = 0;
};

AccelStepRun fly_accel_step(bool consistency_test, bool landmark_reset) {
  StillVehicle v;
  v.landmark_sigma_m = 0.02;
  v.p.baro_noise_m = 0.15;  // the synthesised barometer's (as in the vehicle file)
  if (!consistency_test) v.p.accel_consistency.ratio = 1e9;
  if (!landmark_reset) v.p.landmark_reset_s = 0.0;
  e::Estimator est(v.p, v.site);
  v.run(est, 60.0);
  EXPECT_TRUE(est.initialised());
  EXPECT_FALSE(est.health().accel_inconsistent);
  v.accel_jump_B = Vector3d(0.0, 0.0, 0.5);
  AccelStepRun r;
  for (int i = 0; i < 150; ++i) {
    v.run(est, 0.1);
    r.worst_height_error_m =
        std::max(r.worst_height_error_m, std::abs(est.estimate().p_WB.z() - v.p_WB.z()));
  }
  r.bias_after_mps2 = est.ekf().state().b_a.z();
  r.landmark_resets = est.health().landmark_resets;
  return r;
}

// The barometer and the landmark agree against the filter; the consistency
// test trips, the filter opens its covariance and learns the bias within
// seconds. With the test disabled (and no landmark reset) the gates soon
// reject both, and the height runs away.
TEST(Estimator, AnAccelerometerBiasStepIsLearnedWithinSeconds) {
  const AccelStepRun with = fly_accel_step(true, false), without = fly_accel_step(false, false);
  EXPECT_LT(with.worst_height_error_m, 0.8);  // measured 0.73 m (ratio 2, 0.5 s)
  EXPECT_NEAR(with.bias_after_mps2, 0.5, 0.1);
  EXPECT_GT(without.worst_height_error_m, 10.0 * with.worst_height_error_m)
      << "the test made no difference";  // measured 40 m
}

// The same step with the consistency test off: the filter runs away from
// the pad's fixes and rejects every one. After landmark_reset_s (3 s) of
// that it resets to them; without the reset it is 40 m off in 15 s.
TEST(Estimator, ARunOfRejectedPadFixesResetsThePositionToThePad) {
  const AccelStepRun with = fly_accel_step(false, true), without = fly_accel_step(false, false);
  EXPECT_EQ(without.landmark_resets, 0);
  EXPECT_GE(with.landmark_resets, 1);
  EXPECT_LT(with.worst_height_error_m, 3.0);  // measured 2.67 m (landmark_reset_s 3 s)
  EXPECT_GT(without.worst_height_error_m, 10.0);
}

// A loose mount: 1 m/s^2 and 0.02 rad/s rms of vibration, 17 and 8 times
// the datasheet's noise. Propagating with the datasheet's density the
// filter believes its wandering estimate and rejects the pad's fixes; with
// the measured density it keeps them.
int rejected_pad_fixes_under_vibration(bool measure_vibration, uint64_t seed) {
  StillVehicle v;
  v.rng = aerie::Rng{seed};
  v.landmark_sigma_m = 0.02;
  if (!measure_vibration) v.p.vibration.ratio = 1e9;
  v.p.landmark_reset_s = 0.0;
  e::Estimator est(v.p, v.site);
  v.run(est, 10.0);
  EXPECT_TRUE(est.initialised());
  const int before = est.health().position_rejected;
  v.vibration_mps2 = 1.0;
  v.vibration_radps = 0.02;
  v.run(est, 30.0);  // 600 pad fixes
  // With the monitor the pad fixes hold the estimate; without it, those it
  // rejects let it wander (on some seeds by more than this).
  if (measure_vibration) {
    EXPECT_LT((est.estimate().p_WB - v.p_WB).norm(), 0.3) << "seed " << seed;
  }
  return est.health().position_rejected - before;
}

// Over eight seeds: one is an anecdote.
TEST(Estimator, MeasuredVibrationKeepsThePadFixes) {
  int with = 0, without = 0;
  constexpr int kSeeds = 8;
  for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
    with += rejected_pad_fixes_under_vibration(true, seed);
    without += rejected_pad_fixes_under_vibration(false, seed);
  }
  EXPECT_LT(with, 12 * kSeeds) << "of " << 600 * kSeeds;
  EXPECT_GT(without, 10 * std::max(with, 1)) << "the monitor made no difference";
  std::printf("pad fixes rejected of %d over %d seeds: %d with the measured density, %d without\n",
              600 * kSeeds, kSeeds, with, without);
}

// A receiver three times noisier than the model: when it says so (its
// accuracy figures), the filter believes it less and stays consistent; when
// it does not, the fixes it lets through show the filter overconfident, and
// the divergence test says so.
TEST(Estimator, ReceiverReportedAccuracyWidensTheGpsNoise) {
  for (const double reported : {3.0, 0.0}) {
    StillVehicle v;
    v.gps_noise_scale = 3.0;
    v.gps_reported_scale = reported;
    e::Estimator est(v.p, v.site);
    v.run(est, 5.0);
    ASSERT_TRUE(est.initialised());
    v.run(est, 30.0);
    est.check(v.t);
    const e::EstimatorHealth& h = est.health();
    if (reported > 0.0) {
      EXPECT_NEAR(h.gps_nis_mean, 3.0, 1.0) << "a consistent filter's NIS is its 3 dof";
      EXPECT_FALSE(h.diverged);
      EXPECT_TRUE(h.valid);
    } else {
      EXPECT_GT(h.gps_nis_mean, v.p.divergence_nis);
      EXPECT_TRUE(h.diverged);
    }
  }
}

// Accuracy figures within the model change nothing: the filter's own noise
// is a floor, not replaced by a receiver claiming better.
TEST(Estimator, ReportedAccuracyWithinTheModelChangesNothing) {
  StillVehicle a, b;
  b.gps_reported_scale = 0.5;
  e::Estimator ea(a.p, a.site), eb(b.p, b.site);
  a.run(ea, 20.0);
  b.run(eb, 20.0);
  EXPECT_EQ(ea.ekf().state().p_WB, eb.ekf().state().p_WB);
  EXPECT_EQ(ea.health().gps_nis_mean, eb.health().gps_nis_mean);
}

TEST(Estimator, KnownPadInitialisationMeasuresTheGpsError) {
  StillVehicle v;
  v.gps_error_W = Vector3d(0.8, 0.4, -0.6);
  v.site.home_p_WB = v.p_WB;
  e::Estimator est(v.p, v.site);
  v.run(est, 5.0);
  ASSERT_TRUE(est.initialised());
  EXPECT_LT((est.ekf().state().p_WB - v.p_WB).norm(), 0.05);
  EXPECT_LT((est.ekf().state().b_G - v.gps_error_W).head<2>().norm(), 0.25);
}

}  // namespace
