#pragma once
/// The velocity blend: the transfer piece that changes velocity from v1 to v2
/// with zero acceleration, jerk and snap at both ends (paper §5, the fillets of
/// a mission trajectory). If it starts at A and ends at A + T (v1 + v2) / 2,
/// the fully constrained 9th-order solution is exactly
///
///   p(t) = A + T [ v1 (s - I(s)) + v2 I(s) ],   s = t / T,
///
/// where S(s) = 35 s^4 - 84 s^5 + 70 s^6 - 20 s^7 is the smooth step and I its
/// integral. Its velocity is a convex combination of v1 and v2 (so the speed
/// never exceeds the larger of the two), its acceleration is (v2 - v1) S'(s)/T,
/// and its whole shape scales linearly with T. That gives the planner closed
/// forms for the limits and for how far a corner is cut.

#include <Eigen/Core>

#include "aerie/guidance/limits.hpp"

namespace aerie::guidance {

/// Peak of S'(s) (at s = 1/2) and of |S''(s)| (at s = 1/2 +- sqrt(1/20)).
inline constexpr double kBlendPeakAccelFactor = 35.0 / 16.0;
inline constexpr double kBlendPeakJerkFactor = 7.5131884201;  // 840 sqrt(1/20) / 25

/// The shortest blend duration from v1 to v2 that keeps acceleration, jerk and
/// thrust tilt within `limits` [s] (0 when v1 == v2).
[[nodiscard]] double blend_min_duration(const Eigen::Vector3d& v1, const Eigen::Vector3d& v2,
                                        const VehicleLimits& limits);

/// The blend duration the planner aims for: peak acceleration and jerk at (or
/// below) the planner's nominal values [s].
[[nodiscard]] double blend_nominal_duration(const Eigen::Vector3d& v1, const Eigen::Vector3d& v2,
                                            const PlannerParams& planner);

/// A corner blend centred on a waypoint w (starting at w - v1 T/2, ending at
/// w + v2 T/2) passes the waypoint at a closest distance of T times this [m/s].
[[nodiscard]] double blend_corner_offset_rate(const Eigen::Vector3d& v1, const Eigen::Vector3d& v2);

}  // namespace aerie::guidance
