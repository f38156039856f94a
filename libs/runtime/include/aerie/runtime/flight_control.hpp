#pragma once
/// What flies the flight stack's reference (docs/architecture.md, "Two ways
/// to fly"): aerie's own controllers on the motors (runtime::MotorControl,
/// the full stack), or an autopilot that is given the reference as
/// setpoints (companion mode). The flight stack's guidance group hands it
/// the reference at the guidance rate; the pilot arms and disarms through
/// it and reads its status.

#include <string>

#include "aerie/core/timestamp.hpp"
#include "aerie/msgs/state_estimate.hpp"
#include "aerie/msgs/trajectory_point.hpp"

namespace aerie::runtime {

inline constexpr double kGuidanceRateHz = 20.0;  // paper §5 and §7

/// What the pilot (the autonomy engine, the scripted flight) is told.
struct ControlStatus {
  bool armed = false;
  bool idle = false;       ///< armed at idle speed, loops off (on the ground)
  bool emergency = false;  ///< the emergency landing controller is flying
  /// Companion mode: non-empty once the autopilot flies on its own, with
  /// its words (runtime::OffboardControl).
  std::string taken_over;
  double thrust_mps2 = 0.0;  ///< collective thrust command, mass-normalised
  double hover_thrust_mps2 = 9.81;
};

class FlightControl {
 public:
  virtual ~FlightControl() = default;
  /// Motors on at the idle speed, loops off (on the ground before a climb).
  virtual void arm_idle() = 0;
  /// Loops on, from the current state.
  virtual void arm(Timestamp t) = 0;
  virtual void disarm() = 0;
  /// Down where it is, with no position estimate to go on (paper §6.3's
  /// emergency landing controller on the full stack); `ground_z_m` in W.
  virtual void engage_emergency_landing(Timestamp t, double ground_z_m) = 0;
  /// The reference to fly from `t` on (the guidance group's, at its rate).
  virtual void follow(Timestamp t, const msgs::TrajectoryPoint& reference) = 0;
  [[nodiscard]] virtual ControlStatus status() const = 0;
  /// The latest state estimate the control used.
  [[nodiscard]] virtual const msgs::StateEstimate& state() const = 0;
};

}  // namespace aerie::runtime
