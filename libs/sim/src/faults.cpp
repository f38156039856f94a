#include "aerie/sim/faults.hpp"

#include "aerie/core/duration_text.hpp"
#include "aerie/geometry/vector_params.hpp"

namespace aerie::sim {

using params::Bounds;

const Fault* FaultTimeline::active(FaultType type, Timestamp t) const {
  for (const Fault& f : faults_) {
    if (f.type == type && f.active(t)) return &f;
  }
  return nullptr;
}

const Fault* FaultTimeline::active(FaultType type, SensorId sensor, Timestamp t) const {
  for (const Fault& f : faults_) {
    if (f.type == type && f.sensor == sensor && f.active(t)) return &f;
  }
  return nullptr;
}

namespace {

SensorId read_sensor(const params::Reader& r) {
  const std::string s = r.choice("sensor", {"imu", "gps", "baro", "mag", "rpm", "power", "camera"});
  if (s == "imu") return SensorId::kImu;
  if (s == "gps") return SensorId::kGps;
  if (s == "baro") return SensorId::kBaro;
  if (s == "mag") return SensorId::kMag;
  if (s == "rpm") return SensorId::kRpm;
  if (s == "power") return SensorId::kPower;
  return SensorId::kCamera;
}

}  // namespace

// A fault's times lie within the longest run.
constexpr double kMaxFaultS = kMaxRunSeconds;

Fault read_fault(const params::Reader& r) {
  Fault f;
  const std::string type = r.choice("type", {"gps_outage",
                                             "gps_glitch",
                                             "sensor_dropout",
                                             "sensor_stuck",
                                             "mag_disturbance",
                                             "motor_degradation",
                                             "battery_capacity_loss",
                                             "wind_gust",
                                             "power_drain",
                                             "battery_resistance",
                                             "computer_reset",
                                             "motor_thrust_loss",
                                             "camera_exposure",
                                             "imu_bias_jump",
                                             "imu_vibration",
                                             "baro_drift",
                                             "gps_multipath",
                                             "storage_full",
                                             "link_down",
                                             "station_down"});
  f.at_s = r.number("at_s", Bounds::closed(0, kMaxFaultS));
  f.after_liftoff = static_cast<int>(r.integer_or("after_liftoff", 0, Bounds::closed(0, 1000000)));
  if (r.optional_text("phase")) {
    const std::string p =
        r.choice("phase", {"takeoff", "mission", "approach", "final_descent", "charging"});
    for (FaultPhase q : kFaultPhases) {
      if (to_string(q) == p) f.phase = q;
    }
    f.flight = static_cast<int>(r.integer_or("flight", 1, Bounds::closed(1, 1000000)));
    if (f.after_liftoff != 0) r.fail("phase", "give phase or after_liftoff, not both");
  }
  if (type != "battery_capacity_loss" && type != "computer_reset") {
    f.duration_s = r.number_or("duration_s", f.duration_s, Bounds::open_closed(0, kMaxFaultS));
  }
  if (type == "gps_outage") {
    f.type = FaultType::kGpsOutage;
  } else if (type == "gps_glitch") {
    f.type = FaultType::kGpsGlitch;
    f.vector = geometry::read_vector3(r, "offset_m");
  } else if (type == "sensor_dropout" || type == "sensor_stuck") {
    f.type = type == "sensor_dropout" ? FaultType::kSensorDropout : FaultType::kSensorStuck;
    f.sensor = read_sensor(r);
  } else if (type == "mag_disturbance") {
    f.type = FaultType::kMagDisturbance;
    f.vector = geometry::read_vector3(r, "field_ut");
  } else if (type == "motor_degradation") {
    f.type = FaultType::kMotorDegradation;
    f.motor = static_cast<int>(r.integer("motor", Bounds::closed(0, 3)));
    f.value = r.number("efficiency", Bounds::closed(0, 1));
  } else if (type == "battery_capacity_loss") {
    f.type = FaultType::kBatteryCapacityLoss;
    f.value = r.number("fraction", Bounds::open_closed(0, 1));
  } else if (type == "power_drain") {
    f.type = FaultType::kPowerDrain;
    f.value = r.number("power_w", Bounds::positive());
  } else if (type == "battery_resistance") {
    f.type = FaultType::kBatteryResistance;
    f.value = r.number("resistance_ohm", Bounds::positive());
  } else if (type == "computer_reset") {
    f.type = FaultType::kComputerReset;
  } else if (type == "motor_thrust_loss") {
    f.type = FaultType::kMotorThrustLoss;
    f.motor = static_cast<int>(r.integer("motor", Bounds::closed(0, 3)));
    f.value = r.number("fraction", Bounds::closed(0, 1));
  } else if (type == "camera_exposure") {
    f.type = FaultType::kCameraExposure;
    f.value = r.number("gain", Bounds::closed(1e-3, 1e3));
  } else if (type == "imu_bias_jump") {
    f.type = FaultType::kImuBiasJump;
    f.vector = geometry::read_vector3(r, "accel_mps2");
    f.gyro_jump_radps = geometry::read_vector3(r, "gyro_radps");
  } else if (type == "imu_vibration") {
    f.type = FaultType::kImuVibration;
    f.value = r.number("accel_rms_mps2", Bounds::closed(0, 100));
    f.gyro_rms_radps = r.number("gyro_rms_radps", Bounds::closed(0, 10));
  } else if (type == "baro_drift") {
    f.type = FaultType::kBaroDrift;
    f.value = r.number("rate_mps", Bounds::closed(-10, 10));
  } else if (type == "gps_multipath") {
    f.type = FaultType::kGpsMultipath;
    f.value = r.number("jump_m", Bounds::closed(0, 1000));
    f.interval_s = r.number("interval_s", Bounds::open_closed(0, kMaxFaultS));
    f.length_s = r.number("length_s", Bounds::open_closed(0, kMaxFaultS));
  } else if (type == "storage_full") {
    f.type = FaultType::kStorageFull;
  } else if (type == "link_down") {
    f.type = FaultType::kLinkDown;
  } else if (type == "station_down") {
    f.type = FaultType::kStationDown;
  } else {
    f.type = FaultType::kWindGust;
    f.vector = geometry::read_vector3(r, "velocity_mps");
  }
  r.finish();
  return f;
}

std::string_view to_string(FaultPhase p) {
  switch (p) {
    case FaultPhase::kNone:
      return "none";
    case FaultPhase::kTakeoff:
      return "takeoff";
    case FaultPhase::kMission:
      return "mission";
    case FaultPhase::kApproach:
      return "approach";
    case FaultPhase::kFinalDescent:
      return "final_descent";
    case FaultPhase::kCharging:
      return "charging";
  }
  return "?";
}

}  // namespace aerie::sim
