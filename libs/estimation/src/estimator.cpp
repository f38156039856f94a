#include "aerie/estimation/estimator.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>

#include "aerie/geometry/rotation.hpp"
#include "aerie/geometry/vector_params.hpp"

namespace aerie::estimation {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using params::Bounds;

namespace {

// ISA barometric height of a pressure [m] (the same standard the simulator uses).
double isa_height(double pressure_pa) {
  return (1.0 - std::pow(pressure_pa / 101325.0, 1.0 / 5.25588)) / 2.25577e-5;
}

}  // namespace

EstimatorParams EstimatorParams::read(const params::Reader& root, double gravity_mps2) {
  EstimatorParams p;
  p.gravity_mps2 = gravity_mps2;
  // Process noise from the IMU's own data-sheet densities.
  const params::Reader sensors = root.section("sensors");
  const params::Reader imu = sensors.section("imu");
  p.process.gyro_noise = imu.number("gyro_noise_density", Bounds::non_negative());
  p.process.gyro_bias_walk = imu.number("gyro_bias_random_walk", Bounds::non_negative());
  p.process.accel_noise = imu.number("accel_noise_density", Bounds::non_negative());
  p.process.accel_bias_walk = imu.number("accel_bias_random_walk", Bounds::non_negative());
  p.init_gyro_bias_sigma = imu.number("gyro_turn_on_bias", Bounds::non_negative());
  p.init_accel_bias_sigma = imu.number("accel_turn_on_bias", Bounds::non_negative());
  p.gps_antenna_B = geometry::read_vector3(sensors.section("gps"), "antenna_offset_m");

  const params::Reader e = root.section("estimator");
  {
    const params::Reader g = e.section("gps");
    p.gps_noise_h_m = g.number("noise_h_m", Bounds::positive());
    p.gps_noise_v_m = g.number("noise_v_m", Bounds::positive());
    p.process.gps_bias_sigma = Eigen::Vector3d(g.number("drift_h_m", Bounds::non_negative()),
                                               g.number("drift_h_m", Bounds::non_negative()),
                                               g.number("drift_v_m", Bounds::non_negative()));
    p.process.gps_bias_tau_s = g.number("drift_time_constant_s", Bounds::positive());
    p.gps_velocity_noise_mps = g.number("velocity_noise_h_mps", Bounds::positive());
    p.gps_velocity_noise_v_mps = g.number("velocity_noise_v_mps", Bounds::positive());
    g.finish();
  }
  {
    const params::Reader b = e.section("baro");
    p.baro_noise_m = b.number("noise_m", Bounds::positive());
    p.process.baro_bias_walk = b.number("bias_walk_m_per_sqrt_s", Bounds::non_negative());
    b.finish();
  }
  {
    const params::Reader m = e.section("mag");
    p.mag_noise = m.number("noise", Bounds::positive());
    p.mag_hard_iron_ut = geometry::read_vector3(m, "hard_iron_ut");
    p.mag_disturbance_ratio = m.number("disturbance_ratio", Bounds::positive());
    m.finish();
  }
  {
    const params::Reader g = e.section("gates");
    p.gate_3dof = g.number("chi2_3dof", Bounds::positive());
    p.gate_2dof = g.number("chi2_2dof", Bounds::positive());
    p.gate_1dof = g.number("chi2_1dof", Bounds::positive());
    g.finish();
  }
  {
    const params::Reader i = e.section("init");
    p.still_s = i.number("still_s", Bounds::closed(0.1, 60));
    p.still.noise_margin = i.number("still_noise_margin", Bounds::closed(1, 100));
    p.still.gyro_motion_rms_radps = i.number("still_gyro_motion_rms_radps", Bounds::closed(0, 1));
    p.still.accel_motion_rms_mps2 = i.number("still_accel_motion_rms_mps2", Bounds::closed(0, 10));
    p.still.gravity_sigmas = i.number("still_gravity_sigmas", Bounds::closed(1, 100));
    p.still.false_alarm = i.number("still_false_alarm", Bounds::open_closed(0, 0.01));
    p.init_attitude_sigma_rad =
        geometry::deg_to_rad(i.number("attitude_sigma_deg", Bounds::positive()));
    p.init_yaw_sigma_rad = geometry::deg_to_rad(i.number("yaw_sigma_deg", Bounds::positive()));
    i.finish();
  }
  {
    const params::Reader h = e.section("health");
    p.imu_timeout_s = h.number("imu_timeout_s", Bounds::positive());
    p.gps_timeout_s = h.number("gps_timeout_s", Bounds::positive());
    p.gps_lost_s = h.number("gps_lost_s", Bounds::positive());
    p.baro_timeout_s = h.number("baro_timeout_s", Bounds::positive());
    p.mag_timeout_s = h.number("mag_timeout_s", Bounds::positive());
    p.max_position_sigma_m = h.number("max_position_sigma_m", Bounds::positive());
    p.stuck_samples = static_cast<int>(h.integer("stuck_imu_samples", Bounds::closed(0, 10000)));
    p.divergence_nis = h.number("divergence_nis", Bounds::positive());
    p.gps_reset_s = h.number("gps_reset_s", Bounds::closed(0, 600));
    p.landmark_reset_s = h.number("landmark_reset_s", Bounds::closed(0, 600));
    h.finish();
  }
  {
    const params::Reader a = e.section("accel_consistency");
    AccelConsistencyParams& c = p.accel_consistency;
    c.ratio = a.number("ratio", Bounds::positive());
    c.time_s = a.number("time_s", Bounds::positive());
    c.probation_s = a.number("probation_s", Bounds::non_negative());
    c.accel_noise = a.number("accel_noise_mps2_per_sqrt_hz", Bounds::positive());
    c.accel_bias_walk = a.number("accel_bias_walk_mps3_per_sqrt_hz", Bounds::positive());
    c.bias_step_mps2 = a.number("bias_step_mps2", Bounds::positive());
    a.finish();
  }
  {
    const params::Reader v = e.section("vibration");
    p.vibration.time_s = v.number("time_s", Bounds::closed(0.01, 60));
    p.vibration.ratio = v.number("ratio", Bounds::closed(1, 1000));
    p.vibration.clip = v.number("clip", Bounds::closed(1, 1000));
    v.finish();
  }
  p.history_s = e.number("history_s", Bounds::closed(0.01, 5));
  p.output_smoothing_s = e.number("output_smoothing_s", Bounds::closed(0.0, 10.0));
  e.finish();
  return p;
}

Estimator::Estimator(const EstimatorParams& params, const Site& site)
    : p_(params),
      site_(site),
      local_(site.lat_deg, site.lon_deg, site.alt_m),
      ekf_(params.gravity_mps2, params.process),
      accel_check_(params.accel_consistency),
      vibration_(params.vibration),
      known_p_WB_(site.home_p_WB) {}

void Estimator::request_reinit(std::optional<Vector3d> known_p_WB) {
  known_p_WB_ = known_p_WB;
  initialised_ = false;
  history_.clear();
  still_.clear();
  still_gps_.clear();
  health_ = EstimatorHealth{};
  accel_check_.reset();
}

Vector3d Estimator::to_local(const msgs::GpsFix& fix) const {
  Vector3d p;
  local_.Forward(fix.lat_deg, fix.lon_deg, fix.alt_m, p.x(), p.y(), p.z());
  return p;
}

double Estimator::baro_height(const msgs::BaroSample& s) const {
  return isa_height(s.pressure_pa) - site_.alt_m;
}

void Estimator::try_initialise() {
  const double span = (still_.back().t - still_.front().t).seconds();
  if (span < p_.still_s || !last_mag_ || still_gps_.empty() || !last_baro_) return;
  // Still: the rate is only bias and the specific force is gravity.
  StillnessParams sp = p_.still;
  sp.gyro_noise_density = p_.process.gyro_noise;
  sp.accel_noise_density = p_.process.accel_noise;
  sp.accel_bias_sigma = p_.init_accel_bias_sigma;
  sp.gravity_mps2 = p_.gravity_mps2;
  last_still_ = test_stillness(still_, sp);
  if (!last_still_.still()) {
    still_.erase(still_.begin(), still_.begin() + static_cast<long>(still_.size() / 2));
    still_gps_.clear();
    return;
  }
  const Vector3d w = last_still_.mean_w_B, f = last_still_.mean_f_B;
  // Roll and pitch: the rotation taking the measured up into z_W.
  const Eigen::Quaterniond q_tilt =
      Eigen::Quaterniond::FromTwoVectors(f.normalized(), Vector3d::UnitZ());
  // Yaw: the level-frame field direction against the site's field.
  const Vector3d m_level = q_tilt * (last_mag_->m_B_uT - p_.mag_hard_iron_ut);
  const double yaw =
      std::atan2(site_.field_W_ut.y(), site_.field_W_ut.x()) - std::atan2(m_level.y(), m_level.x());
  NavState x;
  x.t = still_.back().t;
  x.q_WB = (geometry::quat_from_yaw(yaw) * q_tilt).normalized();
  x.b_w = w;
  x.p_BG = p_.gps_antenna_B;
  x.m_W = site_.field_W_ut.normalized();
  // Position: the mean of the fixes of the still period (their white noise
  // averages out; what remains is the receiver's slowly wandering error).
  Vector3d gps_mean = Vector3d::Zero();
  for (const auto& g : still_gps_) gps_mean += g;
  gps_mean /= static_cast<double>(still_gps_.size());
  const double n_fix = static_cast<double>(still_gps_.size());
  if (known_p_WB_) {
    x.p_WB = *known_p_WB_;
    x.b_G = gps_mean - (x.p_WB + x.q_WB * x.p_BG);  // what the receiver is off by now
  } else {
    x.p_WB = gps_mean - x.q_WB * x.p_BG;
  }
  x.b_p = baro_height(*last_baro_) - x.p_WB.z();
  Covariance P = Covariance::Zero();
  const double sh = std::hypot(p_.gps_noise_h_m, p_.process.gps_bias_sigma.x());
  const double sv = std::hypot(p_.gps_noise_v_m, p_.process.gps_bias_sigma.z());
  if (known_p_WB_) {
    P.block<3, 3>(idx::kP, idx::kP) = Matrix3d::Identity() * 0.02 * 0.02;  // on the surveyed pad
  } else {
    P.block<3, 3>(idx::kP, idx::kP) = Eigen::Vector3d(sh * sh, sh * sh, sv * sv).asDiagonal();
  }
  P.block<3, 3>(idx::kV, idx::kV) = Matrix3d::Identity() * 0.01;
  const double a2 = p_.init_attitude_sigma_rad * p_.init_attitude_sigma_rad;
  P.block<3, 3>(idx::kTheta, idx::kTheta) =
      Eigen::Vector3d(a2, a2, p_.init_yaw_sigma_rad * p_.init_yaw_sigma_rad).asDiagonal();
  // The still period measured the gyro bias to about its noise over the period.
  const double bg = p_.process.gyro_noise / std::sqrt(span) + 1e-4;
  P.block<3, 3>(idx::kBg, idx::kBg) = Matrix3d::Identity() * bg * bg;
  P.block<3, 3>(idx::kBa, idx::kBa) =
      Matrix3d::Identity() * p_.init_accel_bias_sigma * p_.init_accel_bias_sigma;
  P.block<3, 3>(idx::kPbg, idx::kPbg) = Matrix3d::Identity() * 1e-4;          // surveyed lever arm
  P.block<3, 3>(idx::kThetaBm, idx::kThetaBm) = Matrix3d::Identity() * 1e-4;  // calibrated
  P.block<3, 3>(idx::kMw, idx::kMw) = Matrix3d::Identity() * 1e-3;
  P(idx::kBp, idx::kBp) = 0.5 * 0.5;
  P.block<3, 3>(idx::kPbp, idx::kPbp) = Matrix3d::Identity() * 1e-4;
  if (known_p_WB_) {
    // The receiver's error was just measured, to its white noise over the fixes.
    const Vector3d white(p_.gps_noise_h_m, p_.gps_noise_h_m, p_.gps_noise_v_m);
    P.block<3, 3>(idx::kBgps, idx::kBgps) = (white.cwiseAbs2() / n_fix).asDiagonal();
  } else {
    P.block<3, 3>(idx::kBgps, idx::kBgps) = p_.process.gps_bias_sigma.cwiseAbs2().asDiagonal();
  }
  ekf_.reset(x, P);
  history_.clear();
  output_offset_p_.setZero();
  output_offset_v_.setZero();
  last_gps_accepted_t_ = last_gps_velocity_accepted_t_ = x.t;
  initialised_ = true;
  accel_check_.reset();
  still_.clear();
  still_gps_.clear();
}

void Estimator::add_imu(const msgs::ImuSample& s) {
  // A stuck sensor repeats its output exactly: noise makes that impossible.
  if (last_imu_ && s.w_B == last_imu_->w_B && s.f_B == last_imu_->f_B) {
    ++identical_imu_;
  } else {
    identical_imu_ = 0;
  }
  last_imu_ = s;
  const Timestamp prev = last_imu_t_;
  last_imu_t_ = s.t;
  if (!initialised_) {
    still_.push_back(s);
    try_initialise();
    update_health(s.t);
    return;
  }
  const double dt = (s.t - prev).seconds();
  if (dt > 0.0 && dt <= 0.5) vibration_.add(s.f_B, s.w_B, dt);
  if (dt <= 0.0 || dt > 0.5) {  // out of order or a long gap: keep the state, skip
    update_health(s.t);
    return;
  }
  choose_process_noise(s.t);
  const bool stuck = imu_stuck();
  if (stuck && identical_imu_ == p_.stuck_samples) assume_hold_since_stuck();
  // A stuck IMU measures nothing: the filter assumes the vehicle holds its
  // attitude and velocity (what the controllers command while the rates are
  // not measured) rather than integrate a frozen sample.
  const HeldInput held = stuck ? held_input(ekf_.state()) : HeldInput{};
  const Vector3d w = stuck ? held.w_B : s.w_B;
  const Vector3d f = stuck ? held.f_B : s.f_B;
  ekf_.propagate(w, f, dt);
  if (p_.output_smoothing_s > 0.0) {
    const double decay = std::exp(-dt / p_.output_smoothing_s);
    output_offset_p_ *= decay;
    output_offset_v_ *= decay;
  }
  history_.push_back({ekf_.state(), ekf_.covariance(), w, f, dt, {}});
  while (!history_.empty() && (s.t - history_.front().x.t).seconds() > p_.history_s)
    history_.pop_front();
  update_health(s.t);
}

UpdateResult Estimator::fuse_at(Timestamp t, Update update) {
  // The output absorbs the correction's step and lets it in over the
  // smoothing time (PX4's EKF2 does the same with its output predictor):
  // the controllers see no jump when, say, the GPS returns after an outage.
  const Vector3d p0 = ekf_.state().p_WB, v0 = ekf_.state().v_WB;
  const UpdateResult r = refilter(t, std::move(update));
  if (p_.output_smoothing_s > 0.0) {
    output_offset_p_ -= ekf_.state().p_WB - p0;
    output_offset_v_ -= ekf_.state().v_WB - v0;
  }
  return r;
}

UpdateResult Estimator::refilter(Timestamp t, Update update) {
  // The step the measurement belongs to: the last predicted state at or before t.
  size_t k = history_.size();
  while (k > 0 && history_[k - 1].x.t > t) --k;
  if (k == 0) return update(ekf_);  // older than the history: the current state is all there is
  Snapshot& at = history_[k - 1];
  const auto pos = std::upper_bound(at.fused.begin(), at.fused.end(), t,
                                    [](Timestamp a, const Fused& f) { return a < f.t; });
  const bool latest = k == history_.size() && pos == at.fused.end();
  const auto slot = static_cast<size_t>(pos - at.fused.begin());
  at.fused.insert(pos, {t, update});
  if (latest) return update(ekf_);  // in order: no need to run the filter again
  UpdateResult first;
  replay_from(k - 1, [&](size_t i, size_t j, const UpdateResult& r) {
    if (i == k - 1 && j == slot) first = r;
  });
  return first;
}

void Estimator::replay_from(
    size_t k, const std::function<void(size_t, size_t, const UpdateResult&)>& on_update) {
  // Run the filter again from step k: its prediction, its measurements, then
  // each later step's propagation and measurements.
  ekf_.reset(history_[k].x, history_[k].P);
  for (size_t i = k; i < history_.size(); ++i) {
    Snapshot& h = history_[i];
    if (i > k) {
      ekf_.propagate(h.w, h.f, h.dt);
      h.x = ekf_.state();
      h.P = ekf_.covariance();
    }
    for (size_t j = 0; j < h.fused.size(); ++j) {
      const UpdateResult r = h.fused[j].apply(ekf_);
      if (on_update) on_update(i, j, r);
    }
  }
}

bool Estimator::imu_stuck() const {
  return p_.stuck_samples > 0 && identical_imu_ >= p_.stuck_samples;
}

Estimator::HeldInput Estimator::held_input(const NavState& x) const {
  // The gyro bias alone (no rotation), and the specific force of an
  // unaccelerated body (gravity's reaction, in B) plus the accelerometer bias.
  return {x.b_w, x.b_a + x.q_WB.conjugate() * Vector3d(0.0, 0.0, p_.gravity_mps2)};
}

void Estimator::choose_process_noise(Timestamp t) {
  const bool inflate = accel_check_.inconsistent(t);
  if (inflate && !inflated_) open_for_bias_step();
  inflated_ = inflate;
  ProcessNoise q = p_.process;
  // Vibration is noise the datasheet's density leaves out: the measured
  // density, when far above it, is what the samples carry.
  q.accel_noise = vibration_.choose(q.accel_noise, vibration_.accel_density());
  q.gyro_noise = vibration_.choose(q.gyro_noise, vibration_.gyro_density());
  if (inflate) {
    const AccelConsistencyParams& c = p_.accel_consistency;
    q.accel_noise = std::max(q.accel_noise, c.accel_noise);
    q.accel_bias_walk = std::max(q.accel_bias_walk, c.accel_bias_walk);
  }
  ekf_.set_process_noise(q);
}

void Estimator::open_for_bias_step() {
  // The bias stepped up to about two time constants ago (the low-pass's
  // delay): what a step of bias_step_mps2 has done since, to the velocity
  // and the position, is added to their variances, and the bias's is
  // opened to the step. The next measurements then lead at once. The
  // history's older covariances would undo this: it starts afresh.
  const AccelConsistencyParams& c = p_.accel_consistency;
  const double lag = 2.0 * c.time_s;
  const double dv = c.bias_step_mps2 * lag, dp = 0.5 * c.bias_step_mps2 * lag * lag;
  Covariance P = ekf_.covariance();
  for (int i = 0; i < 3; ++i) {
    P(idx::kV + i, idx::kV + i) += dv * dv;
    P(idx::kP + i, idx::kP + i) += dp * dp;
    P(idx::kBa + i, idx::kBa + i) =
        std::max(P(idx::kBa + i, idx::kBa + i), c.bias_step_mps2 * c.bias_step_mps2);
    // A shock that stepped the accelerometer's bias may have stepped the
    // gyro's too (they share the package): its variance is opened to the
    // turn-on prior, so the fixes that follow learn it rather than read
    // its tilt as a horizontal accelerometer bias. (Not the tilt's: on the
    // real f450 log that made the vertical velocity stop following the
    // IMU; docs/estimation.md.)
    P(idx::kBg + i, idx::kBg + i) =
        std::max(P(idx::kBg + i, idx::kBg + i), p_.init_gyro_bias_sigma * p_.init_gyro_bias_sigma);
  }
  ekf_.reset(ekf_.state(), P);
  history_.clear();
}

void Estimator::assume_hold_since_stuck() {
  // The test sees a stuck IMU only after stuck_samples repeats; the repeats
  // before it went into the filter as measurements. Those steps are run
  // again with the hold assumption, from the last sample that differed.
  const size_t repeats = static_cast<size_t>(identical_imu_ - 1);  // this sample is not in yet
  if (history_.size() < 2) return;
  const size_t k = history_.size() > repeats ? history_.size() - 1 - repeats : 0;
  const HeldInput held = held_input(history_[k].x);
  for (size_t i = k + 1; i < history_.size(); ++i) {
    history_[i].w = held.w_B;
    history_[i].f = held.f_B;
  }
  replay_from(k, nullptr);
}

void Estimator::add_gps(const msgs::GpsFix& s) {
  if (s.fix != msgs::GpsFixType::kFix3d) return;  // no fix: nothing to fuse (timeouts run on)
  last_gps_ = s;
  last_gps_t_ = s.t;
  if (!initialised_) {
    still_gps_.push_back(to_local(s));
    if (still_gps_.size() > 100) still_gps_.erase(still_gps_.begin());
    return;
  }
  const Vector3d p = to_local(s);
  // The receiver's own accuracy figures, as PX4's EKF2 uses them: where it
  // reports a larger error than the model's total (white and wandering part),
  // the white noise is taken larger by the same ratio -- a receiver in poor
  // sky view is then believed less instead of making the filter look diverged.
  // Reports within the model (or none, 0) leave the model as it is.
  const auto ratio = [](double reported, double model) {
    return model > 0.0 && reported > model ? reported / model : 1.0;
  };
  const double k_h = ratio(s.h_acc_m, std::hypot(p_.gps_noise_h_m, p_.process.gps_bias_sigma.x()));
  const double k_v = ratio(s.v_acc_m, std::hypot(p_.gps_noise_v_m, p_.process.gps_bias_sigma.z()));
  const double k_vel = ratio(s.vel_acc_mps, p_.gps_velocity_noise_mps);
  const double sh = k_h * p_.gps_noise_h_m, sv = k_v * p_.gps_noise_v_m;
  const Matrix3d Rp = Eigen::Vector3d(sh * sh, sh * sh, sv * sv).asDiagonal();
  const Vector3d w_B = last_imu_ ? Vector3d(last_imu_->w_B - ekf_.state().b_w) : Vector3d::Zero();
  const Matrix3d Rv = (k_vel * Eigen::Vector3d(p_.gps_velocity_noise_mps, p_.gps_velocity_noise_mps,
                                               p_.gps_velocity_noise_v_mps))
                          .cwiseAbs2()
                          .asDiagonal();
  // Position, then velocity -- horizontal and vertical apart: a receiver's
  // vertical velocity glitches on its own (a climb rate the barometer does
  // not see) and must not take the horizontal aiding with it. One fusion
  // (one re-run of the filter from the fix's time) for all three.
  auto vel_ok = std::make_shared<bool>(false), vel_h_ok = std::make_shared<bool>(false);
  const UpdateResult pos =
      fuse_at(s.t, [p, Rp, v = s.v_W, Rv, w_B, g3 = p_.gate_3dof, g2 = p_.gate_2dof,
                    g1 = p_.gate_1dof, vel_ok, vel_h_ok](Ekf& f) {
        const UpdateResult r = f.update_gps_position(p, Rp, g3);
        const bool h = f.update_gps_velocity(v, Rv, w_B, g2, VelocityAxes::kHorizontal).accepted;
        const bool z = f.update_gps_velocity(v, Rv, w_B, g1, VelocityAxes::kVertical).accepted;
        *vel_ok = h && z;
        *vel_h_ok = h;
        return r;
      });
  if (*vel_h_ok) last_gps_velocity_accepted_t_ = s.t;
  accel_check_.add(HeightSource::kGps, s.t, pos.position_ratio_W.z());
  // Position and velocity both rejected for gps_reset_s: the filter has gone
  // wrong, not the receiver. (A position glitch -- multipath, a jump of the
  // solution -- leaves the Doppler velocity consistent, and is rejected.)
  const auto rejected_for = [&](Timestamp since) { return (s.t - since).seconds(); };
  if (!pos.accepted && p_.gps_reset_s > 0.0 &&
      rejected_for(last_gps_accepted_t_) > p_.gps_reset_s &&
      rejected_for(last_gps_velocity_accepted_t_) > p_.gps_reset_s) {
    reset_to_gps(s.t, p);
    return;
  }
  if (pos.accepted) {
    last_gps_accepted_t_ = s.t;
    // Divergence shows in the fixes the gate lets through: a consistent
    // filter's mean NIS is the dof (3); rejected ones are glitches, counted apart.
    gps_nis_.push_back(pos.nis);
    if (gps_nis_.size() > 50) gps_nis_.pop_front();
  } else {
    ++health_.gps_rejected;
  }
  // (After re-runs of the filter *vel_ok holds the latest outcome, which
  // for a fix within the history is the one at its own time.)
  const UpdateResult vel{*vel_ok, 0.0};
  if (!vel.accepted) ++health_.gps_velocity_rejected;
}

void Estimator::open_tilt(Covariance& P) const {
  // A gyro bias that jumped has tilted the estimate as well: the tilt's
  // variance is opened at least to its prior, so the fixes that follow level it.
  for (int i = 0; i < 2; ++i) {
    const int k = idx::kTheta + i;
    P(k, k) = std::max(P(k, k), p_.init_attitude_sigma_rad * p_.init_attitude_sigma_rad);
  }
}

void Estimator::reset_to_gps(Timestamp t, const Vector3d& antenna_W) {
  // Every fix rejected for gps_reset_s while they keep coming, position and
  // velocity: the filter, not the receiver, has gone wrong (an IMU bias that
  // jumped beyond what the model lets it wander, say). As PX4's EKF2 does, the position and
  // velocity are reset to the receiver's, and their covariances -- and the IMU biases', the
  // usual culprits -- opened to their priors.
  NavState x = ekf_.state();
  Covariance P = ekf_.covariance();
  x.p_WB = antenna_W - x.q_WB * x.p_BG - x.b_G;
  if (last_gps_) x.v_WB = last_gps_->v_W;
  const double sh = std::hypot(p_.gps_noise_h_m, p_.process.gps_bias_sigma.x());
  const double sv = std::hypot(p_.gps_noise_v_m, p_.process.gps_bias_sigma.z());
  P.block<3, 31>(idx::kP, 0).setZero();
  P.block<31, 3>(0, idx::kP).setZero();
  P.block<3, 31>(idx::kV, 0).setZero();
  P.block<31, 3>(0, idx::kV).setZero();
  P.block<3, 31>(idx::kBa, 0).setZero();
  P.block<31, 3>(0, idx::kBa).setZero();
  P.block<3, 31>(idx::kBg, 0).setZero();
  P.block<31, 3>(0, idx::kBg).setZero();
  P.block<3, 3>(idx::kP, idx::kP) = Vector3d(sh * sh, sh * sh, sv * sv).asDiagonal();
  // The velocity comes from the last fix, up to a GPS period old: its noise
  // plus (0.5 m/s)^2 for what the vehicle did since.
  constexpr double kStaleVelocityVariance = 0.5 * 0.5;
  const double sv2 = p_.gps_velocity_noise_mps * p_.gps_velocity_noise_mps;
  P.block<3, 3>(idx::kV, idx::kV) = Matrix3d::Identity() * (sv2 + kStaleVelocityVariance);
  P.block<3, 3>(idx::kBa, idx::kBa) =
      Matrix3d::Identity() * p_.init_accel_bias_sigma * p_.init_accel_bias_sigma;
  P.block<3, 3>(idx::kBg, idx::kBg) =
      Matrix3d::Identity() * p_.init_gyro_bias_sigma * p_.init_gyro_bias_sigma;
  open_tilt(P);
  const Vector3d p0 = ekf_.state().p_WB, v0 = ekf_.state().v_WB;
  ekf_.reset(x, P);
  history_.clear();
  if (p_.output_smoothing_s > 0.0) {
    output_offset_p_ -= x.p_WB - p0;
    output_offset_v_ -= x.v_WB - v0;
  }
  gps_nis_.clear();
  last_gps_accepted_t_ = last_gps_velocity_accepted_t_ = t;
  ++health_.gps_resets;
}

void Estimator::add_baro(const msgs::BaroSample& s) {
  last_baro_ = s;
  last_baro_t_ = s.t;
  if (!initialised_) return;
  const double h = baro_height(s);
  const UpdateResult r =
      fuse_at(s.t, [h, var = p_.baro_noise_m * p_.baro_noise_m, gate = p_.gate_1dof](Ekf& f) {
        return f.update_baro(h, var, gate);
      });
  accel_check_.add(HeightSource::kBaro, s.t, r.position_ratio_W.z());
  if (!r.accepted) ++health_.baro_rejected;
}

void Estimator::add_mag(const msgs::MagSample& s) {
  last_mag_ = s;
  last_mag_t_ = s.t;
  const Vector3d m = s.m_B_uT - p_.mag_hard_iron_ut;
  // A field much stronger or weaker than the site's is a local disturbance.
  const double ratio = m.norm() / site_.field_W_ut.norm();
  health_.mag_disturbed = std::abs(ratio - 1.0) > p_.mag_disturbance_ratio;
  if (!initialised_ || health_.mag_disturbed) return;
  const Vector3d unit = m.normalized();
  const UpdateResult r =
      fuse_at(s.t, [unit, var = p_.mag_noise * p_.mag_noise, gate = p_.gate_3dof](Ekf& f) {
        return f.update_mag(unit, var, gate);
      });
  if (!r.accepted) ++health_.mag_rejected;
}

void Estimator::add_position(Timestamp t, const Vector3d& p_WB, const Matrix3d& R) {
  if (!initialised_) return;
  const UpdateResult r = fuse_at(
      t, [p_WB, R, gate = p_.gate_3dof](Ekf& f) { return f.update_position(p_WB, R, gate); });
  accel_check_.add(HeightSource::kLandmark, t, r.position_ratio_W.z());
  // A run of rejected fixes is broken by an accepted one, or by a gap (the
  // pad out of view) longer than the reset time.
  const bool gap = (t - last_landmark_t_).seconds() > p_.landmark_reset_s;
  last_landmark_t_ = t;
  if (r.accepted || gap) landmark_rejected_since_.reset();
  if (r.accepted) return;
  ++health_.position_rejected;
  if (!landmark_rejected_since_) landmark_rejected_since_ = t;
  // landmark_reset_s is longer than the accelerometer consistency test
  // needs to trip: at 1 s the reset came first, put the position back
  // before two height sources could disagree, and fired again every second
  // without the bias ever being learned (docs/estimation.md).
  if (p_.landmark_reset_s > 0.0 &&
      (t - *landmark_rejected_since_).seconds() >= p_.landmark_reset_s) {
    reset_to_landmark(t, p_WB, R);
  }
}

void Estimator::reset_to_landmark(Timestamp t, const Vector3d& p_WB, const Matrix3d& R) {
  // The pad's fixes are what the landing flies on (paper §4.1: the bundle's
  // pose is the landing's reference); a filter that rejects all of them for
  // landmark_reset_s has gone wrong (a touchdown it missed, an IMU bias that
  // stepped while the pad was too close to see), not the camera. The
  // position resets to the fix, carried to the filter's time with the
  // estimated velocity, and its covariance to the fix's; the velocity's is
  // opened as after a GPS reset.
  NavState x = ekf_.state();
  Covariance P = ekf_.covariance();
  const Vector3d p0 = x.p_WB;
  x.p_WB = p_WB + x.v_WB * (x.t - t).seconds();
  P.block<3, 31>(idx::kP, 0).setZero();
  P.block<31, 3>(0, idx::kP).setZero();
  P.block<3, 3>(idx::kP, idx::kP) = R;
  constexpr double kVelocityVariance = 0.5 * 0.5;  // (m/s)^2: what a missed touchdown leaves
  for (int i = 0; i < 3; ++i) {
    P(idx::kV + i, idx::kV + i) = std::max(P(idx::kV + i, idx::kV + i), kVelocityVariance);
  }
  ekf_.reset(x, P);
  history_.clear();
  if (p_.output_smoothing_s > 0.0) output_offset_p_ -= x.p_WB - p0;
  landmark_rejected_since_.reset();
  ++health_.landmark_resets;
}

void Estimator::check(Timestamp now) {
  update_health(now);
}

void Estimator::update_health(Timestamp now) {
  EstimatorHealth& h = health_;
  h.initialised = initialised_;
  auto late = [&](Timestamp last, double limit) { return (now - last).seconds() > limit; };
  h.imu_timeout = late(last_imu_t_, p_.imu_timeout_s);
  h.imu_stuck = imu_stuck();
  h.accel_inconsistent = initialised_ && accel_check_.inconsistent(now);
  h.gps_timeout = late(last_gps_t_, p_.gps_timeout_s);
  h.gps_lost = late(last_gps_t_, p_.gps_lost_s);
  h.gps_inconsistent =
      initialised_ && !h.gps_timeout && late(last_gps_accepted_t_, p_.gps_timeout_s);
  h.baro_timeout = late(last_baro_t_, p_.baro_timeout_s);
  h.mag_timeout = late(last_mag_t_, p_.mag_timeout_s);
  const Covariance& P = ekf_.covariance();
  h.position_sigma_m = std::sqrt(P(0, 0) + P(1, 1) + P(2, 2));
  h.uncertain = initialised_ && h.position_sigma_m > p_.max_position_sigma_m;
  h.gps_nis_mean = gps_nis_.empty() ? 0.0
                                    : std::accumulate(gps_nis_.begin(), gps_nis_.end(), 0.0) /
                                          static_cast<double>(gps_nis_.size());
  h.diverged = gps_nis_.size() >= 20 && h.gps_nis_mean > p_.divergence_nis;
  h.valid = initialised_ && !h.imu_timeout && !h.imu_stuck && !h.uncertain && !h.diverged;
}

msgs::StateEstimate Estimator::estimate() const {
  msgs::StateEstimate e;
  const NavState& x = ekf_.state();
  e.t = x.t;
  e.p_WB = x.p_WB + output_offset_p_;
  e.v_WB = x.v_WB + output_offset_v_;
  e.q_WB = x.q_WB;
  e.w_WB_B = last_imu_ ? Vector3d(last_imu_->w_B - x.b_w) : Vector3d::Zero();
  e.rates_measured = last_imu_ && !health_.imu_timeout && !health_.imu_stuck;
  if (!e.rates_measured) e.w_WB_B.setZero();
  e.valid = health_.valid;
  return e;
}

}  // namespace aerie::estimation
