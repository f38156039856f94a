#pragma once
/// The vehicle's state estimator: the error-state EKF fed with sensor
/// messages, initialised on the ground, with latency compensation and health
/// monitoring (paper §4.2). Like OpenVINS' estimators it has no clock of its
/// own: it is fed measurements stamped with their sample time.
///
///  - Initialisation: after `still_s` of IMU samples at rest (the noise-model
///    test of stillness.hpp), roll and pitch
///    from the mean specific force, yaw from the (hard-iron corrected)
///    magnetometer against the site's field, gyro biases from the mean rate.
///    Position: on the landing pad the vehicle knows where it is (the pad's
///    surveyed position), and the GPS's current error -- its slowly wandering
///    part -- becomes known too (the b_G state): the estimate then stays
///    accurate while the GPS drifts. Elsewhere, the mean of the still
///    period's GPS fixes. Barometer bias from the latest pressure.
///    `request_reinit()` starts over (the takeoff autopilot does it after
///    every charging period).
///  - Delayed measurements: a measurement is fused at its own sample time.
///    Every IMU step's predicted state is kept with the measurements fused at
///    it; a late one rolls the filter back to its step, and the filter runs
///    forward again, propagating and re-applying each later step's
///    measurements -- so sensors with different delays (a barometer 350 ms
///    late, a magnetometer 30 ms late) never undo each other's corrections.
///    History covers `history_s`; older measurements update the current state.
///  - Output: the estimate handed to the controllers takes each correction
///    in over `output_smoothing_s`, so a large one (GPS back after an outage)
///    is no step for them; the filter state itself is corrected at once.
///  - A stuck IMU (repeated samples) is not integrated: the filter assumes
///    the vehicle holds its attitude and velocity, from the last sample that
///    differed, and reports the rates as not measured.
///  - An accelerometer whose bias jumped (accel_consistency.hpp): while the
///    height sources agree against it, the process noise is inflated.
///  - Health: per-sensor timeouts, a stuck IMU, magnetometer disturbance (field
///    strength off the site's), gate statistics, covariance growth and a
///    divergence test (mean NIS of GPS position) form `EstimatorHealth`.

#include <GeographicLib/LocalCartesian.hpp>
#include <deque>
#include <functional>
#include <optional>
#include <vector>

#include "aerie/core/params.hpp"
#include "aerie/estimation/accel_consistency.hpp"
#include "aerie/estimation/ekf.hpp"
#include "aerie/estimation/stillness.hpp"
#include "aerie/estimation/vibration.hpp"
#include "aerie/geometry/rotation.hpp"
#include "aerie/msgs/estimator_health.hpp"
#include "aerie/msgs/sensors.hpp"
#include "aerie/msgs/state_estimate.hpp"

namespace aerie::estimation {

/// What the estimator knows about where it is.
struct Site {
  double lat_deg = 0.0, lon_deg = 0.0, alt_m = 0.0;          ///< datum of W (the first home)
  Eigen::Vector3d field_W_ut = Eigen::Vector3d(0, 20, -40);  ///< from a world magnetic model
  /// Where B is when the vehicle rests on the landing pad, if known (the
  /// station is surveyed once; W's origin is the first home by definition).
  std::optional<Eigen::Vector3d> home_p_WB;
};

struct EstimatorParams {
  friend bool operator==(const EstimatorParams&, const EstimatorParams&) = default;
  ProcessNoise process;
  double gravity_mps2 = 9.80665;
  Eigen::Vector3d gps_antenna_B = Eigen::Vector3d(0, 0, 0.12);
  double gps_noise_h_m = 0.3, gps_noise_v_m = 0.5;  ///< white part, 1 sigma
  double gps_velocity_noise_mps = 0.06;             ///< horizontal, per axis
  double gps_velocity_noise_v_mps = 0.06;
  double baro_noise_m = 0.15;
  double mag_noise = 0.02;  ///< of the unit field vector, per axis
  Eigen::Vector3d mag_hard_iron_ut = Eigen::Vector3d(4.0, -2.5, 1.5);  ///< ground calibration
  double mag_disturbance_ratio = 0.15;  ///< |m| off the site's field by more: disturbed
  // chi-square gates (probability 0.999)
  double gate_3dof = 16.27;
  double gate_2dof = 13.82;
  double gate_1dof = 10.83;
  // initialisation
  double still_s = 1.0;
  /// The at-rest test of the still period; its noise densities and bias are
  /// taken from `process` and `init_accel_bias_sigma` when it runs.
  StillnessParams still;
  double init_attitude_sigma_rad = geometry::deg_to_rad(2.0);
  double init_yaw_sigma_rad = geometry::deg_to_rad(5.0);
  double init_gyro_bias_sigma = 8.7e-3, init_accel_bias_sigma = 0.196;  ///< the IMU's turn-on bias
  // health
  double imu_timeout_s = 0.05, gps_timeout_s = 1.0, gps_lost_s = 5.0;
  double baro_timeout_s = 1.0, mag_timeout_s = 1.0;
  double max_position_sigma_m = 10.0;
  int stuck_samples = 20;       ///< identical IMU samples that flag a stuck IMU; 0: no test
  double divergence_nis = 6.0;  ///< mean NIS of accepted GPS fixes (3 dof: 3 expected)
  /// Every fix rejected this long, position and velocity, while they keep
  /// coming: position and velocity reset to the receiver's (0: never).
  double gps_reset_s = 2.0;
  /// Every landmark (pad) fix rejected this long while they keep coming: the
  /// position resets to the landmark's (0: never).
  double landmark_reset_s = 3.0;
  /// The test for an accelerometer the height sources disagree with.
  AccelConsistencyParams accel_consistency;
  /// The IMU noise measured in flight, which replaces the model's when larger.
  VibrationParams vibration;
  double history_s = 0.5;
  /// Corrections reach the output estimate with this time constant [s] (0: at once).
  double output_smoothing_s = 0.3;

