#pragma once
/// The SITL world (paper §8): one quadrotor with its battery and sensors, the
/// wind, and the landing station's charging pad, stepped in lockstep on a
/// `Scheduler`. It takes motor commands and produces sensor samples; it knows
/// nothing about the stack that flies in it.
///
/// Rate groups (registered in this order, so same-instant tasks run physics
/// first): physics 1 kHz, IMU, GPS, barometer, magnetometer, RPM, power,
/// charger, each at its configured rate. While the vehicle rests on the ground
/// with its motors off the physics group steps once a second (only battery and
/// charger change then), so hours on the charger cost milliseconds.

#include <GeographicLib/LocalCartesian.hpp>
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "aerie/core/random.hpp"
#include "aerie/core/scheduler.hpp"
#include "aerie/msgs/motor_command.hpp"
#include "aerie/msgs/sensors.hpp"
#include "aerie/sim/battery.hpp"
#include "aerie/sim/camera_renderer.hpp"
#include "aerie/sim/dynamics.hpp"
#include "aerie/sim/faults.hpp"
#include "aerie/sim/outbox.hpp"
#include "aerie/sim/scenario.hpp"
#include "aerie/sim/sensor_models.hpp"
#include "aerie/sim/thermal_camera.hpp"
#include "aerie/sim/wind.hpp"
#include "aerie/vehicle/vehicle.hpp"
#include "aerie/vision/camera_file.hpp"
#include "aerie/vision/tag_bundle.hpp"

namespace aerie::sim {

/// The physical sections of the vehicle file.
struct SimVehicle {
  friend bool operator==(const SimVehicle&, const SimVehicle&) = default;
  VehicleModel model;
  BatteryParams battery;
  ChargerParams charger;
  double avionics_power_w = 15.0;
  SensorSuiteParams sensors;
  CameraSensorParams camera_sensor;
  std::string camera_file;         ///< as written in the vehicle file (resolved by the caller)
  std::string camera_id = "cam0";  ///< which camera of the camchain file
  /// Reads `airframe`, `rotors`, `aero`, `contact`, `battery`, `charger`,
  /// `avionics`, `sensors` and `camera` (the caller finishes the root).
  [[nodiscard]] static SimVehicle read(const params::Reader& root);
};

struct CrashReport {
  Timestamp t;
  std::string reason;  ///< "hard impact", "tipped over", "airframe hit the ground"
  double speed_mps = 0.0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
};

struct SimTiming {
  Duration physics = Duration::milliseconds(1);
  Duration resting = Duration::seconds(1.0);
  Duration charger = Duration::milliseconds(500);
};

/// What a run resumed from a checkpoint restores (`aerie sim --resume`,
/// docs/reliability.md): the clock is the scheduler's, the charge the
/// scenario's `initial_soc`. The random streams are not checkpointed: they
/// start afresh from the scenario's seed mixed with `stream_salt`.
struct SimRestart {
  BodyState rest;  ///< where the vehicle was at rest (on the pad or away)
  double wind_direction_rad = 0.0;
  uint64_t stream_salt = 0;
};

/// The simulated vehicle in its world. To the onboard software it is one
/// vehicle::Vehicle like any other; the truth below is for scoring and tests.
class Simulator final : public vehicle::Vehicle {
 public:
  Simulator(const SimVehicle& vehicle, const Scenario& scenario, Scheduler& scheduler,
            SimTiming timing = {}, const std::optional<SimRestart>& restart = std::nullopt);

  /// The latest motor command; a non-zero command wakes a resting vehicle.
  void command(const msgs::MotorCommand& cmd) override;

