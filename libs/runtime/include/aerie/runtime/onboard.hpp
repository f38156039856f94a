#pragma once
/// The onboard software of one vehicle (docs/architecture.md, "Onboard"):
/// the estimator, the flight stack, the landing vision, the autonomy engine
/// with its permanent storage, the payload process and the vehicle's side of
/// the station link. It sees the vehicle through vehicle::Vehicle and nothing
/// else, and reads no truth: in SITL the simulator is behind that interface,
/// and whatever plays the world (faults, scoring, the link's physics) calls
/// in from outside -- `aerie sim`'s harness (autonomy_run.cpp).
///
/// Its scheduler tasks, at the guidance rate, added by `start` after the
/// flight stack's own (and after whatever devices the vehicle attaches):
///   poses    the estimate kept for the camera's latency compensation
///   vision   every camera frame delivered, and the pad re-localisation
///   payload  every thermal capture delivered, tagged and stored
/// The engine is stepped by the flight stack's guidance group, through the
/// pilot that whoever builds the system sets (`read_inputs`, `step_engine`).

#include <GeographicLib/LocalCartesian.hpp>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aerie/autonomy/engine.hpp"
#include "aerie/autonomy/storage.hpp"
#include "aerie/core/scheduler.hpp"
#include "aerie/payload/capture_store.hpp"
#include "aerie/runtime/ekf_state_source.hpp"
#include "aerie/runtime/flight_stack.hpp"
#include "aerie/runtime/payload_recorder.hpp"
#include "aerie/runtime/station_session.hpp"
#include "aerie/vehicle/vehicle.hpp"
#include "aerie/vision/landing_vision.hpp"
#include "aerie/vision/pose_buffer.hpp"
#include "aerie/vision/tag_bundle.hpp"

namespace aerie::runtime {

/// How often the vehicle checks in with the station while on the pad [s].
inline constexpr double kStationCheckInPeriod_s = 30.0;

/// Companion mode (docs/architecture.md, "Two ways to fly"): the
/// autopilot's estimate and flight control in place of aerie's EKF and
/// controllers. Both outlive the onboard software.
struct CompanionFlight {
  StateSource* state = nullptr;      ///< the autopilot's estimate (AutopilotStateSource)
  FlightControl* control = nullptr;  ///< its flight control (OffboardControl)
  /// Told of the pad each time the vision sees it: the frame's time and the
  /// pad filter's centre in W (for the autopilot's precision landing).
  std::function<void(Timestamp, const Eigen::Vector3d& p_WP)> pad_seen;
  /// The companion's own pre-arm checks at a time: why they fail, or "".
  std::function<std::string(Timestamp)> checks;
  [[nodiscard]] bool on() const { return state != nullptr && control != nullptr; }
};

/// `navigation: truth` (a scenario key; paper §8.1's SITL study): the
/// stack and the engine fly on a state given from outside -- the
/// simulator's truth -- and the landing on a given pad pose in place of the
/// pad filter's, from the filter's first measurement and converged when the
/// filter is. The EKF, the camera and the vision run as ever; nothing else of
/// the loop changes.
struct GivenNavigation {
  std::function<msgs::StateEstimate(Timestamp)> state;
  Eigen::Vector3d p_WP = Eigen::Vector3d::Zero();  ///< the landing point
  double yaw_WP = 0.0;
  [[nodiscard]] bool on() const { return static_cast<bool>(state); }
};

/// The given state as a state source: the EKF is still fed (and its IMU
/// sample is the one passed on), but the state returned is the given one.
class GivenStateSource final : public StateSource {
 public:
  GivenStateSource(EkfStateSource& ekf, std::function<msgs::StateEstimate(Timestamp)> given)
      : ekf_(ekf), given_(std::move(given)) {}
  [[nodiscard]] msgs::StateEstimate estimate(Timestamp t) override {
    (void)ekf_.estimate(t);
    return given_(t);
  }
  [[nodiscard]] const msgs::ImuSample& latest_imu() const override { return ekf_.latest_imu(); }

 private:
  EkfStateSource& ekf_;
  std::function<msgs::StateEstimate(Timestamp)> given_;
};

/// Where the onboard software keeps its data.
struct OnboardStorage {
  std::string storage_path;  ///< the engine's SQLite file
  std::string payload_dir;   ///< the capture store (used with a payload)
  int64_t payload_quota_bytes = 0;
};

/// The engine's commands, carried out by the flight stack and the vehicle.
class StackCommands final : public autonomy::VehicleCommands {
 public:
  /// `ekf`: the onboard estimator (none in companion mode: the autopilot's
  /// estimator is not restarted from here).
  StackCommands(FlightStack& stack, vehicle::Vehicle& vehicle, EkfStateSource* ekf,
                vision::LandingVision& vision, double ground_z_m)
      : stack_(stack), vehicle_(vehicle), ekf_(ekf), vision_(vision), ground_z_m_(ground_z_m) {}

  uint64_t fly(std::shared_ptr<const guidance::Trajectory> t, guidance::ElementType type,
               std::string label) override;
  void stop_trajectories() override { stack_.sequencer().clear(); }
  void arm_idle() override { stack_.arm_idle(); }
  void arm(Timestamp t) override { stack_.arm(t); }
  void disarm() override { stack_.disarm(); }
  void engage_emergency_controller(Timestamp t) override;
  void reinitialise_estimator(const Eigen::Vector3d& known_p_WB) override {
    if (ekf_) ekf_->estimator().request_reinit(known_p_WB);
  }
  void set_navigation_sensors(bool on) override;
  void set_camera(bool on) override;
  void reset_pad_filter() override { vision_.filter().reset(); }
  void set_payload(bool on) override;
  [[nodiscard]] bool camera_on() const { return camera_on_; }

