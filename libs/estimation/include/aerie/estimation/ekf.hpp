#pragma once
/// The multi-sensor error-state EKF of paper §4.2: the Single Sensor Fusion
/// filter of Weiss et al. (2012) extended to an IMU, GPS position and
/// velocity, a barometer and a 3-axis magnetometer, with the state vector of
/// the paper's eq. `ssf_state`:
///
///   core    p_WB, v_WB, q_WB, b_w, b_a
///   extra   p_BG (GPS antenna offset), q_BM (magnetometer calibration
///           rotation), m_W (normalised field), b_p (barometer bias),
///           p_BP (barometer offset)
///
/// plus, beyond the paper, b_G: the slowly wandering GPS position error, a
/// first-order Gauss-Markov process. A receiver's error is not white; a filter
/// that treats it as white averages it away and becomes over-confident (its
/// NEES far above the chi-square bound). Modelling it keeps the filter
/// consistent, and lets vision re-localisation (below) correct it.
///
/// The filter keeps the nominal state and the covariance of a 31-dimensional
/// error state (rotations as 3-vectors). IMU samples propagate it (discrete
/// time, process noise from the IMU noise densities and bias random walks);
/// each aiding sensor has its own update with its own noise, lever arm and a
/// chi-square innovation gate. The formulation follows Sola, "Quaternion
/// kinematics for the error-state Kalman filter" (2017): global-frame position
/// and velocity, local (body) attitude error, R = R_nominal exp([dtheta]x).
///
/// Time is an argument: the filter has no clock. `Ekf` processes measurements
/// at the state's current time; `DelayedEkf` (below) handles late ones.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>

#include "aerie/core/timestamp.hpp"

namespace aerie::estimation {

inline constexpr int kStateDim = 31;
using Covariance = Eigen::Matrix<double, kStateDim, kStateDim>;

/// Offsets of each error-state block.
namespace idx {
inline constexpr int kP = 0, kV = 3, kTheta = 6, kBg = 9, kBa = 12, kPbg = 15, kThetaBm = 18,
                     kMw = 21, kBp = 24, kPbp = 25, kBgps = 28;
}

struct NavState {
  Timestamp t;
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d b_w = Eigen::Vector3d::Zero();  ///< gyro bias [rad/s]
  Eigen::Vector3d b_a = Eigen::Vector3d::Zero();  ///< accelerometer bias [m/s^2]
  Eigen::Vector3d p_BG = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_BM = Eigen::Quaterniond::Identity();
  Eigen::Vector3d m_W = Eigen::Vector3d::UnitY();  ///< unit magnetic field in W
  double b_p = 0.0;                                ///< barometric height bias [m]
  Eigen::Vector3d p_BP = Eigen::Vector3d::Zero();
  Eigen::Vector3d b_G = Eigen::Vector3d::Zero();  ///< GPS position error [m]
};

/// Continuous noise densities of the process.
struct ProcessNoise {
  friend bool operator==(const ProcessNoise&, const ProcessNoise&) = default;
  double gyro_noise = 3.394e-4;      ///< [rad/s/sqrt(Hz)]
  double gyro_bias_walk = 3.879e-5;  ///< [rad/s^2/sqrt(Hz)]
  double accel_noise = 4.0e-3;       ///< [m/s^2/sqrt(Hz)]
  double accel_bias_walk = 6.0e-3;   ///< [m/s^3/sqrt(Hz)]
  double baro_bias_walk = 0.03;      ///< [m/sqrt(s)]
  double field_walk = 1e-4;          ///< [1/sqrt(s)], slow change of m_W
  Eigen::Vector3d gps_bias_sigma = Eigen::Vector3d(0.7, 0.7, 1.2);  ///< stationary std [m]
  double gps_bias_tau_s = 300.0;                                    ///< correlation time [s]
};

/// Which components of a velocity measurement to fuse (horizontal and
/// vertical GPS velocity fail differently, so each has its own gate).
enum class VelocityAxes { kAll, kHorizontal, kVertical };

/// The outcome of one measurement update.
struct UpdateResult {
  bool accepted = false;
  double nis = 0.0;  ///< normalised innovation squared
  /// For a measurement of position (GPS, barometer, a landmark): each W
  /// axis's innovation over its predicted standard deviation, signed; NaN
  /// for the axes it does not measure. Gated or not.
  Eigen::Vector3d position_ratio_W = Eigen::Vector3d::Constant(std::nan(""));
};

class Ekf {
 public:
  Ekf(double gravity_mps2, const ProcessNoise& noise);

  void reset(const NavState& x, const Covariance& P);
  /// The process noise of the propagations from now on.
  void set_process_noise(const ProcessNoise& q) { q_ = q; }
  [[nodiscard]] const ProcessNoise& process_noise() const { return q_; }

  /// One IMU step: the sample (gyro [rad/s], specific force [m/s^2], both in B)
  /// held over dt.
  void propagate(const Eigen::Vector3d& w_m, const Eigen::Vector3d& f_m, double dt);

  /// GPS antenna position in W [m] with covariance.
  UpdateResult update_gps_position(const Eigen::Vector3d& p_W, const Eigen::Matrix3d& R,
                                   double gate);
  /// GPS antenna velocity in W [m/s]; `w_B` the (bias-corrected) body rate.
  UpdateResult update_gps_velocity(const Eigen::Vector3d& v_W, const Eigen::Matrix3d& R,
                                   const Eigen::Vector3d& w_B, double gate,
                                   VelocityAxes axes = VelocityAxes::kAll);
  /// Barometric height above the W origin [m] with variance.
  UpdateResult update_baro(double height_m, double variance, double gate);
  /// Magnetometer direction (unit vector in the magnetometer frame) with
  /// per-axis variance of that unit vector.
  UpdateResult update_mag(const Eigen::Vector3d& m_unit_M, double variance, double gate);
  /// Vehicle position in W from an external source (e.g. the landing pad seen
  /// by the camera) with covariance.
  UpdateResult update_position(const Eigen::Vector3d& p_WB, const Eigen::Matrix3d& R, double gate);

  [[nodiscard]] const NavState& state() const { return x_; }
  [[nodiscard]] NavState& mutable_state() { return x_; }
  [[nodiscard]] const Covariance& covariance() const { return P_; }

 private:
  template <int M>
  UpdateResult update(const Eigen::Matrix<double, M, kStateDim>& H,
                      const Eigen::Matrix<double, M, 1>& r, const Eigen::Matrix<double, M, M>& R,
                      double gate, const std::array<int, M>& world_axis = filled<M>(-1));
  template <int M>
  static constexpr std::array<int, M> filled(int v) {
    std::array<int, M> a{};
    a.fill(v);
    return a;
  }
  void inject(const Eigen::Matrix<double, kStateDim, 1>& dx);

  double g_;
  ProcessNoise q_;
  NavState x_;
  Covariance P_ = Covariance::Identity();
};

}  // namespace aerie::estimation
