// Closed-loop tests of the state estimator (paper §4.2): the EKF is the state
// source of the flight stack and is scored against the simulator's truth.

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "aerie/geometry/rotation.hpp"
#include "aerie/runtime/fly.hpp"
#include "aerie/sim/simulator.hpp"
#include "sitl_support.hpp"

namespace {

using aerie::Timestamp;
using Eigen::Vector3d;
namespace e = aerie::estimation;
namespace r = aerie::runtime;
namespace t = aerie::testing;

// Chi-square quantile (Wilson-Hilferty; accurate to <1% for k >= 30).
double chi2_quantile(double k, double z) {
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3);
}

// The 9-dof error of position, velocity and attitude and its covariance.
struct Error9 {
  Eigen::Matrix<double, 9, 1> e;
  Eigen::Matrix<double, 9, 9> P;
};

Error9 error_of(const aerie::sim::Simulator& sim, const e::Estimator& est) {
  const e::NavState& x = est.ekf().state();
  const auto& s = sim.state();
  Error9 out;
  out.e.segment<3>(0) = s.p_WB - x.p_WB;
  out.e.segment<3>(3) = s.v_WB - x.v_WB;
  // R_true = R_est exp([dtheta]x): the filter's (body-local) attitude error.
  out.e.segment<3>(6) = aerie::geometry::quat_log(x.q_WB.conjugate() * s.q_WB);
  out.P = est.ekf().covariance().topLeftCorner<9, 9>();
  return out;
}

bool airborne(const aerie::sim::Simulator& sim) {
  return sim.state().p_WB.z() > 1.0;
}

r::FlyOptions ekf_options() {
  r::FlyOptions o;
  o.state = r::StateSourceKind::kEkf;
  return o;
}

// NEES averaged over a Monte-Carlo batch of flights, checked at every second
// in the air against the two-sided 95 % bounds of the batch mean (Bar-Shalom,
// Li & Kirubarajan, "Estimation with Applications to Tracking and
// Navigation", 2001, §5.4.2).
TEST(EstimatorSitl, ConsistentOverAMonteCarloBatch) {
  constexpr int kRuns = 12;
  const auto v = t::vehicle();
  const auto m = t::mission("survey-2min");
  std::map<long, std::pair<double, int>> by_second;  // sum of NEES, runs
  for (int run = 0; run < kRuns; ++run) {
    auto o = ekf_options();
    long last = -1;
    o.observe = [&](Timestamp now, const aerie::sim::Simulator& sim, const e::Estimator* est) {
      const long sec = static_cast<long>(now.seconds());
      if (!est || !est->initialised() || !airborne(sim) || sec == last) return;
      last = sec;
      const Error9 err = error_of(sim, *est);
      const double nees = err.e.dot(err.P.ldlt().solve(err.e));
      auto& [sum, n] = by_second[sec];
      sum += nees;
      ++n;
    };
    const auto rep = r::fly(v,
                            t::scenario({"seed=" + std::to_string(100 + run), "wind.mean_kmh=15",
                                         "wind.turbulence=1"}),
                            m, o);
    ASSERT_TRUE(rep.ok());
    ASSERT_TRUE(rep->landed) << rep->failure;
  }
  const double lo = chi2_quantile(9.0 * kRuns, -1.96) / kRuns;
  const double hi = chi2_quantile(9.0 * kRuns, 1.96) / kRuns;
  int inside = 0, total = 0;
  double mean = 0.0;
  for (const auto& [sec, sn] : by_second) {
    if (sn.second < kRuns) continue;  // seconds not in the air in every run
    const double anees = sn.first / sn.second;
    mean += anees;
    inside += (anees >= lo && anees <= hi) ? 1 : 0;
    ++total;
  }
  ASSERT_GT(total, 60);
  mean /= total;
  std::printf("ANEES (9 dof) mean %.2f over %d s; 95%% bounds [%.2f, %.2f]; %d%% of seconds inside\n",
              mean, total, lo, hi, 100 * inside / total);
  EXPECT_GE(mean, lo);
  EXPECT_LE(mean, hi);
  EXPECT_GE(static_cast<double>(inside) / total, 0.85);
}

