#pragma once
/// aerie's states and references (world ENU, body FLU; msgs) as the MAVLink
/// messages that carry them between a companion computer and its autopilot
/// (local NED, body FRD), and back. The conversion happens here, at the
/// edge, and nowhere else (geometry/frames.hpp).
///
/// SET_POSITION_TARGET_LOCAL_NED carries position, velocity, acceleration
/// and yaw, the combination PX4's OFFBOARD mode and ArduPilot's GUIDED mode
/// both follow (the velocity and acceleration as feed-forward); yaw rate is
/// marked ignored.

#include <optional>
#include <string>

#include "aerie/core/result.hpp"
#include "aerie/mavlink/codec.hpp"
#include "aerie/mavlink/messages.hpp"
#include "aerie/msgs/sensors.hpp"
#include "aerie/msgs/state_estimate.hpp"
#include "aerie/msgs/trajectory_point.hpp"

namespace aerie::mavlink {

/// MAV_FRAME_LOCAL_NED
inline constexpr uint8_t kFrameLocalNed = 1;

/// POSITION_TARGET_TYPEMASK bits: a set bit means "ignore this field".
namespace typemask {
inline constexpr uint16_t kX = 1, kY = 2, kZ = 4, kVx = 8, kVy = 16, kVz = 32, kAx = 64, kAy = 128,
                          kAz = 256, kForce = 512, kYaw = 1024, kYawRate = 2048;
inline constexpr uint16_t kPosition = kX | kY | kZ, kVelocity = kVx | kVy | kVz,
                          kAcceleration = kAx | kAy | kAz;
}  // namespace typemask

/// The reference as a setpoint: position, velocity, acceleration and yaw.
[[nodiscard]] SetPositionTargetLocalNed setpoint_of(const msgs::TrajectoryPoint& r,
                                                    uint32_t time_boot_ms, Endpoint target);

/// A setpoint as a reference at `t`. Only MAV_FRAME_LOCAL_NED and a position
/// (with or without velocity and acceleration, yaw or not) are followed;
/// anything else, and any field that is not finite, is refused with the reason.
/// Without a yaw, `hold_yaw` (the current heading) is kept.
[[nodiscard]] Result<msgs::TrajectoryPoint> reference_of(const LocalNedTarget& s, Timestamp t,
                                                         double hold_yaw);

/// The estimate as the autopilot reports it.
[[nodiscard]] LocalPositionNed local_position_of(const msgs::StateEstimate& e,
                                                 uint32_t time_boot_ms);
[[nodiscard]] AttitudeQuaternion attitude_of(const msgs::StateEstimate& e, uint32_t time_boot_ms);

/// The autopilot's report as an estimate at `t` (valid when both arrived and
/// are finite).
[[nodiscard]] msgs::StateEstimate estimate_of(const LocalPositionNed& p,
                                              const AttitudeQuaternion& q, Timestamp t);

/// The landing pad seen by the companion's vision at `t`, its centre `p_WP`
/// in W (ENU), as LANDING_TARGET for PX4's precision landing: MAV_FRAME_LOCAL_NED,
/// position_valid, LANDING_TARGET_TYPE_VISION_FIDUCIAL, `time_usec` on the
/// autopilot's clock (common.xml; PX4 takes only this frame).
[[nodiscard]] LandingTarget landing_target_of(const Eigen::Vector3d& p_WP, Timestamp t);

/// ODOMETRY (pose in MAV_FRAME_LOCAL_NED; velocity in MAV_FRAME_BODY_FRD or
/// MAV_FRAME_LOCAL_NED, as PX4 sends it) as an estimate in ENU/FLU at `t`;
/// other frames, a quality of -1 (invalid) or a field that is not finite give
/// an invalid estimate.
[[nodiscard]] msgs::StateEstimate estimate_of(const Odometry& o, Timestamp t);
/// The estimate as ODOMETRY, velocity in the body (MAV_FRAME_BODY_FRD).
[[nodiscard]] Odometry odometry_of(const msgs::StateEstimate& e, uint64_t time_usec);
/// HIGHRES_IMU's accelerometer and gyroscope (body FRD) as an IMU sample in
/// FLU at `t`; none when a value is not finite.
[[nodiscard]] std::optional<msgs::ImuSample> imu_of(const HighresImu& m, Timestamp t);
/// The sample as HIGHRES_IMU (accelerometer and gyroscope, FRD), stamped with its time.
[[nodiscard]] HighresImu highres_imu_of(const msgs::ImuSample& s);

}  // namespace aerie::mavlink
