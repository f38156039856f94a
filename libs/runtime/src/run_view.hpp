#pragma once
// What a RunObserver is given of a run (internal to autonomy_run.cpp and
// fly.cpp): the run's layout, and each tick's and frame's values, copied out
// of the simulator and the onboard software.

#include "aerie/guidance/trajectory.hpp"
#include "aerie/runtime/onboard.hpp"
#include "aerie/runtime/run_observer.hpp"
#include "aerie/runtime/vehicle_config.hpp"
#include "aerie/sim/simulator.hpp"

namespace aerie::runtime::detail {

/// The world's part of the layout (the true pad, the geodetic origin) and of
/// a tick (the truth: pose, pack, wind, rotors), shared by `aerie sim` and
/// `aerie fly`.
void world_setup(RunSetup& s, const sim::Scenario& scenario, const estimation::Site& site);
void world_tick(RunTick& k, Timestamp t, const sim::Simulator& sim);
/// The fix `ekf` received last, when it is newer than `last_gps` (then moved on).
[[nodiscard]] std::optional<TickGps> new_fix(const EkfStateSource& ekf, Timestamp& last_gps);
/// The EKF's variances of position, velocity and attitude.
[[nodiscard]] std::array<double, 9> ekf_variances(const EkfStateSource& ekf);
/// `trajectory`, placed at `home_W`, a point a second and its last.
[[nodiscard]] std::vector<Eigen::Vector3d> track_of(const guidance::Trajectory& trajectory,
                                                    const Eigen::Vector3d& home_W);

[[nodiscard]] RunSetup setup_of(const sim::Scenario& scenario, const VehicleConfig& vehicle,
                                const vision::TagBundle& bundle, const Onboard& onboard,
                                const estimation::Site& site);

/// `last_gps`: the time of the last fix passed on (a tick carries a fix only
/// when a newer one has come).
[[nodiscard]] RunTick tick_of(Timestamp t, const sim::Simulator& sim, Onboard& onboard,
                              Timestamp& last_gps);

/// The tags found in `r`, their corners carried from the rectified image the
/// vision searched back into the raw image the camera took.
[[nodiscard]] std::vector<FrameTag> tags_in_raw_image(const vision::LandingVision& vision,
                                                      const vision::FrameResult& r);

}  // namespace aerie::runtime::detail
