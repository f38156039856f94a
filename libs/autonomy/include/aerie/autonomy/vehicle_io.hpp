#pragma once
/// What the autonomy engine sees of the vehicle each 20 Hz tick, and what it
/// may ask of it, all in plain values. The engine and its autopilots never
/// touch the vehicle, the estimator, the vision or the flight stack directly:
/// `runtime::Onboard` fills `VehicleInputs` and `runtime::StackCommands`
/// carries out `VehicleCommands` (docs/architecture.md).

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "aerie/guidance/sequencer.hpp"
#include "aerie/msgs/estimator_health.hpp"
#include "aerie/msgs/pad_estimate.hpp"
#include "aerie/msgs/sensors.hpp"
#include "aerie/msgs/state_estimate.hpp"
#include "aerie/msgs/trajectory_point.hpp"

namespace aerie::autonomy {

struct VehicleInputs {
  Timestamp t;
  msgs::StateEstimate state;        ///< the EKF's output estimate
  msgs::EstimatorHealth health;     ///< its health
  msgs::TrajectoryPoint reference;  ///< latest reference of the guidance group
  std::optional<uint64_t> playing;  ///< sequencer element being played (none: idle)
  bool armed = false;
  bool motors_idle = false;  ///< armed at idle speed, loops off (on the ground)
  /// Companion mode: non-empty once the autopilot flies on its own (it left
  /// the companion's mode in the air, or disarmed there), with its words.
  std::string autopilot_in_control;
  bool emergency_controller = false;  ///< the -2 m/s emergency landing controller is flying
  double thrust_mps2 = 0.0;           ///< collective thrust command (mass-normalised)
  double hover_thrust_mps2 = 9.81;
  // Vision.
  bool camera_on = false;
  double camera_rate_hz = 0.0;             ///< frames processed per second, lately
  std::optional<Timestamp> last_tag_seen;  ///< image time of the latest frame with a tag
  std::optional<msgs::PadEstimate> pad;    ///< the RLS pad estimate (none: no vision)
  // Power and motors.
  std::optional<msgs::BatteryStatus> battery;
  std::optional<msgs::ChargerStatus> charger;
  std::optional<msgs::RpmSample> rpm;  ///< latest
  /// Companion mode: why the companion computer's own pre-arm checks fail
  /// (its navigation camera silent, ...); "" when they pass.
  std::string companion_checks;
};

class VehicleCommands {
 public:
  virtual ~VehicleCommands() = default;
  /// Appends a trajectory to the sequencer; returns its element id.
  virtual uint64_t fly(std::shared_ptr<const guidance::Trajectory> trajectory,
                       guidance::ElementType type, std::string label) = 0;
  /// Drops every trajectory; the reference holds where it is.
  virtual void stop_trajectories() = 0;
  /// Motors at idle speed, loops off (the motor check, before the climb).
  virtual void arm_idle() = 0;
  /// Loops on, from the current state.
  virtual void arm(Timestamp t) = 0;
  virtual void disarm() = 0;
  /// Hands over to the emergency landing controller (state estimate lost).
  virtual void engage_emergency_controller(Timestamp t) = 0;
  /// Restarts the estimator; it initialises at `known_p_WB` after a still period.
  virtual void reinitialise_estimator(const Eigen::Vector3d& known_p_WB) = 0;
  virtual void set_navigation_sensors(bool on) = 0;
  virtual void set_camera(bool on) = 0;
  virtual void reset_pad_filter() = 0;
  /// The payload (the thermal camera) captures while on: during the
  /// mission's data segments only (paper §7.4).
  virtual void set_payload(bool on) = 0;
};

}  // namespace aerie::autonomy