TEST(EstimatorSitl, ImuBiasesConvergeWithinThreeSigma) {
  const auto v = t::vehicle();
  for (int seed : {11, 12, 13}) {
    auto o = ekf_options();
    Vector3d bg_err, ba_err, bg_sig, ba_sig;
    o.observe = [&](Timestamp, const aerie::sim::Simulator& sim, const e::Estimator* est) {
      if (!est || !est->initialised() || !airborne(sim)) return;  // the last airborne sample
      const auto& x = est->ekf().state();
      const auto& P = est->ekf().covariance();
      bg_err = x.b_w - sim.imu().gyro_bias();
      ba_err = x.b_a - sim.imu().accel_bias();
      bg_sig = P.diagonal().segment<3>(e::idx::kBg).cwiseSqrt();
      ba_sig = P.diagonal().segment<3>(e::idx::kBa).cwiseSqrt();
    };
    const auto rep = r::fly(v, t::scenario({"seed=" + std::to_string(seed), "wind.mean_kmh=15"}),
                            t::mission("survey-2min"), o);
    ASSERT_TRUE(rep.ok());
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(std::abs(bg_err[i]), 3.0 * bg_sig[i]) << "seed " << seed << " gyro axis " << i;
      EXPECT_LE(std::abs(ba_err[i]), 3.0 * ba_sig[i]) << "seed " << seed << " accel axis " << i;
    }
    // Converged, not just uncertain: the gyro bias to a tenth of its turn-on spread.
    EXPECT_LT(bg_err.norm(), 0.1 * v.estimator.init_gyro_bias_sigma * std::sqrt(3.0));
  }
}

// Position error and estimate steps (the change of the estimate's error
// between control ticks) around a fault window.
struct FaultTrace {
  std::vector<double> t_s, error_m, step_m;
  std::vector<e::EstimatorHealth> health;
};

FaultTrace fly_with_fault(const std::string& fault, bool survivable = true, int seed = 21) {
  FaultTrace tr;
  auto o = ekf_options();
  std::optional<Vector3d> prev_err;
  o.observe = [&](Timestamp now, const aerie::sim::Simulator& sim, const e::Estimator* est) {
    if (!est || !est->initialised()) return;
    // The output estimate, what the controllers fly on.
    const Vector3d err = est->estimate().p_WB - sim.state().p_WB;
    tr.t_s.push_back(now.seconds());
    tr.error_m.push_back(err.norm());
    tr.step_m.push_back(prev_err ? (err - *prev_err).norm() : 0.0);
    tr.health.push_back(est->health());
    prev_err = err;
  };
  const auto rep = r::fly(t::vehicle(),
                          t::scenario({"seed=" + std::to_string(seed), "faults=[" + fault + "]"}),
                          t::mission("survey-2min"), o);
  EXPECT_TRUE(rep.ok());
  if (rep.ok() && survivable) {
    EXPECT_FALSE(rep->crashed) << rep->crash_reason;
  }
  return tr;
}

TEST(EstimatorSitl, GpsOutageGrowsSmoothlyAndRecoversWithoutAJump) {
  const auto tr = fly_with_fault("{type: gps_outage, at_s: 60, duration_s: 10}");
  double max_step_outage = 0, max_step_after = 0, err_start = 0, err_end = 0;
  for (size_t i = 0; i < tr.t_s.size(); ++i) {
    const double ts = tr.t_s[i];
    if (ts >= 60.0 && ts < 70.0) max_step_outage = std::max(max_step_outage, tr.step_m[i]);
    if (ts >= 70.0 && ts < 75.0) max_step_after = std::max(max_step_after, tr.step_m[i]);
    if (ts < 60.0) err_start = tr.error_m[i];
    if (ts < 70.0) err_end = tr.error_m[i];
  }
  std::printf("outage: error %.2f m at its start, %.2f m at its end; largest step %.3f m in it, "
              "%.3f m in the 5 s after\n",
              err_start, err_end, max_step_outage, max_step_after);
  EXPECT_LT(max_step_outage, 0.05);  // dead reckoning: no steps at all
  EXPECT_LT(max_step_after, 0.5);
  EXPECT_LT(err_end, 3.0);
}

TEST(EstimatorSitl, FiveMetreGpsGlitchIsRejectedByTheGate) {
  const auto tr =
      fly_with_fault("{type: gps_glitch, at_s: 60, duration_s: 10, offset_m: [5, 0, 0]}");
  int rejected_before = 0, rejected_after = 0;
  double max_err = 0;
  for (size_t i = 0; i < tr.t_s.size(); ++i) {
    if (tr.t_s[i] < 60.0) rejected_before = tr.health[i].gps_rejected;
    if (tr.t_s[i] < 71.0) rejected_after = tr.health[i].gps_rejected;
    if (tr.t_s[i] >= 60.0 && tr.t_s[i] < 75.0) max_err = std::max(max_err, tr.error_m[i]);
  }
  std::printf("glitch: %d fixes rejected during it; largest estimate error %.2f m\n",
              rejected_after - rejected_before, max_err);
  // The GPS runs at 10 Hz: (nearly) every glitched fix is rejected, and the
  // flight goes on (the vehicle does not land early on a glitch).
  EXPECT_GE(rejected_after - rejected_before, 95);
  EXPECT_LT(max_err, 1.5);
}

