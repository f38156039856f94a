#pragma once
/// The MAVLink messages aerie sends or reads, as plain values. Each lists its
/// fields as the message definition in the MAVLink repository's
/// message_definitions/v1.0/common.xml does (HEARTBEAT: minimal.xml): same
/// order, names and types, with `extensions()` where the definition has
/// `<extensions/>`. wire.hpp derives everything else from that list; the
/// tests check the CRC_EXTRA it gives against the published values.
/// Units and frames are the definitions' own (NED, metres, radians, ...).

#include <array>
#include <cstdint>
#include <string_view>
#include <variant>

namespace aerie::mavlink {

struct Heartbeat {
  static constexpr uint32_t kId = 0;
  static constexpr std::string_view kName = "HEARTBEAT";
  uint8_t type = 0;       // MAV_TYPE
  uint8_t autopilot = 0;  // MAV_AUTOPILOT
  uint8_t base_mode = 0;  // MAV_MODE_FLAG bits
  uint32_t custom_mode = 0;
  uint8_t system_status = 0;  // MAV_STATE
  uint8_t mavlink_version = 3;
  template <class M, class V>
  static constexpr void describe(M& m, V& v) {
    v(m.type, "type");
    v(m.autopilot, "autopilot");
    v(m.base_mode, "base_mode");
    v(m.custom_mode, "custom_mode");
    v(m.system_status, "system_status");
    v(m.mavlink_version, "mavlink_version");
  }
};

struct GpsRawInt {
  static constexpr uint32_t kId = 24;
  static constexpr std::string_view kName = "GPS_RAW_INT";
  uint64_t time_usec = 0;
  uint8_t fix_type = 0;  // GPS_FIX_TYPE
  int32_t lat = 0;       // degE7
  int32_t lon = 0;       // degE7
  int32_t alt = 0;       // mm, MSL
  uint16_t eph = UINT16_MAX;
  uint16_t epv = UINT16_MAX;
  uint16_t vel = UINT16_MAX;  // cm/s
  uint16_t cog = UINT16_MAX;  // cdeg
  uint8_t satellites_visible = UINT8_MAX;
  int32_t alt_ellipsoid = 0;  // mm
  uint32_t h_acc = 0;         // mm
  uint32_t v_acc = 0;         // mm
  uint32_t vel_acc = 0;       // mm/s
  uint32_t hdg_acc = 0;       // degE5
  uint16_t yaw = 0;           // cdeg
  template <class M, class V>
  static constexpr void describe(M& m, V& v) {
    v(m.time_usec, "time_usec");
    v(m.fix_type, "fix_type");
    v(m.lat, "lat");
    v(m.lon, "lon");
    v(m.alt, "alt");
    v(m.eph, "eph");
    v(m.epv, "epv");
    v(m.vel, "vel");
    v(m.cog, "cog");
    v(m.satellites_visible, "satellites_visible");
    v.extensions();
    v(m.alt_ellipsoid, "alt_ellipsoid");
    v(m.h_acc, "h_acc");
    v(m.v_acc, "v_acc");
    v(m.vel_acc, "vel_acc");
    v(m.hdg_acc, "hdg_acc");
    v(m.yaw, "yaw");
  }
};

struct AttitudeQuaternion {
  static constexpr uint32_t kId = 31;
  static constexpr std::string_view kName = "ATTITUDE_QUATERNION";
  uint32_t time_boot_ms = 0;
  float q1 = 1, q2 = 0, q3 = 0, q4 = 0;               // w, x, y, z: body FRD to local NED
  float rollspeed = 0, pitchspeed = 0, yawspeed = 0;  // rad/s
  std::array<float, 4> repr_offset_q{};
  template <class M, class V>
  static constexpr void describe(M& m, V& v) {
    v(m.time_boot_ms, "time_boot_ms");
    v(m.q1, "q1");
    v(m.q2, "q2");
    v(m.q3, "q3");
    v(m.q4, "q4");
    v(m.rollspeed, "rollspeed");
    v(m.pitchspeed, "pitchspeed");
    v(m.yawspeed, "yawspeed");
    v.extensions();
    v(m.repr_offset_q, "repr_offset_q");
  }
};

struct LocalPositionNed {
  static constexpr uint32_t kId = 32;
  static constexpr std::string_view kName = "LOCAL_POSITION_NED";
  uint32_t time_boot_ms = 0;
  float x = 0, y = 0, z = 0;     // m
  float vx = 0, vy = 0, vz = 0;  // m/s
  template <class M, class V>
  static constexpr void describe(M& m, V& v) {
    v(m.time_boot_ms, "time_boot_ms");
    v(m.x, "x");
    v(m.y, "y");
    v(m.z, "z");
    v(m.vx, "vx");
    v(m.vy, "vy");
    v(m.vz, "vz");
  }
};

struct CommandLong {
  static constexpr uint32_t kId = 76;
  static constexpr std::string_view kName = "COMMAND_LONG";
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  uint16_t command = 0;  // MAV_CMD
  uint8_t confirmation = 0;
  float param1 = 0, param2 = 0, param3 = 0, param4 = 0, param5 = 0, param6 = 0, param7 = 0;
  template <class M, class V>
  static constexpr void describe(M& m, V& v) {
    v(m.target_system, "target_system");
    v(m.target_component, "target_component");
    v(m.command, "command");
    v(m.confirmation, "confirmation");
    v(m.param1, "param1");
    v(m.param2, "param2");
    v(m.param3, "param3");
    v(m.param4, "param4");
    v(m.param5, "param5");
    v(m.param6, "param6");
    v(m.param7, "param7");
  }
};

struct CommandAck {
  static constexpr uint32_t kId = 77;
  static constexpr std::string_view kName = "COMMAND_ACK";
  uint16_t command = 0;
  uint8_t result = 0;  // MAV_RESULT
  uint8_t progress = 0;
  int32_t result_param2 = 0;
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  template <class M, class V>
  static constexpr void describe(M& m, V& v) {
    v(m.command, "command");
    v(m.result, "result");
    v.extensions();
    v(m.progress, "progress");
    v(m.result_param2, "result_param2");
    v(m.target_system, "target_system");
    v(m.target_component, "target_component");
  }
};

/// SET_POSITION_TARGET_LOCAL_NED and POSITION_TARGET_LOCAL_NED share these.
struct LocalNedTarget {
  uint32_t time_boot_ms = 0;
  uint16_t type_mask = 0;           // POSITION_TARGET_TYPEMASK: set bits are ignored
  uint8_t coordinate_frame = 1;     // MAV_FRAME_LOCAL_NED
  float x = 0, y = 0, z = 0;        // m
  float vx = 0, vy = 0, vz = 0;     // m/s
  float afx = 0, afy = 0, afz = 0;  // m/s^2
  float yaw = 0;                    // rad
  float yaw_rate = 0;               // rad/s
  template <class M, class V>
  static constexpr void describe_setpoint(M& m, V& v) {
    v(m.x, "x");
    v(m.y, "y");
    v(m.z, "z");
    v(m.vx, "vx");
    v(m.vy, "vy");
    v(m.vz, "vz");
    v(m.afx, "afx");
    v(m.afy, "afy");
    v(m.afz, "afz");
    v(m.yaw, "yaw");
    v(m.yaw_rate, "yaw_rate");
  }
};

struct SetPositionTargetLocalNed : LocalNedTarget {
  static constexpr uint32_t kId = 84;
  static constexpr std::string_view kName = "SET_POSITION_TARGET_LOCAL_NED";
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  template <class M, class V>
  static constexpr void describe(M& m, V& v) {
    v(m.time_boot_ms, "time_boot_ms");
    v(m.target_system, "target_system");
    v(m.target_component, "target_component");
    v(m.coordinate_frame, "coordinate_frame");
    v(m.type_mask, "type_mask");
    describe_setpoint(m, v);
  }
};

struct PositionTargetLocalNed : LocalNedTarget {
  static constexpr uint32_t kId = 85;
  static constexpr std::string_view kName = "POSITION_TARGET_LOCAL_NED";
  template <class M, class V>
  static constexpr void describe(M& m, V& v) {
    v(m.time_boot_ms, "time_boot_ms");
    v(m.coordinate_frame, "coordinate_frame");
    v(m.type_mask, "type_mask");
    describe_setpoint(m, v);
  }
};

struct HighresImu {
  static constexpr uint32_t kId = 105;
  static constexpr std::string_view kName = "HIGHRES_IMU";
  uint64_t time_usec = 0;
  float xacc = 0, yacc = 0, zacc = 0;     // m/s^2, body FRD
  float xgyro = 0, ygyro = 0, zgyro = 0;  // rad/s
  float xmag = 0, ymag = 0, zmag = 0;     // gauss
  float abs_pressure = 0;                 // hPa
  float diff_pressure = 0;                // hPa
  float pressure_alt = 0;                 // m
  float temperature = 0;                  // degC
  uint16_t fields_updated = 0;            // HIGHRES_IMU_UPDATED_FLAGS
  uint8_t id = 0;
  template <class M, class V>
  static constexpr void describe(M& m, V& v) {
    v(m.time_usec, "time_usec");
    v(m.xacc, "xacc");
    v(m.yacc, "yacc");
    v(m.zacc, "zacc");
    v(m.xgyro, "xgyro");
    v(m.ygyro, "ygyro");
    v(m.zgyro, "zgyro");
    v(m.xmag, "xmag");
    v(m.ymag, "ymag");
    v(m.zmag, "zmag");
    v(m.abs_pressure, "abs_pressure");
    v(m.diff_pressure, "diff_pressure");
    v(m.pressure_alt, "pressure_alt");
    v(m.temperature, "temperature");
    v(m.fields_updated, "fields_updated");
    v.extensions();
    v(m.id, "id");
  }
};

struct BatteryStatus {
  static constexpr uint32_t kId = 147;
  static constexpr std::string_view kName = "BATTERY_STATUS";
  uint8_t id = 0;
  uint8_t battery_function = 0;     // MAV_BATTERY_FUNCTION
  uint8_t type = 0;                 // MAV_BATTERY_TYPE
  int16_t temperature = INT16_MAX;  // cdegC
  std::array<uint16_t, 10> voltages{UINT16_MAX, UINT16_MAX, UINT16_MAX, UINT16_MAX, UINT16_MAX,
                                    UINT16_MAX, UINT16_MAX, UINT16_MAX, UINT16_MAX, UINT16_MAX};
  int16_t current_battery = -1;   // cA
  int32_t current_consumed = -1;  // mAh
  int32_t energy_consumed = -1;   // hJ
  int8_t battery_remaining = -1;  // %
  int32_t time_remaining = 0;     // s
  uint8_t charge_state = 0;       // MAV_BATTERY_CHARGE_STATE
  std::array<uint16_t, 4> voltages_ext{};
  uint8_t mode = 0;
  uint32_t fault_bitmask = 0;
  template <class M, class V>
  static constexpr void describe(M& m, V& v) {
    v(m.id, "id");
    v(m.battery_function, "battery_function");
    v(m.type, "type");
    v(m.temperature, "temperature");
    v(m.voltages, "voltages");
    v(m.current_battery, "current_battery");
    v(m.current_consumed, "current_consumed");
    v(m.energy_consumed, "energy_consumed");
    v(m.battery_remaining, "battery_remaining");
    v.extensions();
    v(m.time_remaining, "time_remaining");
    v(m.charge_state, "charge_state");
    v(m.voltages_ext, "voltages_ext");
    v(m.mode, "mode");
    v(m.fault_bitmask, "fault_bitmask");
  }
};

struct LandingTarget {
  static constexpr uint32_t kId = 149;
  static constexpr std::string_view kName = "LANDING_TARGET";
  uint64_t time_usec = 0;
  uint8_t target_num = 0;
  uint8_t frame = 1;               // MAV_FRAME of x, y, z
  float angle_x = 0, angle_y = 0;  // rad
  float distance = 0;              // m
  float size_x = 0, size_y = 0;    // rad
  float x = 0, y = 0, z = 0;       // m
  std::array<float, 4> q{1, 0, 0, 0};
  uint8_t type = 0;  // LANDING_TARGET_TYPE
  uint8_t position_valid = 0;
  template <class M, class V>
  static constexpr void describe(M& m, V& v) {
    v(m.time_usec, "time_usec");
    v(m.target_num, "target_num");
    v(m.frame, "frame");
    v(m.angle_x, "angle_x");
    v(m.angle_y, "angle_y");
    v(m.distance, "distance");
    v(m.size_x, "size_x");
    v(m.size_y, "size_y");
    v.extensions();
    v(m.x, "x");
    v(m.y, "y");
    v(m.z, "z");
    v(m.q, "q");
    v(m.type, "type");
    v(m.position_valid, "position_valid");
  }
};

struct ExtendedSysState {
  static constexpr uint32_t kId = 245;
  static constexpr std::string_view kName = "EXTENDED_SYS_STATE";
  uint8_t vtol_state = 0;    // MAV_VTOL_STATE
  uint8_t landed_state = 0;  // MAV_LANDED_STATE
  template <class M, class V>
  static constexpr void describe(M& m, V& v) {
    v(m.vtol_state, "vtol_state");
    v(m.landed_state, "landed_state");
  }
};

struct StatusText {
  static constexpr uint32_t kId = 253;
  static constexpr std::string_view kName = "STATUSTEXT";
  uint8_t severity = 6;         // MAV_SEVERITY (6: info)
  std::array<char, 50> text{};  // not NUL-terminated when 50 long
  uint16_t id = 0;
  uint8_t chunk_seq = 0;
  template <class M, class V>
  static constexpr void describe(M& m, V& v) {
    v(m.severity, "severity");
    v(m.text, "text");
    v.extensions();
    v(m.id, "id");
    v(m.chunk_seq, "chunk_seq");
  }
};

struct Odometry {
  static constexpr uint32_t kId = 331;
  static constexpr std::string_view kName = "ODOMETRY";
  uint64_t time_usec = 0;
  uint8_t frame_id = 0;        // MAV_FRAME of the pose
  uint8_t child_frame_id = 0;  // MAV_FRAME of the velocity
  float x = 0, y = 0, z = 0;
  std::array<float, 4> q{1, 0, 0, 0};
  float vx = 0, vy = 0, vz = 0;
  float rollspeed = 0, pitchspeed = 0, yawspeed = 0;
  std::array<float, 21> pose_covariance{};
  std::array<float, 21> velocity_covariance{};
  uint8_t reset_counter = 0;
  uint8_t estimator_type = 0;  // MAV_ESTIMATOR_TYPE
  int8_t quality = 0;          // %, 0: unknown; -1: invalid
  template <class M, class V>
  static constexpr void describe(M& m, V& v) {
    v(m.time_usec, "time_usec");
    v(m.frame_id, "frame_id");
    v(m.child_frame_id, "child_frame_id");
    v(m.x, "x");
    v(m.y, "y");
    v(m.z, "z");
    v(m.q, "q");
    v(m.vx, "vx");
    v(m.vy, "vy");
    v(m.vz, "vz");
    v(m.rollspeed, "rollspeed");
    v(m.pitchspeed, "pitchspeed");
    v(m.yawspeed, "yawspeed");
    v(m.pose_covariance, "pose_covariance");
    v(m.velocity_covariance, "velocity_covariance");
    v.extensions();
    v(m.reset_counter, "reset_counter");
    v(m.estimator_type, "estimator_type");
    v(m.quality, "quality");
  }
};

/// Every message the codec knows.
using Message =
    std::variant<Heartbeat, GpsRawInt, AttitudeQuaternion, LocalPositionNed, CommandLong,
                 CommandAck, SetPositionTargetLocalNed, PositionTargetLocalNed, HighresImu,
                 BatteryStatus, LandingTarget, ExtendedSysState, StatusText, Odometry>;

}  // namespace aerie::mavlink
