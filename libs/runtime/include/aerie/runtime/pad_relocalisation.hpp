#pragma once
/// Re-localisation on the landing pad (paper §4.2, last paragraph): the pad
/// seen by the camera corrects the GPS drift. One call per camera frame with
/// a pad measurement; it belongs to whatever wires the vision to the
/// estimator (the SITL autonomy run here, the vehicle's own process on a
/// real one).

#include "aerie/estimation/estimator.hpp"
#include "aerie/geometry/pose.hpp"
#include "aerie/vision/pad_filter.hpp"

namespace aerie::runtime {

/// `m` put the pad at m.p_WP using the vehicle pose `T_WB` of the frame's
/// time; the pad really is at `surveyed_p_WP`, so the vehicle was where that
/// pose says, shifted by the difference. Fused into `est` as a position fix
/// (at the frame's time) whose noise is the measurement's position
/// covariance plus the filter's tilt variance times the squared
/// pad-to-vehicle distance (the attitude error turns that offset); the
/// estimator's GPS error state takes up what the receiver is off by.
/// `pad_filter` measures the pad from the vehicle's estimate, so it is moved
/// by the correction the fix made.
void relocalise_on_pad(estimation::Estimator& est, vision::PadFilter& pad_filter,
                       const Eigen::Vector3d& surveyed_p_WP, const geometry::Pose& T_WB,
                       const vision::PadMeasurement& m);

}  // namespace aerie::runtime