 private:
  FlightStack& stack_;
  vehicle::Vehicle& vehicle_;
  EkfStateSource* ekf_;
  vision::LandingVision& vision_;
  double ground_z_m_;
  bool nav_on_ = true, camera_on_ = false, payload_on_ = false;
};

class Onboard {
 public:
  /// Opens the storage and starts the engine; an error is the storage's or
  /// the engine's (a configuration it refuses).
  [[nodiscard]] static Result<std::unique_ptr<Onboard>> create(
      const VehicleConfig& config, vehicle::Vehicle& vehicle, Scheduler& scheduler,
      const estimation::EstimatorParams& estimator, const estimation::Site& site,
      const vision::TagBundle& bundle, autonomy::EngineConfig engine, const OnboardStorage& storage,
      CompanionFlight companion = {}, GivenNavigation given = {});

  /// Adds the onboard tasks (poses, vision, payload) to the scheduler.
  void start(Scheduler& scheduler);

  /// Called with every camera frame the landing vision has processed, and
  /// what it found there (a recorder's view; nothing may be changed).
  using FrameObserver = std::function<void(const msgs::CameraFrame&, const vision::FrameResult&)>;
  void observe_frames(FrameObserver f) { frame_observer_ = std::move(f); }
  [[nodiscard]] const vision::LandingVision& vision() const { return vision_; }

  /// The vehicle's side of the landing station's link.
  void attach_station(std::unique_ptr<StationSession> station) { station_ = std::move(station); }

  // The engine's tick, in two halves: between them the world may act on the
  // computer (a reset, a full disk).
  /// Gathers the engine's inputs at `t`: the estimate, the stack's and the
  /// vision's state, the latest power and rotor samples.
  void read_inputs(Timestamp t);
  /// Steps the engine on those inputs; its commands go to the stack.
  void step_engine();
  /// What the engine logged since the last call.
  [[nodiscard]] std::vector<autonomy::EventRecord> take_events();

  /// A software reset: the engine's memory is gone, its storage is not. The
  /// payload process restarts too (its store recovers from the disk), and
  /// the link asks the station where its transfer stood. An error: the
  /// engine could not be restarted from its storage.
  [[nodiscard]] Status restart_computer();

  /// One tick of the station link (none attached: nothing), `up` when the
  /// vehicle has its link: the downlink, a check-in when due, what the link
  /// has to say passed to `note`, and then what the station said applied.
  void station_step(Timestamp t, bool up, const std::function<void(const StationNote&)>& note);
  /// The next station step checks in (the run's last state reaches it).
  void check_in_next_step() {
    if (station_) station_->check_in_next_step();
  }

  /// False once a restart found no engine to start (`restart_computer`).
  [[nodiscard]] bool running() const { return engine_ != nullptr; }
  [[nodiscard]] autonomy::Engine& engine() { return *engine_; }
  [[nodiscard]] const autonomy::Engine& engine() const { return *engine_; }
  [[nodiscard]] autonomy::Storage& storage() { return *storage_; }
  [[nodiscard]] FlightStack& stack() { return *stack_; }
  [[nodiscard]] EkfStateSource& estimator() { return ekf_; }
  [[nodiscard]] const autonomy::VehicleInputs& inputs() const { return in_; }
  [[nodiscard]] const autonomy::EngineConfig& engine_config() const { return engine_config_; }
  [[nodiscard]] StationSession* station() { return station_.get(); }
  [[nodiscard]] payload::CaptureStore* captures() { return captures_.get(); }
  /// Closes the capture store (its figures read first).
  void close_captures() { captures_.reset(); }
  /// Why the payload stopped recording (its store failed), if it did.
  [[nodiscard]] const std::optional<std::string>& payload_error() const { return payload_error_; }
  /// Why the engine last went to `grounded`, as its events said.
  [[nodiscard]] const std::optional<std::string>& grounded_reason() const {
    return grounded_reason_;
  }

 private:
  Onboard(const VehicleConfig& config, vehicle::Vehicle& vehicle, Scheduler& scheduler,
          const estimation::EstimatorParams& estimator, const estimation::Site& site,
          const vision::TagBundle& bundle, autonomy::EngineConfig engine,
          const OnboardStorage& storage, CompanionFlight companion, GivenNavigation given);
  [[nodiscard]] Status open_captures();
  /// The estimate the stack flies on: the EKF's, or the autopilot's.
  [[nodiscard]] StateSource& navigation();
  void vision_tick(Timestamp t);
  void payload_tick(Timestamp t);
  void apply_station();

  const VehicleConfig& config_;
  vehicle::Vehicle& vehicle_;
  GeographicLib::LocalCartesian geodetic_;
  EkfStateSource ekf_;
  GivenNavigation given_;
  GivenStateSource given_source_;
  CompanionFlight companion_;
  std::unique_ptr<FlightStack> stack_;
  vision::LandingVision vision_;
  vision::PoseBuffer poses_;
  StackCommands io_;
  autonomy::EngineConfig engine_config_;
  OnboardStorage where_;
  std::unique_ptr<autonomy::Storage> storage_;
  std::unique_ptr<autonomy::Engine> engine_;
  std::unique_ptr<payload::CaptureStore> captures_;
  PayloadRecorder recorder_;
  std::unique_ptr<StationSession> station_;
  FrameObserver frame_observer_;

  autonomy::VehicleInputs in_;
  std::deque<Timestamp> frame_times_;
  std::optional<msgs::BatteryStatus> battery_;
  std::optional<msgs::ChargerStatus> charger_;
  std::optional<msgs::RpmSample> rpm_;
  std::optional<std::string> payload_error_, grounded_reason_;
};

}  // namespace aerie::runtime
