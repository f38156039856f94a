#include "aerie/guidance/transfer.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "aerie/geometry/rotation.hpp"

namespace aerie::guidance {

using geometry::kGravity;
using msgs::TrajectoryPoint;

Trajectory make_transfer(const TrajectoryPoint& from, const TrajectoryPoint& to, double T) {
  std::array<Polynomial9, 4> ch;
  for (int i = 0; i < 3; ++i) {
    ch[i] = Polynomial9::fully_constrained(
        {from.p_WB[i], from.v_WB[i], from.a_WB[i], from.j_WB[i], from.s_WB[i]},
        {to.p_WB[i], to.v_WB[i], to.a_WB[i], to.j_WB[i], to.s_WB[i]}, T);
  }
  const double yaw_end = from.yaw + geometry::wrap_angle(to.yaw - from.yaw);
  ch[3] = Polynomial9::fully_constrained({from.yaw, from.yaw_rate, from.yaw_accel, 0, 0},
                                         {yaw_end, to.yaw_rate, to.yaw_accel, 0, 0}, T);
  Trajectory traj;
  traj.append(ch, PieceKind::kTransfer);
  return traj;
}

namespace {

// The quantities whose peaks are limited, in the order of kQuantities.
constexpr int kQuantities = 5;
std::array<double, kQuantities> quantities(const TrajectoryPoint& p) {
  const Eigen::Vector3d thrust = p.a_WB + Eigen::Vector3d(0, 0, kGravity);
  return {p.v_WB.norm(), p.a_WB.norm(), p.j_WB.norm(), geometry::tilt_of_thrust(thrust),
          std::abs(p.yaw_rate)};
}

}  // namespace

TrajectoryStats measure(const Trajectory& traj, double dt) {
  TrajectoryStats s;
  s.duration_s = traj.duration();
  std::array<double, kQuantities> peak{};
  std::vector<std::array<double, kQuantities>> q;
  for (const Piece& piece : traj.pieces()) {
    const double T = piece.duration();
    const int n = std::max(4, static_cast<int>(std::ceil(T / dt)));
    const double h = T / n;
    q.resize(n + 1);
    for (int i = 0; i <= n; ++i) {
      const TrajectoryPoint p = Trajectory::evaluate(piece, h * i);
      q[i] = quantities(p);
      if (i > 0) s.length_m += 0.5 * (q[i][0] + q[i - 1][0]) * h;  // trapezoid rule
    }
    // Each sampled maximum is refined at the vertex of the parabola through it
    // and its neighbours, so peaks between samples are not missed.
    for (int k = 0; k < kQuantities; ++k) {
      int best = 0;
      for (int i = 1; i <= n; ++i) {
        if (q[i][k] > q[best][k]) best = i;
      }
      peak[k] = std::max(peak[k], q[best][k]);
      if (best == 0 || best == n) continue;
      const double y0 = q[best - 1][k], y1 = q[best][k], y2 = q[best + 1][k];
      const double denom = y0 - 2.0 * y1 + y2;
      if (denom >= 0.0) continue;
      const double offset = std::clamp(0.5 * (y0 - y2) / denom, -1.0, 1.0);
      const TrajectoryPoint p = Trajectory::evaluate(piece, h * (best + offset));
      peak[k] = std::max(peak[k], quantities(p)[k]);
    }
  }
  s.max_speed_mps = peak[0];
  s.max_accel_mps2 = peak[1];
  s.max_jerk_mps3 = peak[2];
  s.max_tilt_rad = peak[3];
  s.max_yaw_rate_radps = peak[4];
  return s;
}

Status check_limits(const TrajectoryStats& s, const VehicleLimits& l) {
  auto over = [](const char* what, double value, double limit, const char* unit) {
    std::ostringstream os;
    os << what << " reaches " << value << " " << unit << ", above the vehicle limit of " << limit
       << " " << unit;
    return Status(Error{os.str()});
  };
  // A relative slack of 1e-9 absorbs rounding in trajectories planned exactly at a limit.
  constexpr double kSlack = 1.0 + 1e-9;
  if (s.max_speed_mps > l.max_speed_mps * kSlack) {
    return over("speed", s.max_speed_mps, l.max_speed_mps, "m/s");
  }
  if (s.max_accel_mps2 > l.max_accel_mps2 * kSlack) {
    return over("acceleration", s.max_accel_mps2, l.max_accel_mps2, "m/s^2");
  }
  if (s.max_jerk_mps3 > l.max_jerk_mps3 * kSlack) {
    return over("jerk", s.max_jerk_mps3, l.max_jerk_mps3, "m/s^3");
  }
  if (s.max_tilt_rad > l.max_tilt_rad * kSlack) {
    return over("tilt", geometry::rad_to_deg(s.max_tilt_rad), geometry::rad_to_deg(l.max_tilt_rad),
                "deg");
  }
  if (s.max_yaw_rate_radps > l.max_yaw_rate_radps * kSlack) {
    return over("yaw rate", geometry::rad_to_deg(s.max_yaw_rate_radps),
                geometry::rad_to_deg(l.max_yaw_rate_radps), "deg/s");
  }
  return {};
}

Result<double> min_transfer_duration(const TrajectoryPoint& from, const TrajectoryPoint& to,
                                     const VehicleLimits& limits, double max_duration_s,
                                     double tolerance_s) {
  auto feasible = [&](double T) {
    const Trajectory traj = make_transfer(from, to, T);
    return check_limits(measure(traj, T / 256.0), limits).ok();
  };
  // No trajectory can be shorter than the distance at top speed or the turn at
  // top yaw rate; scan up from there, then bisect the first feasible bracket.
  const double dist = (to.p_WB - from.p_WB).norm();
  const double turn = std::abs(geometry::wrap_angle(to.yaw - from.yaw));
  double hi = std::max({dist / limits.max_speed_mps, turn / limits.max_yaw_rate_radps, 0.05});
  double lo = 0.0;
  while (!feasible(hi)) {
    lo = hi;
    hi *= 1.25;
    if (hi > max_duration_s) {
      return Error{"no transfer duration up to " + std::to_string(max_duration_s) +
                   " s respects the vehicle limits"};
    }
  }
  while (hi - lo > tolerance_s) {
    const double mid = 0.5 * (lo + hi);
    (feasible(mid) ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace aerie::guidance
