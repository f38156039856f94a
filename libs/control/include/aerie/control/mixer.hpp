#pragma once
/// Thrust mixing and saturation (paper §6; Faessler et al. 2017): collective
/// thrust and body torques -> per-rotor thrusts -> rotor speed commands
/// through the full quadratic motor map.
///
/// When a demand does not fit between the rotors' minimum and maximum thrust,
/// roll and pitch torque are kept first (they keep the vehicle upright), then
/// the collective thrust, and yaw torque gives way last:
///  1. thrusts for collective + roll/pitch only; if their spread exceeds the
///     available range, roll/pitch are scaled down (last resort); otherwise
///     the collective is shifted just enough to fit;
///  2. the largest fraction of the yaw torque that still fits is added.

#include <Eigen/Core>
#include <array>

#include "aerie/control/control_params.hpp"
#include "aerie/msgs/motor_command.hpp"

namespace aerie::control {

struct MixerResult {
  std::array<double, 4> thrust_n{};  ///< per rotor [N]
  std::array<double, 4> rotor_speed_radps{};
  double collective_n = 0.0;                            ///< achieved total thrust [N]
  Eigen::Vector3d torque_nm = Eigen::Vector3d::Zero();  ///< achieved torque
  bool saturated = false;
};

class Mixer {
 public:
  explicit Mixer(const ControlParams& p);

  /// Mixes a total thrust [N] and a body torque [N m].
  [[nodiscard]] MixerResult mix(double collective_n, const Eigen::Vector3d& torque_nm) const;

  [[nodiscard]] double min_thrust_n() const { return t_min_; }
  [[nodiscard]] double max_thrust_n() const { return t_max_; }
  /// False for rotor layouts the saturation scheme does not support.
  [[nodiscard]] bool symmetric() const { return symmetric_; }

 private:
  /// Thrust, roll, pitch, yaw torque of per-rotor thrusts.
  [[nodiscard]] Eigen::Vector4d wrench(const Eigen::Vector4d& thrusts) const;

  ControlParams p_;
  Eigen::Matrix4d allocation_;  // wrench = A thrusts
  Eigen::Matrix4d inverse_;
  double t_min_, t_max_;
  bool symmetric_ = true;
};

}  // namespace aerie::control
