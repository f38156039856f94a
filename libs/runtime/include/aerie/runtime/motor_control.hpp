#pragma once
/// The full stack's flight control: aerie's own controllers (paper §6) on
/// the vehicle's motors, on three rate groups of the scheduler added after
/// the flight stack's guidance group:
///   translation, attitude, body rate at the vehicle file's control rates,
/// the last one sending rotor speeds to the vehicle (vehicle::Vehicle).

#include "aerie/control/control_params.hpp"
#include "aerie/control/flight_controller.hpp"
#include "aerie/core/scheduler.hpp"
#include "aerie/runtime/flight_control.hpp"
#include "aerie/runtime/state_source.hpp"
#include "aerie/vehicle/vehicle.hpp"

namespace aerie::runtime {

class MotorControl final : public FlightControl {
 public:
  MotorControl(const control::ControlParams& control, vehicle::Vehicle& vehicle,
               Scheduler& scheduler, StateSource& state);

  void arm_idle() override { controller_.arm_idle(); }
  void arm(Timestamp t) override;
  void disarm() override;
  void engage_emergency_landing(Timestamp t, double ground_z_m) override {
    controller_.engage_emergency_landing(t, state_, ground_z_m);
  }
  void follow(Timestamp t, const msgs::TrajectoryPoint& reference) override;
  [[nodiscard]] ControlStatus status() const override;
  [[nodiscard]] const msgs::StateEstimate& state() const override { return state_; }

  [[nodiscard]] const control::FlightController& controller() const { return controller_; }

 private:
  void translation_tick(Timestamp t);
  void attitude_tick(Timestamp t);
  void rate_tick(Timestamp t);

  double gravity_mps2_;
  vehicle::Vehicle& io_;
  StateSource& state_source_;
  control::FlightController controller_;
  msgs::TrajectoryPoint reference_;
  Eigen::Vector3d w_ff_B_ = Eigen::Vector3d::Zero();
  msgs::StateEstimate state_;
  Duration translation_dt_, attitude_dt_;
};

}  // namespace aerie::runtime