  /// Sensor samples delivered by `now` (sample time + latency <= now).
  [[nodiscard]] std::vector<msgs::ImuSample> take_imu(Timestamp now) override {
    return imu_out_.take(now);
  }
  [[nodiscard]] std::vector<msgs::GpsFix> take_gps(Timestamp now) override {
    return gps_out_.take(now);
  }
  [[nodiscard]] std::vector<msgs::BaroSample> take_baro(Timestamp now) override {
    return baro_out_.take(now);
  }
  [[nodiscard]] std::vector<msgs::MagSample> take_mag(Timestamp now) override {
    return mag_out_.take(now);
  }
  [[nodiscard]] std::vector<msgs::RpmSample> take_rpm(Timestamp now) override {
    return rpm_out_.take(now);
  }
  [[nodiscard]] std::vector<msgs::BatteryStatus> take_battery(Timestamp now) override {
    return battery_out_.take(now);
  }
  [[nodiscard]] std::vector<msgs::ChargerStatus> take_charger(Timestamp now) override {
    return charger_out_.take(now);
  }

  /// Switches the navigation sensors (IMU, GPS, barometer, magnetometer) on or
  /// off; the stack turns them off while it sits on the charger.
  void set_navigation_sensors(bool on) override;

  /// Mounts the navigation camera looking at the landing station's `bundle`
  /// (rendered at the scenario's pad pose). Frames come at the camera's rate
  /// while it is switched on (`set_camera`), stamped at mid-exposure and
  /// delivered after its latency.
  void attach_camera(const vision::CameraConfig& camera, const vision::TagBundle& bundle);
  void set_camera(bool on) override;
  [[nodiscard]] std::vector<msgs::CameraFrame> take_camera(Timestamp now) override {
    return camera_out_.take(now);
  }

  /// Mounts the payload's thermal camera (thermal_camera.hpp) over the
  /// scenario's ground-temperature field. It captures at its rate while
  /// switched on (`set_payload`), each capture delivered at once.
  void attach_payload(const ThermalCameraParams& camera);
  void set_payload(bool on) override;
  [[nodiscard]] std::vector<msgs::ThermalImage> take_thermal(Timestamp now) override {
    return thermal_out_.take(now);
  }

  // Truth, for scoring and tests only.
  [[nodiscard]] const BodyState& state() const { return state_; }
  [[nodiscard]] BodyRates rates() const;
  [[nodiscard]] Eigen::Vector3d wind_W() const { return wind_.velocity_W(); }
  [[nodiscard]] double wind_direction_rad() const { return wind_.direction_rad(); }
  [[nodiscard]] const Battery& battery() const { return battery_; }
  [[nodiscard]] msgs::ChargerState charger_state() const { return charger_state_; }
  [[nodiscard]] bool resting() const { return resting_; }
  /// True while the feet rest on the charging surface with electrical contact.
  [[nodiscard]] bool charging_contact() const { return charging_contact_; }
  [[nodiscard]] const std::optional<CrashReport>& crash() const { return crash_; }
  /// The fault timeline (with the liftoff times it counts from).
  [[nodiscard]] const FaultTimeline& faults() const { return faults_; }
  /// Flight `flight` entered `phase` now: faults aimed at it start counting.
  void phase_started(FaultPhase phase, int flight) {
    faults_.on_phase(phase, flight, scheduler_.now());
  }
  /// How many times the vehicle has come to rest (landings) since the start.
  [[nodiscard]] int rest_count() const { return rest_count_; }
  [[nodiscard]] const ImuModel& imu() const { return imu_; }
  [[nodiscard]] const GpsModel& gps() const { return gps_; }
  [[nodiscard]] const Dynamics& dynamics() const { return dynamics_; }
  [[nodiscard]] const Scenario& scenario() const { return scenario_; }
  [[nodiscard]] const SimVehicle& vehicle() const { return vehicle_; }
  [[nodiscard]] const GeographicLib::LocalCartesian& geodetic_frame() const { return local_; }
  /// Total rotor revolutions since the start (what the RPM sensor counts).
  [[nodiscard]] const std::array<double, 4>& rotor_revolutions() const { return revolutions_; }
  /// The rest position of the vehicle on the pad centre at the start.
  [[nodiscard]] static BodyState resting_on_pad(const VehicleModel& m, const PadParams& pad,
                                                double gravity);

