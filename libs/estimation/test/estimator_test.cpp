#include "aerie/estimation/estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "aerie/core/random.hpp"

namespace e = aerie::estimation;
using aerie::Duration;
using aerie::Timestamp;
using Eigen::Vector3d;

namespace {

// A vehicle resting at p_WB, its sensors synthesised at 200/10/50/50 Hz with
// white noise (seeded), and the GPS off by `gps_error_W`.
struct StillVehicle {
  e::EstimatorParams p;
  e::Site site;
  Vector3d p_WB = Vector3d(0, 0, 0.1);
  Vector3d gps_error_W = Vector3d::Zero();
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
        const Vector3d a = p_WB + p.gps_antenna_B + gps_error_W +
                           Vector3d(0.3 * rng.normal(), 0.3 * rng.normal(), 0.5 * rng.normal());
        local.Reverse(a.x(), a.y(), a.z(), g.lat_deg, g.lon_deg, g.alt_m);
        g.v_W = Vector3d(0.05 * rng.normal(), 0.05 * rng.normal(), 0.05 * rng.normal());
        est.add_gps(g);
      }
      if (k % 4 == 0) {
        aerie::msgs::BaroSample b;
        b.t = t;
        const double h = site.alt_m + p_WB.z() + 0.15 * rng.normal();
        b.pressure_pa = 101325.0 * std::pow(1.0 - 2.25577e-5 * h, 5.25588);
        est.add_baro(b);
      }
      if (k % 4 == 2) {
        aerie::msgs::MagSample m;
        m.t = t;
        m.m_B_uT = site.field_W_ut + p.mag_hard_iron_ut + 0.3 * Vector3d(rng.normal(), rng.normal(), rng.normal());
        est.add_mag(m);
      }
      aerie::msgs::ImuSample s;
      s.t = t;
      s.w_B = 3e-4 * Vector3d(rng.normal(), rng.normal(), rng.normal());
      s.f_B = Vector3d(0, 0, p.gravity_mps2) + 4e-3 * std::sqrt(200.0) * Vector3d(rng.normal(), rng.normal(), rng.normal());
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
  e::Estimator est(v.p, v.site);              // no known pad: initialise at the mean fix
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
