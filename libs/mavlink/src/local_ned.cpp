#include "aerie/mavlink/local_ned.hpp"

#include <cmath>

#include "aerie/geometry/frames.hpp"

namespace aerie::mavlink {

namespace g = geometry;
using Eigen::Vector3d;

namespace {

Vector3d vec(float x, float y, float z) {
  return {x, y, z};
}

// ENU yaw (counter-clockwise from east) and NED yaw (clockwise from north)
// are the same map both ways.
double swap_yaw(double yaw) {
  return g::wrap_angle(g::kPi / 2.0 - yaw);
}

}  // namespace

SetPositionTargetLocalNed setpoint_of(const msgs::TrajectoryPoint& r, uint32_t time_boot_ms,
                                      Endpoint target) {
  SetPositionTargetLocalNed s;
  s.time_boot_ms = time_boot_ms;
  s.target_system = target.system_id;
  s.target_component = target.component_id;
  s.coordinate_frame = kFrameLocalNed;
  s.type_mask = typemask::kYawRate;
  const Vector3d p = g::enu_to_ned(r.p_WB), v = g::enu_to_ned(r.v_WB), a = g::enu_to_ned(r.a_WB);
  s.x = static_cast<float>(p.x()), s.y = static_cast<float>(p.y()), s.z = static_cast<float>(p.z());
  s.vx = static_cast<float>(v.x()), s.vy = static_cast<float>(v.y()),
  s.vz = static_cast<float>(v.z());
  s.afx = static_cast<float>(a.x()), s.afy = static_cast<float>(a.y()),
  s.afz = static_cast<float>(a.z());
  s.yaw = static_cast<float>(swap_yaw(r.yaw));
  return s;
}

Result<msgs::TrajectoryPoint> reference_of(const LocalNedTarget& s, Timestamp t, double hold_yaw) {
  using namespace typemask;
  if (s.coordinate_frame != kFrameLocalNed) {
    return Error{"setpoint in frame " + std::to_string(s.coordinate_frame) +
                 ": only MAV_FRAME_LOCAL_NED (1) is followed"};
  }
  const uint16_t m = s.type_mask;
  if ((m & kPosition) != 0) return Error{"a setpoint without a position is not followed"};
  if ((m & kForce) != 0) return Error{"force setpoints are not followed"};
  const bool partial = [&] {
    const auto group = [&](uint16_t bits) { return (m & bits) != 0 && (m & bits) != bits; };
    return group(kVelocity) || group(kAcceleration);
  }();
  if (partial) return Error{"velocity and acceleration are followed on all three axes or none"};
  msgs::TrajectoryPoint r;
  r.t = t;
  r.p_WB = g::ned_to_enu(vec(s.x, s.y, s.z));
  if ((m & kVelocity) == 0) r.v_WB = g::ned_to_enu(vec(s.vx, s.vy, s.vz));
  if ((m & kAcceleration) == 0) r.a_WB = g::ned_to_enu(vec(s.afx, s.afy, s.afz));
  r.yaw = (m & kYaw) == 0 ? swap_yaw(s.yaw) : hold_yaw;
  if (!r.p_WB.allFinite() || !r.v_WB.allFinite() || !r.a_WB.allFinite() || !std::isfinite(r.yaw)) {
    return Error{"a setpoint with a field that is not finite is not followed"};
  }
  return r;
}

LocalPositionNed local_position_of(const msgs::StateEstimate& e, uint32_t time_boot_ms) {
  LocalPositionNed l;
  l.time_boot_ms = time_boot_ms;
  const Vector3d p = g::enu_to_ned(e.p_WB), v = g::enu_to_ned(e.v_WB);
  l.x = static_cast<float>(p.x()), l.y = static_cast<float>(p.y()), l.z = static_cast<float>(p.z());
  l.vx = static_cast<float>(v.x()), l.vy = static_cast<float>(v.y()),
  l.vz = static_cast<float>(v.z());
  return l;
}

AttitudeQuaternion attitude_of(const msgs::StateEstimate& e, uint32_t time_boot_ms) {
  AttitudeQuaternion a;
  a.time_boot_ms = time_boot_ms;
  const Eigen::Quaterniond q = g::enu_flu_to_ned_frd(e.q_WB);
  a.q1 = static_cast<float>(q.w()), a.q2 = static_cast<float>(q.x()),
  a.q3 = static_cast<float>(q.y()), a.q4 = static_cast<float>(q.z());
  const Vector3d w = g::flu_to_frd(e.w_WB_B);
  a.rollspeed = static_cast<float>(w.x()), a.pitchspeed = static_cast<float>(w.y()),
  a.yawspeed = static_cast<float>(w.z());
  return a;
}

msgs::StateEstimate estimate_of(const LocalPositionNed& p, const AttitudeQuaternion& q,
                                Timestamp t) {
  msgs::StateEstimate e;
  e.t = t;
  e.p_WB = g::ned_to_enu(vec(p.x, p.y, p.z));
  e.v_WB = g::ned_to_enu(vec(p.vx, p.vy, p.vz));
  const Eigen::Quaterniond q_NED_FRD(q.q1, q.q2, q.q3, q.q4);
  const bool finite_q = std::isfinite(q.q1) && std::isfinite(q.q2) && std::isfinite(q.q3) &&
                        std::isfinite(q.q4) && q_NED_FRD.norm() > 0.5;
  e.q_WB = finite_q ? g::ned_frd_to_enu_flu(q_NED_FRD) : Eigen::Quaterniond::Identity();
  e.w_WB_B = g::frd_to_flu(vec(q.rollspeed, q.pitchspeed, q.yawspeed));
  e.valid = finite_q && e.p_WB.allFinite() && e.v_WB.allFinite() && e.w_WB_B.allFinite();
  return e;
}

LandingTarget landing_target_of(const Eigen::Vector3d& p_WP, Timestamp t) {
  constexpr uint8_t kTypeVisionFiducial = 3;  // LANDING_TARGET_TYPE_VISION_FIDUCIAL
  LandingTarget m;
  m.time_usec = static_cast<uint64_t>(std::max<int64_t>(0, t.ns() / 1000));
  m.frame = kFrameLocalNed;
  const Eigen::Vector3d p = g::enu_to_ned(p_WP);
  m.x = static_cast<float>(p.x());
  m.y = static_cast<float>(p.y());
  m.z = static_cast<float>(p.z());
  m.type = kTypeVisionFiducial;
  m.position_valid = 1;
  return m;
}

namespace {
constexpr uint8_t kFrameBodyFrd = 12;  // MAV_FRAME_BODY_FRD
}  // namespace

msgs::StateEstimate estimate_of(const Odometry& o, Timestamp t) {
  msgs::StateEstimate e;
  e.t = t;
  const Eigen::Quaterniond q_NED_FRD(o.q[0], o.q[1], o.q[2], o.q[3]);
  const bool finite_q = q_NED_FRD.coeffs().allFinite() && q_NED_FRD.norm() > 0.5;
  const bool frames = o.frame_id == kFrameLocalNed &&
                      (o.child_frame_id == kFrameBodyFrd || o.child_frame_id == kFrameLocalNed);
  if (!finite_q || !frames || o.quality == -1) return e;
  const Eigen::Quaterniond q = q_NED_FRD.normalized();
  e.p_WB = g::ned_to_enu(vec(o.x, o.y, o.z));
  const Eigen::Vector3d v = vec(o.vx, o.vy, o.vz);
  e.v_WB = g::ned_to_enu(o.child_frame_id == kFrameBodyFrd ? Eigen::Vector3d(q * v) : v);
  e.q_WB = g::ned_frd_to_enu_flu(q);
  e.w_WB_B = g::frd_to_flu(vec(o.rollspeed, o.pitchspeed, o.yawspeed));
  e.valid = e.p_WB.allFinite() && e.v_WB.allFinite() && e.w_WB_B.allFinite();
  return e;
}

Odometry odometry_of(const msgs::StateEstimate& e, uint64_t time_usec) {
  Odometry o;
  o.time_usec = time_usec;
  o.frame_id = kFrameLocalNed;
  o.child_frame_id = kFrameBodyFrd;
  const Eigen::Vector3d p = g::enu_to_ned(e.p_WB);
  const Eigen::Quaterniond q = g::enu_flu_to_ned_frd(e.q_WB);
  const Eigen::Vector3d v_FRD = q.conjugate() * g::enu_to_ned(e.v_WB);
  const Eigen::Vector3d w = g::flu_to_frd(e.w_WB_B);
  o.x = static_cast<float>(p.x()), o.y = static_cast<float>(p.y()), o.z = static_cast<float>(p.z());
  o.q = {static_cast<float>(q.w()), static_cast<float>(q.x()), static_cast<float>(q.y()),
         static_cast<float>(q.z())};
  o.vx = static_cast<float>(v_FRD.x()), o.vy = static_cast<float>(v_FRD.y());
  o.vz = static_cast<float>(v_FRD.z());
  o.rollspeed = static_cast<float>(w.x()), o.pitchspeed = static_cast<float>(w.y());
  o.yawspeed = static_cast<float>(w.z());
  o.quality = e.valid ? 100 : -1;
  return o;
}

std::optional<msgs::ImuSample> imu_of(const HighresImu& m, Timestamp t) {
  msgs::ImuSample s;
  s.t = t;
  s.f_B = g::frd_to_flu(vec(m.xacc, m.yacc, m.zacc));
  s.w_B = g::frd_to_flu(vec(m.xgyro, m.ygyro, m.zgyro));
  if (!s.f_B.allFinite() || !s.w_B.allFinite()) return std::nullopt;
  return s;
}

HighresImu highres_imu_of(const msgs::ImuSample& s) {
  constexpr uint16_t kAccelAndGyro = 0x3F;  // HIGHRES_IMU_UPDATED_XACC .. _ZGYRO
  HighresImu m;
  m.time_usec = static_cast<uint64_t>(std::max<int64_t>(0, s.t.ns() / 1000));
  const Eigen::Vector3d f = g::flu_to_frd(s.f_B), w = g::flu_to_frd(s.w_B);
  m.xacc = static_cast<float>(f.x()), m.yacc = static_cast<float>(f.y());
  m.zacc = static_cast<float>(f.z());
  m.xgyro = static_cast<float>(w.x()), m.ygyro = static_cast<float>(w.y());
  m.zgyro = static_cast<float>(w.z());
  m.fields_updated = kAccelAndGyro;
  return m;
}

}  // namespace aerie::mavlink