 private:
  void physics_tick(Timestamp t);
  void rest_update(double dt);
  void flight_update(Timestamp t, double dt);
  void check_contact(Timestamp t);
  void enter_rest(Timestamp t);
  void apply_faults(Timestamp t);
  [[nodiscard]] DynamicsInput input() const;
  [[nodiscard]] bool dropped(SensorId id, Timestamp t) const;
  [[nodiscard]] bool stuck(SensorId id, Timestamp t) const;

  /// Pushes a sample unless its sensor has dropped out; a stuck sensor repeats.
  template <class T>
  void deliver(SensorId id, T sample, std::optional<T>& last, Outbox<T>& out, double latency_s);
  void imu_tick(Timestamp t);
  void gps_tick(Timestamp t);
  void baro_tick(Timestamp t);
  void mag_tick(Timestamp t);
  void rpm_tick(Timestamp t);
  void power_tick(Timestamp t);
  void charger_tick(Timestamp t);
  void camera_tick(Timestamp t);
  void thermal_tick(Timestamp t);

  SimVehicle vehicle_;
  Scenario scenario_;
  Scheduler& scheduler_;
  SimTiming timing_;
  Dynamics dynamics_;
  FaultTimeline faults_;
  Rng rng_;
  WindField wind_;
  Battery battery_;
  ImuModel imu_;
  GpsModel gps_;
  BaroModel baro_;
  MagModel mag_;
  Rng dust_rng_;
  Rng power_rng_;
  GeographicLib::LocalCartesian local_;
  Eigen::Vector3d field_W_;

  BodyState state_;
  msgs::MotorCommand command_;
  Timestamp last_physics_;
  bool resting_ = true;
  bool charging_contact_ = false;
  msgs::ChargerState charger_state_ = msgs::ChargerState::kDisconnected;
  std::array<bool, 4> foot_contact_{};
  std::array<double, 4> revolutions_{};
  std::array<double, 4> revolutions_at_rpm_{};
  std::vector<bool> one_shot_done_;
  double drain_w_ = 0.0;  ///< load of an active power_drain fault [W]
  int liftoffs_ = 0;      ///< times B rose 1 m above the ground after a rest
  bool lifted_off_ = false;
  std::optional<CrashReport> crash_;
  bool nav_sensors_on_ = true;
  Scheduler::TaskId physics_task_ = 0;
  bool tasks_registered_ = false;
  int rest_count_ = 0;
  std::array<Scheduler::TaskId, 4> nav_tasks_{};

  Outbox<msgs::ImuSample> imu_out_;
  Outbox<msgs::GpsFix> gps_out_;
  Outbox<msgs::BaroSample> baro_out_;
  Outbox<msgs::MagSample> mag_out_;
  Outbox<msgs::RpmSample> rpm_out_;
  Outbox<msgs::BatteryStatus> battery_out_;
  Outbox<msgs::ChargerStatus> charger_out_;
  Outbox<msgs::CameraFrame> camera_out_;
  std::optional<vision::CameraConfig> camera_;
  std::unique_ptr<GroundScene> scene_;
  std::unique_ptr<CameraRenderer> renderer_;
  std::optional<Scheduler::TaskId> camera_task_;
  Outbox<msgs::ThermalImage> thermal_out_;
  std::unique_ptr<ThermalCamera> thermal_;
  std::optional<Scheduler::TaskId> thermal_task_;
  Rng illumination_rng_{0};
  double log_illumination_ = 0.0;
  Rng fault_rng_{0};  ///< draws of the random faults (vibration, multipath)
  // The gps_multipath fault: the current jump and when it ends [s].
  Eigen::Vector3d multipath_W_ = Eigen::Vector3d::Zero();
  double multipath_until_s_ = -1.0;
  bool battery_cut_ = false;  ///< the pack went flat in the air: the ESCs stop
  std::optional<msgs::ImuSample> last_imu_;
  std::optional<msgs::GpsFix> last_gps_;
  std::optional<msgs::BaroSample> last_baro_;
  std::optional<msgs::MagSample> last_mag_;
};

}  // namespace aerie::sim