// The first time a health flag was raised, relative to the fault [s]; -1 never.
double first_flag(const FaultTrace& tr, double fault_at_s, bool e::EstimatorHealth::*flag) {
  for (size_t i = 0; i < tr.t_s.size(); ++i) {
    if (tr.health[i].*flag) return tr.t_s[i] - fault_at_s;
  }
  return -1.0;
}

TEST(EstimatorSitl, HealthFlagsFireOnStuckImuMagDisturbanceAndLostGps) {
  const double lost_s = t::vehicle().estimator.gps_lost_s;
  {
    const auto tr = fly_with_fault("{type: gps_outage, at_s: 60, duration_s: 10}");
    // Lost counts from the last fix, up to one GPS period before the outage.
    const double at = first_flag(tr, 60.0, &e::EstimatorHealth::gps_lost);
    EXPECT_GE(at, lost_s - 0.11);
    EXPECT_LT(at, lost_s + 0.1);
    EXPECT_GT(first_flag(tr, 60.0, &e::EstimatorHealth::gps_timeout), 0.0);
  }
  {
    const auto tr =
        fly_with_fault("{type: gps_glitch, at_s: 60, duration_s: 10, offset_m: [5, 0, 0]}");
    const double at = first_flag(tr, 60.0, &e::EstimatorHealth::gps_inconsistent);
    EXPECT_GT(at, 0.9);
    EXPECT_LT(at, 1.2);
  }
  {
    const auto tr = fly_with_fault(
        "{type: mag_disturbance, at_s: 40, duration_s: 5, field_ut: [30, 0, 0]}");
    const double at = first_flag(tr, 40.0, &e::EstimatorHealth::mag_disturbed);
    EXPECT_GE(at, 0.0);
    EXPECT_LT(at, 0.2);
  }
  {
    // Not survivable with a single IMU (the body-rate loop flies blind), but
    // the estimator must say so at once.
    const auto tr =
        fly_with_fault("{type: sensor_stuck, at_s: 40, duration_s: 2, sensor: imu}", false);
    const double at = first_flag(tr, 40.0, &e::EstimatorHealth::imu_stuck);
    EXPECT_GE(at, 0.0);
    EXPECT_LT(at, 0.5);
  }
}

// `aerie fly` with the EKF in 30 km/h wind (issue targets).
TEST(EstimatorSitl, RtkClassGpsTracksUnderThirtyCentimetres) {
  const auto rep = r::fly(t::vehicle(),
                          t::scenario({"seed=5", "wind.mean_kmh=30", "wind.turbulence=1",
                                       "gps.noise_scale=0.1"}),
                          t::mission("survey-2min"), ekf_options());
  ASSERT_TRUE(rep.ok());
  std::printf("RTK-class GPS: tracking %.3f m RMS, estimate %.3f m RMS\n", rep->tracking_rms_m,
              rep->estimate_rms_m);
  EXPECT_TRUE(rep->landed) << rep->failure;
  EXPECT_LT(rep->tracking_rms_m, 0.30);
}

// A noise-free simulated IMU repeats its output exactly at rest; the
// stuck-IMU test must not ground the vehicle for it (it did: "not landed
// after 3600 s", the estimate never valid).
TEST(EstimatorSitl, FliesOnANoiseFreeSimulatedImu) {
  const auto rep = r::fly(t::vehicle(), t::scenario({"seed=2", "imu.noise_scale=0"}),
                          t::mission("survey-2min"), ekf_options());
  ASSERT_TRUE(rep.ok());
  EXPECT_TRUE(rep->landed) << rep->failure;
  EXPECT_FALSE(rep->crashed);
  EXPECT_LT(rep->estimate_rms_m, rep->gps_rms_m);
}

TEST(EstimatorSitl, DefaultGpsEstimateNeverWorseThanTheRawGps) {
  for (int seed : {1, 2, 3}) {
    const auto rep = r::fly(t::vehicle(),
                            t::scenario({"seed=" + std::to_string(seed), "wind.mean_kmh=30",
                                         "wind.turbulence=1"}),
                            t::mission("survey-2min"), ekf_options());
    ASSERT_TRUE(rep.ok());
    std::printf("seed %d: estimate %.3f m RMS vs raw GPS %.3f m; velocity %.3f m/s RMS\n", seed,
                rep->estimate_rms_m, rep->gps_rms_m, rep->estimate_vel_rms_mps);
    EXPECT_FALSE(rep->crashed) << rep->crash_reason;
    EXPECT_TRUE(rep->landed) << rep->failure;
    EXPECT_LE(rep->estimate_rms_m, rep->gps_rms_m);
    EXPECT_LT(rep->estimate_vel_rms_mps, 0.15);
  }
}

}  // namespace
