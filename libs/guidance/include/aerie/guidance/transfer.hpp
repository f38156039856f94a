#pragma once
/// Transfer trajectories (paper §5, "segment 1"): one piece that interpolates
/// every derivative up to snap between two arbitrary states in a fixed time,
/// and the helper that picks the shortest time the vehicle can fly it in.

#include "aerie/core/result.hpp"
#include "aerie/guidance/limits.hpp"
#include "aerie/guidance/trajectory.hpp"

namespace aerie::guidance {

/// A single-piece trajectory from `from` to `to` over T seconds, fully
/// constrained at both ends (p, v, a, j, s per axis; yaw, yaw rate and yaw
/// acceleration, with jerk and snap of yaw zero). Yaw turns the short way.
[[nodiscard]] Trajectory make_transfer(const msgs::TrajectoryPoint& from,
                                       const msgs::TrajectoryPoint& to, double T);

/// Peak values of a trajectory, sampled every `dt` seconds and at every joint.
struct TrajectoryStats {
  double duration_s = 0.0;
  double length_m = 0.0;  ///< path length (integral of speed)
  double max_speed_mps = 0.0;
  double max_accel_mps2 = 0.0;
  double max_jerk_mps3 = 0.0;
  double max_tilt_rad = 0.0;  ///< of the thrust vector a + g e_z from vertical
  double max_yaw_rate_radps = 0.0;
};
[[nodiscard]] TrajectoryStats measure(const Trajectory& traj, double dt = 0.01);

/// OK when every peak of `stats` is within `limits`; otherwise names the first
/// limit exceeded and by how much.
[[nodiscard]] Status check_limits(const TrajectoryStats& stats, const VehicleLimits& limits);

/// The shortest duration T for which `make_transfer(from, to, T)` respects
/// every limit (checked on a dense sampling, to `tolerance_s`). Fails when no
/// T up to `max_duration_s` does.
[[nodiscard]] Result<double> min_transfer_duration(const msgs::TrajectoryPoint& from,
                                                   const msgs::TrajectoryPoint& to,
                                                   const VehicleLimits& limits,
                                                   double max_duration_s = 600.0,
                                                   double tolerance_s = 1e-3);

}  // namespace aerie::guidance
