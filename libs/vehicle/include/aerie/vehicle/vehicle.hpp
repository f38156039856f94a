#pragma once
/// The vehicle boundary (docs/architecture.md, "The vehicle boundary"): all
/// the onboard software -- the estimator, the flight stack, the landing
/// vision, the autonomy engine -- knows of the vehicle it flies. Timestamped
/// samples come in, commands go out, and every time is the vehicle's own
/// clock: a sample carries the time it was taken, and `take_*(now)` returns
/// those delivered by `now` (taken, plus the sensor's latency), each once and
/// in time order. Nothing of a simulator crosses it: `sim::Simulator` is one
/// implementation, a MAVLink autopilot link another.

#include <vector>

#include "aerie/core/timestamp.hpp"
#include "aerie/msgs/camera_frame.hpp"
#include "aerie/msgs/motor_command.hpp"
#include "aerie/msgs/sensors.hpp"
#include "aerie/msgs/thermal_image.hpp"

namespace aerie::vehicle {

class Vehicle {
 public:
  virtual ~Vehicle() = default;

  // Navigation sensors (off while the vehicle sits on the charger).
  [[nodiscard]] virtual std::vector<msgs::ImuSample> take_imu(Timestamp now) = 0;
  [[nodiscard]] virtual std::vector<msgs::GpsFix> take_gps(Timestamp now) = 0;
  [[nodiscard]] virtual std::vector<msgs::BaroSample> take_baro(Timestamp now) = 0;
  [[nodiscard]] virtual std::vector<msgs::MagSample> take_mag(Timestamp now) = 0;
  // Power and propulsion.
  [[nodiscard]] virtual std::vector<msgs::RpmSample> take_rpm(Timestamp now) = 0;
  [[nodiscard]] virtual std::vector<msgs::BatteryStatus> take_battery(Timestamp now) = 0;
  [[nodiscard]] virtual std::vector<msgs::ChargerStatus> take_charger(Timestamp now) = 0;
  // The downward navigation camera and the payload's thermal camera, while on.
  [[nodiscard]] virtual std::vector<msgs::CameraFrame> take_camera(Timestamp now) = 0;
  [[nodiscard]] virtual std::vector<msgs::ThermalImage> take_thermal(Timestamp now) = 0;

  /// The rotor speeds to hold from now on (all zero: motors off).
  virtual void command(const msgs::MotorCommand& cmd) = 0;
  virtual void set_navigation_sensors(bool on) = 0;
  virtual void set_camera(bool on) = 0;
  virtual void set_payload(bool on) = 0;
};

}  // namespace aerie::vehicle
