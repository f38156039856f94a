#pragma once
/// One simulated flight of a mission by the scripted pilot (`aerie fly`),
/// scored against the simulator's truth.

#include <functional>
#include <optional>
#include <string>

#include "aerie/core/result.hpp"
#include "aerie/estimation/estimator.hpp"
#include "aerie/guidance/mission.hpp"
#include "aerie/runtime/run_observer.hpp"
#include "aerie/runtime/scripted_flight.hpp"
#include "aerie/runtime/vehicle_config.hpp"
#include "aerie/sim/scenario.hpp"

namespace aerie::runtime {

enum class StateSourceKind { kTruth, kEkf };

struct FlyOptions {
  ScriptedFlightParams script;
  StateSourceKind state = StateSourceKind::kEkf;
  double timeout_s = 3600.0;  ///< give up if the flight has not landed by then
  /// A landing farther than this from home is not the landing asked for
  /// (`aerie fly` lands on GPS alone, a few metres at most with a healthy fix).
  double max_touchdown_error_m = 10.0;
  /// Keep the truth/reference trace (sampled at the translation rate).
  bool record_trace = false;
  /// Declare the state estimate lost at this time (tests the emergency
  /// landing controller); the attitude part stays available, as the inner
  /// loops keep their own attitude estimate.
  std::optional<double> state_lost_at_s;
  /// Called after every control tick with the simulator's truth and, with
  /// the EKF as the state source, the estimator (else nullptr): for tests and
  /// studies that look inside the flight.
  std::function<void(Timestamp, const sim::Simulator&, const estimation::Estimator*)> observe;
  /// Shown the flight at every control tick (a recording); must outlive it.
  /// `state` is the scripted pilot's phase.
  RunObserver* observer = nullptr;
};

/// A state source that reports the estimate as lost from a given time on.
class LossyStateSource final : public StateSource {
 public:
  LossyStateSource(StateSource& inner, std::optional<Timestamp> lost_at)
      : inner_(inner), lost_at_(lost_at) {}
  [[nodiscard]] msgs::StateEstimate estimate(Timestamp t) override {
    msgs::StateEstimate e = inner_.estimate(t);
    if (lost_at_ && t >= *lost_at_) e.valid = false;
    return e;
  }

 private:
  StateSource& inner_;
  std::optional<Timestamp> lost_at_;
  [[nodiscard]] const msgs::ImuSample& latest_imu() const override { return inner_.latest_imu(); }
};

struct TraceSample {
  double t_s;
  Eigen::Vector3d p_ref, p_true, v_true, p_est;
  double tilt_rad;
  FlightPhase phase;
};

struct FlightReport {
  double sim_s = 0.0;           ///< simulated time until landed
  double wall_s = 0.0;          ///< wall-clock time of the simulation
  double tracking_rms_m = 0.0;  ///< reference vs true position, while airborne
  double tracking_max_m = 0.0;
  double max_tilt_deg = 0.0;
  double touchdown_error_m = 0.0;  ///< horizontal, true rest position vs home
  double estimate_rms_m = 0.0;     ///< estimated vs true position, while airborne
  double estimate_vel_rms_mps = 0.0;
  double gps_rms_m = 0.0;  ///< the raw GPS fixes vs the true antenna position
  bool crashed = false;
  std::string crash_reason;
  bool landed = false;
  bool position_held = true;   ///< false: it could not, and landed where it was
  bool mission_flown = false;  ///< the mission's last waypoint was reached
  bool landed_home = false;    ///< landed within FlyOptions::max_touchdown_error_m of home
  std::string failure;
  std::vector<TraceSample> trace;
};

[[nodiscard]] Result<FlightReport> fly(const VehicleConfig& vehicle, const sim::Scenario& scenario,
                                       const guidance::MissionSpec& mission,
                                       const FlyOptions& options = {});

}  // namespace aerie::runtime