  /// Reads the vehicle file's `estimator` section (finished) and the IMU
  /// densities and GPS antenna offset from `sensors` (read by the simulator too).
  [[nodiscard]] static EstimatorParams read(const params::Reader& root, double gravity_mps2);
};

using EstimatorHealth = msgs::EstimatorHealth;

class Estimator {
 public:
  Estimator(const EstimatorParams& params, const Site& site);

  void add_imu(const msgs::ImuSample& s);
  void add_gps(const msgs::GpsFix& s);
  void add_baro(const msgs::BaroSample& s);
  void add_mag(const msgs::MagSample& s);
  /// Vehicle position in W measured against a known landmark (the pad).
  void add_position(Timestamp t, const Eigen::Vector3d& p_WB, const Eigen::Matrix3d& R);

  /// Forgets the state; the next still period initialises again -- at
  /// `known_p_WB` when given (on the pad), else at the mean GPS fix.
  void request_reinit(std::optional<Eigen::Vector3d> known_p_WB = std::nullopt);
  /// Re-evaluates timeouts at `now` (between measurements).
  void check(Timestamp now);

  [[nodiscard]] bool initialised() const { return initialised_; }
  [[nodiscard]] msgs::StateEstimate estimate() const;
  [[nodiscard]] const EstimatorHealth& health() const { return health_; }
  [[nodiscard]] const Ekf& ekf() const { return ekf_; }
  [[nodiscard]] const EstimatorParams& params() const { return p_; }
  /// The at-rest test of the latest still period (why it is not initialised yet).
  [[nodiscard]] const StillnessResult& last_stillness() const { return last_still_; }
  /// GPS fix converted to W (antenna position).
  [[nodiscard]] Eigen::Vector3d to_local(const msgs::GpsFix& fix) const;
  /// Barometric height above the datum [m].
  [[nodiscard]] double baro_height(const msgs::BaroSample& s) const;

 private:
  using Update = std::function<UpdateResult(Ekf&)>;
  struct Fused {
    Timestamp t;  // sample time of the measurement
    Update apply;
  };
  struct Snapshot {
    NavState x;  // predicted by the IMU step, before this step's measurements
    Covariance P;
    Eigen::Vector3d w, f;  // the IMU sample that led to this state
    double dt;
    std::vector<Fused> fused;  // in sample-time order
  };
  /// Fuses `update` at sample time t (see the class comment); returns its
  /// first outcome.
  UpdateResult fuse_at(Timestamp t, Update update);
  UpdateResult refilter(Timestamp t, Update update);
  /// Runs the filter again from history step k (its state, its measurements,
  /// then every later step); `on_update(step, index, result)` sees each
  /// measurement's outcome.
  void replay_from(size_t k,
                   const std::function<void(size_t, size_t, const UpdateResult&)>& on_update);
  [[nodiscard]] bool imu_stuck() const;
  /// The IMU input of a vehicle holding its attitude and velocity at `x`.
  struct HeldInput {
    Eigen::Vector3d w_B = Eigen::Vector3d::Zero(), f_B = Eigen::Vector3d::Zero();
  };
  [[nodiscard]] HeldInput held_input(const NavState& x) const;
  /// Once the stuck test trips: the repeated samples already used are
  /// replaced by the hold assumption.
  void assume_hold_since_stuck();
  /// The process noise for the next propagation: inflated while the
  /// accelerometer is inconsistent.
  void choose_process_noise(Timestamp t);
  void open_for_bias_step();
  void try_initialise();
  /// The tilt's variance opened at least to its prior (after a gyro bias may have jumped).
  void open_tilt(Covariance& P) const;
  void reset_to_gps(Timestamp t, const Eigen::Vector3d& antenna_W);
  void reset_to_landmark(Timestamp t, const Eigen::Vector3d& p_WB, const Eigen::Matrix3d& R);
  void update_health(Timestamp now);

  EstimatorParams p_;
  Site site_;
  GeographicLib::LocalCartesian local_;
  Ekf ekf_;
  bool initialised_ = false;
  std::deque<Snapshot> history_;
  std::vector<msgs::ImuSample> still_;
  std::vector<Eigen::Vector3d> still_gps_;  // fixes (in W) while waiting to initialise
  std::optional<msgs::MagSample> last_mag_;
  std::optional<msgs::GpsFix> last_gps_;
  std::optional<msgs::BaroSample> last_baro_;
  std::optional<msgs::ImuSample> last_imu_;
  int identical_imu_ = 0;
  AccelConsistency accel_check_;
  bool inflated_ = false;  // the EKF runs on accel_consistency's process noise
  VibrationMonitor vibration_;
  Timestamp last_imu_t_, last_gps_t_, last_baro_t_, last_mag_t_, last_gps_accepted_t_;
  Timestamp last_gps_velocity_accepted_t_;
  Eigen::Vector3d output_offset_p_ = Eigen::Vector3d::Zero(),
                  output_offset_v_ = Eigen::Vector3d::Zero();
  std::deque<double> gps_nis_;
  /// The first rejected pad fix of the current run of them, and the last fix.
  std::optional<Timestamp> landmark_rejected_since_;
  Timestamp last_landmark_t_;
  EstimatorHealth health_;
  std::optional<Eigen::Vector3d> known_p_WB_;
  StillnessResult last_still_;
};

}  // namespace aerie::estimation
