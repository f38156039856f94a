#pragma once
/// Emergency lander (paper §7.6): on a critically low battery, a soft
/// touchdown where the vehicle is -- descend at 0.3 m/s until the vertical
/// speed falls below 0.1 m/s (the ground has stopped it), motors off. When
/// the vehicle cannot hold its position (a wind beyond its limit) it comes
/// down faster, `wind_descent_speed_mps`, to drift less. Not the
/// emergency landing controller of control/, which flies without a state
/// estimate.

#include "aerie/autonomy/autonomy_params.hpp"
#include "aerie/autonomy/autopilot.hpp"

namespace aerie::autonomy {

class EmergencyLander final : public Autopilot {
 public:
  EmergencyLander(const EmergencyLanderParams& p, Planner planner)
      : p_(p), planner_(std::move(planner)) {}

  void start(Timestamp t, bool wind = false);
  void step(const VehicleInputs& in, VehicleCommands& cmd) override;

 private:
  EmergencyLanderParams p_;
  Planner planner_;
  Timestamp since_;
  uint64_t element_ = 0;
  double still_s_ = 0.0;
  double speed_mps_ = 0.3;
};

}  // namespace aerie::autonomy
