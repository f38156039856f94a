#pragma once
/// `aerie sim SCENARIO --autopilot udp://HOST:PORT`: the simulated vehicle
/// behind a MAVLink autopilot, for a companion computer on the other side of
/// the link (`aerie vehicle`, docs/companion.md). A test fixture in PX4's or
/// ArduCopter's manner (the vehicle file's companion.autopilot), not a
/// replacement for either:
///   - the commander's rules (autopilot::Commander): PX4's setpoint stream
///     before OFFBOARD and offboard-loss failsafe, or ArduCopter's GUIDED
///     takeoff and GCS failsafe; arming checks (the estimator must be
///     ready), the disarm after landing;
///   - the flight controller is aerie's own flight stack on its own EKF,
///     standing in for the autopilot's estimator and position controller. In
///     OFFBOARD it flies the latest SET_POSITION_TARGET_LOCAL_NED (GUIDED:
///     once it has taken off, and a target older than 3 s held); in LAND it descends
///     where it is at `land_speed_mps` (MPC_LAND_SPEED); in HOLD and
///     POSITION it holds where it was when the mode began; in RETURN it
///     flies home at its altitude (at least `return_altitude_m` above home)
///     and lands there;
///   - telemetry at PX4's onboard-link rates (autopilot::AutopilotLink), and
///     the navigation camera's frames on the sitl:// channel
///     (autopilot/sitl_camera.hpp) while a reader is connected;
///   - paced at `realtime` simulated seconds per wall second, so that the
///     companion's clock (time_boot_ms) and its computer run together.
/// Only the harness reads the truth: the scoring of touchdowns and crashes.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "aerie/autopilot/autopilot_link.hpp"
#include "aerie/autopilot/commander.hpp"
#include "aerie/autopilot/sitl_camera.hpp"
#include "aerie/core/result.hpp"
#include "aerie/mavlink/transport.hpp"
#include "aerie/runtime/vehicle_config.hpp"
#include "aerie/sim/scenario.hpp"

namespace aerie::runtime {

/// The fixture's own flight modes (PX4's navigator, in its simplest form).
struct AutopilotFixtureParams {
  friend bool operator==(const AutopilotFixtureParams&, const AutopilotFixtureParams&) = default;
  double land_speed_mps = 0.7;     ///< MPC_LAND_SPEED
  double return_altitude_m = 5.0;  ///< RTL_RETURN_ALT, above home
  double return_speed_mps = 3.0;
  double arrived_m = 0.5;  ///< RETURN: this near home, it lands
  /// OFFBOARD on the ground: a setpoint less than this above home leaves
  /// the motors at idle (no thrust for the wind to turn into a slide).
  double liftoff_setpoint_m = 0.1;
  /// ArduCopter's GUIDED takeoff climbs at this speed (WPNAV_SPEED_UP).
  double takeoff_speed_mps = 1.0;
};

struct AutopilotSitlOptions {
  mavlink::LinkAddress address;  ///< where it listens: UDP, and the camera channel's TCP
  double duration_s = 3600.0;
  /// Simulated seconds per wall second (0: as fast as it goes).
  double realtime = 1.0;
  autopilot::CommanderParams commander;
  AutopilotFixtureParams fixture;
  /// Called once the link listens and the vehicle is built (it answers from
  /// then on), with its UDP port (the one asked for, or the one the system
  /// chose for port 0).
  std::function<void(uint16_t port)> on_listening;
  std::function<void(const autopilot::CommanderEvent&)> on_event;
  /// Polled at every link step: true ends the run there (a signal).
  std::function<bool()> stop_requested;
};

struct AutopilotSitlReport {
  double sim_s = 0.0, wall_s = 0.0;
  double max_lag_s = 0.0;  ///< how far the simulation fell behind its pace
  int liftoffs = 0, touchdowns = 0, touchdowns_on_pad = 0;
  std::optional<std::string> crash_reason;
  std::vector<autopilot::CommanderEvent> events;
  autopilot::AutopilotLinkStats link;
  mavlink::ParserStats parser;
  autopilot::CameraChannelStats camera;
  bool interrupted = false;
};

[[nodiscard]] Result<AutopilotSitlReport> run_autopilot_sitl(const VehicleConfig& vehicle,
                                                             const sim::Scenario& scenario,
                                                             const AutopilotSitlOptions& options);

}  // namespace aerie::runtime
