#pragma once
/// The vehicle as a companion computer sees it (docs/architecture.md, "Two
/// ways to fly"): the autopilot beside it has the motors, the inertial
/// sensors and the estimator, and reports over MAVLink; the companion has
/// the navigation camera. So, behind vehicle::Vehicle:
///   - the camera's frames (runtime::CameraSource: the sitl:// channel in
///     SITL, a V4L2 device, a video file), stamped on the autopilot's clock;
///   - the battery as the autopilot reports it (BATTERY_STATUS), a sample
///     each time its report changes, and the charger from its charge state
///     and current (a pack being charged: current into it);
///   - no IMU, GPS, barometer, magnetometer, rotor speeds or payload images
///     of its own, and no motor command: the flight control is the
///     autopilot's (runtime::OffboardControl).
/// And the autopilot's estimate as the state source (AutopilotStateSource).

#include <optional>

#include "aerie/companion/autopilot_view.hpp"
#include "aerie/runtime/camera_source.hpp"
#include "aerie/runtime/state_source.hpp"
#include "aerie/vehicle/vehicle.hpp"

namespace aerie::runtime {

class CompanionVehicle final : public vehicle::Vehicle {
 public:
  /// `view` and `camera` outlive the vehicle.
  CompanionVehicle(const companion::AutopilotView& view, CameraSource& camera)
      : view_(view), camera_(camera) {}

  [[nodiscard]] std::vector<msgs::ImuSample> take_imu(Timestamp) override { return {}; }
  [[nodiscard]] std::vector<msgs::GpsFix> take_gps(Timestamp) override { return {}; }
  [[nodiscard]] std::vector<msgs::BaroSample> take_baro(Timestamp) override { return {}; }
  [[nodiscard]] std::vector<msgs::MagSample> take_mag(Timestamp) override { return {}; }
  [[nodiscard]] std::vector<msgs::RpmSample> take_rpm(Timestamp) override { return {}; }
  [[nodiscard]] std::vector<msgs::ThermalImage> take_thermal(Timestamp) override { return {}; }
  [[nodiscard]] std::vector<msgs::BatteryStatus> take_battery(Timestamp now) override;
  [[nodiscard]] std::vector<msgs::ChargerStatus> take_charger(Timestamp now) override;
  /// The frames taken by `now`, oldest first, while the camera is on.
  [[nodiscard]] std::vector<msgs::CameraFrame> take_camera(Timestamp now) override;

  /// Why the camera cannot be flown on at `now`: no frame yet, none for
  /// more than `timeout_s`, or a camera that has stopped, with its own
  /// reason if it gave one; "" when frames come.
  [[nodiscard]] std::string camera_problem(Timestamp now, double timeout_s) const;

  void command(const msgs::MotorCommand&) override {}  // the autopilot's motors
  void set_navigation_sensors(bool) override {}        // the autopilot's sensors
  void set_camera(bool on) override;
  void set_payload(bool) override {}

 private:
  const companion::AutopilotView& view_;
  CameraSource& camera_;
  bool camera_on_ = false;
  std::vector<msgs::CameraFrame> early_;  // arrived before the clock reached them
  std::optional<Timestamp> last_frame_;   // on the companion's clock
  std::optional<std::pair<double, double>> last_battery_;
  std::optional<bool> last_charging_;
};

/// The autopilot's estimate (LOCAL_POSITION_NED and ATTITUDE_QUATERNION) as
/// the flight stack's state source. PX4 stops sending its local position
/// when its estimate fails, so an estimate older than `max_age_s` on the
/// autopilot's clock is invalid (the engine's state-loss rule follows).
class AutopilotStateSource final : public StateSource {
 public:
  AutopilotStateSource(const companion::AutopilotView& view, double max_age_s)
      : view_(view), max_age_(Duration::seconds(max_age_s)) {
    imu_.f_B = Eigen::Vector3d(0, 0, 9.80665);  // no raw IMU heard: at rest
  }
  [[nodiscard]] msgs::StateEstimate estimate(Timestamp t) override {
    msgs::StateEstimate e = view_.estimate;
    e.valid = e.valid && t - e.t <= max_age_;
    e.t = t;
    return e;
  }
  /// HIGHRES_IMU's latest, if the autopilot sends it; else a vehicle at rest.
  [[nodiscard]] const msgs::ImuSample& latest_imu() const override {
    return view_.imu ? *view_.imu : imu_;
  }

 private:
  const companion::AutopilotView& view_;
  Duration max_age_;
  msgs::ImuSample imu_;
};

}  // namespace aerie::runtime
