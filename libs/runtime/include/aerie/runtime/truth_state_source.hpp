#pragma once
/// The simulator's true state as the state source: SITL flights on the truth
/// (`aerie fly --truth`, the controllers' own tests). It reads the simulator
/// behind the vehicle boundary, which only SITL can.

#include "aerie/runtime/state_source.hpp"
#include "aerie/sim/simulator.hpp"

namespace aerie::runtime {

/// The simulator's true state at `t`, as an estimate that is always valid.
[[nodiscard]] inline msgs::StateEstimate true_state(const sim::Simulator& sim, Timestamp t) {
  const sim::BodyState& s = sim.state();
  msgs::StateEstimate e;
  e.t = t;
  e.p_WB = s.p_WB;
  e.v_WB = s.v_WB;
  e.q_WB = s.q_WB;
  e.w_WB_B = s.w_WB_B;
  e.valid = true;
  return e;
}

class TruthStateSource final : public StateSource {
 public:
  explicit TruthStateSource(sim::Simulator& sim) : sim_(sim) {
    imu_.f_B = Eigen::Vector3d(0, 0, 9.80665);
  }
  [[nodiscard]] msgs::StateEstimate estimate(Timestamp t) override {
    for (const auto& imu : sim_.take_imu(t)) imu_ = imu;
    return true_state(sim_, t);
  }
  [[nodiscard]] const msgs::ImuSample& latest_imu() const override { return imu_; }

 private:
  sim::Simulator& sim_;
  msgs::ImuSample imu_;
};

}  // namespace aerie::runtime
