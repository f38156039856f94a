#pragma once
/// What a recorder sees of a run (docs/recording.md): plain values copied at
/// each moment, so that whoever observes (an MCAP file, a live view) needs no
/// access to the simulator or the onboard software, and can keep nothing of
/// theirs. The run calls `setup` once before its first tick, then `tick` at
/// every engine tick (the guidance rate), `frame` with every camera frame the
/// landing vision processed, and `event` with each of the engine's events.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aerie/autonomy/engine.hpp"
#include "aerie/core/timestamp.hpp"
#include "aerie/msgs/camera_frame.hpp"
#include "aerie/msgs/trajectory_point.hpp"

namespace aerie::runtime {

/// A rigid transform: where a child frame's origin is in its parent, and its
/// orientation there.
struct FramePose {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
};

/// One tag of the bundle, in the pad frame P.
struct SetupTag {
  int id = 0;
  double size_m = 0.0;
  FramePose T_PT;
};

/// What stays the same for the run (or changes rarely): the world's layout.
struct RunSetup {
  std::string scenario, vehicle;
  std::string navigation;  ///< what the controllers fly on ("ekf", "truth", "autopilot")
  FramePose T_WP;          ///< the true pad (its centre on the ground)
  double pad_size_m = 0.0;
  std::vector<SetupTag> tags;
  std::optional<FramePose> T_BC;  ///< the navigation camera in the body (none: no camera)
  int camera_width_px = 0, camera_height_px = 0;
  /// The mission's planned track in W, placed at home (a point a second).
  std::vector<Eigen::Vector3d> planned_W;
  /// The geodetic origin of W (its east-north-up frame) [deg, deg, m].
  double origin_lat_deg = 0.0, origin_lon_deg = 0.0, origin_alt_m = 0.0;
};

/// A raw GPS fix, as the receiver gave it.
struct TickGps {
  Timestamp t;
  double lat_deg = 0.0, lon_deg = 0.0, alt_m = 0.0;
  double h_acc_m = 0.0, v_acc_m = 0.0;
};

/// The pad filter's state.
struct TickPad {
  bool initialised = false, converged = false;
  Eigen::Vector3d p_WP = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
  std::array<double, 4> variance{};  ///< x, y, z [m^2] and yaw [rad^2]
  int measurements = 0;
};

/// One engine tick: the truth, what the vehicle believes, and what it commands.
struct RunTick {
  Timestamp t;
  FramePose T_WB;  ///< the simulator's truth
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();
  FramePose T_WE;  ///< the estimate the controllers fly on, as its own frame E
  Eigen::Vector3d v_WE = Eigen::Vector3d::Zero();
  bool estimate_valid = false;
  /// The EKF's variances of position, velocity [m^2, m^2/s^2] and attitude
  /// error [rad^2] (none when the vehicle flies on something else).
  std::optional<std::array<double, 9>> variance;
  msgs::TrajectoryPoint setpoint;
  bool airborne = false;  ///< the engine's master state is one of the flying ones
  double soc = 0.0, voltage_v = 0.0, current_a = 0.0;  ///< the pack (truth)
  bool charging = false;
  Eigen::Vector3d wind_W = Eigen::Vector3d::Zero();  ///< [m/s]
  std::array<double, 4> rotor_rpm{};
  autonomy::MasterState master = autonomy::MasterState::kIdle;
  std::string_view state;      ///< the master state's name
  std::optional<TickGps> gps;  ///< a fix received since the last tick
  TickPad pad;
  int flights = 0;
};

/// A tag as the vision found it, its corners in the raw image's pixels.
struct FrameTag {
  int id = 0;
  std::array<Eigen::Vector2d, 4> corners_px;
};

/// One camera frame the landing vision processed.
struct RunFrame {
  Timestamp t;
  const msgs::GrayImage& image;
  std::vector<FrameTag> tags;
  bool landing = false;  ///< the vehicle is landing (every frame is kept then)
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void setup(const RunSetup& s) = 0;
  virtual void tick(const RunTick& t) = 0;
  virtual void frame(const RunFrame& f) = 0;
  virtual void event(const autonomy::EventRecord& e) = 0;
};

/// Several observers as one (a recording and a live view), in order.
class RunObservers final : public RunObserver {
 public:
  void add(RunObserver* o) {
    if (o) all_.push_back(o);
  }
  [[nodiscard]] bool empty() const { return all_.empty(); }
  void setup(const RunSetup& s) override {
    for (RunObserver* o : all_) o->setup(s);
  }
  void tick(const RunTick& t) override {
    for (RunObserver* o : all_) o->tick(t);
  }
  void frame(const RunFrame& f) override {
    for (RunObserver* o : all_) o->frame(f);
  }
  void event(const autonomy::EventRecord& e) override {
    for (RunObserver* o : all_) o->event(e);
  }

 private:
  std::vector<RunObserver*> all_;
};

}  // namespace aerie::runtime
