#pragma once
// The vehicle of the autonomy library's scripted tests: it plays each
// trajectory for its duration (no flight), and records what was asked of it.

#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "aerie/autonomy/autopilot.hpp"
#include "aerie/autonomy/vehicle_io.hpp"

namespace aerie::autonomy::test_support {

class FakeVehicle final : public VehicleCommands {
 public:
  uint64_t fly(std::shared_ptr<const guidance::Trajectory> t, guidance::ElementType,
               std::string label) override {
    queue.push_back({++last_id, t ? t->duration() : 0.0, -1.0, label});
    flown.push_back(std::move(label));
    durations_s.push_back(queue.back().duration_s);
    return last_id;
  }
  void stop_trajectories() override { queue.clear(); }
  void arm_idle() override { armed = idle = true, ++spin_ups; }
  void arm(Timestamp) override { armed = true, idle = false; }
  void disarm() override { armed = idle = false; }
  void engage_emergency_controller(Timestamp) override { emergency = true; }
  void reinitialise_estimator(const Eigen::Vector3d& p) override { ++reinits, reinit_at = p; }
  void set_navigation_sensors(bool on) override { nav = on; }
  void set_camera(bool on) override { camera = on; }
  void reset_pad_filter() override { ++pad_resets; }
  void set_payload(bool on) override { payload = on; }

  /// Advances the playing element at `t_s`; fills what the engine reads of it.
  void tick(double t_s, VehicleInputs& in) {
    if (!queue.empty() && queue.front().start_s < 0.0) queue.front().start_s = t_s;
    while (!queue.empty() && t_s - queue.front().start_s >= queue.front().duration_s) {
      queue.pop_front();
      if (!queue.empty()) queue.front().start_s = t_s;
    }
    in.playing = queue.empty() ? std::nullopt : std::optional<uint64_t>(queue.front().id);
    in.armed = armed;
    in.motors_idle = idle;
    in.emergency_controller = emergency;
  }

  struct Element {
    uint64_t id;
    double duration_s, start_s;
    std::string label;
  };
  std::deque<Element> queue;        ///< still to play, the playing one first
  std::vector<std::string> flown;   ///< every label flown, in order
  std::vector<double> durations_s;  ///< ... and its duration
  uint64_t last_id = 0;
  bool armed = false, idle = false, emergency = false, nav = true, camera = false, payload = false;
  int reinits = 0, spin_ups = 0, pad_resets = 0;
  Eigen::Vector3d reinit_at = Eigen::Vector3d::Zero();
};

/// One autopilot stepped at 20 Hz on the fake vehicle, as a scripted
/// scenario: the test shapes the inputs of every step (`shape_inputs`) and
/// reads the phases the autopilot went through and the events it raised.
class AutopilotScript {
 public:
  virtual ~AutopilotScript() = default;

  void step() {
    t += 0.05;
    in.t = Timestamp::from_seconds(t);
    vehicle.tick(t, in);
    shape_inputs();
    autopilot().step(in, vehicle);
    for (Event e : autopilot().take_events()) events.push_back(e);
    if (phases.empty() || phases.back() != autopilot().phase())
      phases.push_back(autopilot().phase());
  }
  /// Steps while the autopilot is active, until `until_s` or `stop`.
  void run(
      double until_s, const std::function<bool()>& stop = [] { return false; }) {
    while (t < until_s && autopilot().active() && !stop()) step();
  }
  [[nodiscard]] int count(Event e) const {
    int n = 0;
    for (Event x : events) n += x == e;
    return n;
  }

  FakeVehicle vehicle;
  VehicleInputs in;
  double t = 0.0;
  std::vector<std::string> phases;
  std::vector<Event> events;

 protected:
  virtual Autopilot& autopilot() = 0;
  virtual void shape_inputs() = 0;
};

}  // namespace aerie::autonomy::test_support
