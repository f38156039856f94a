#pragma once
/// Where the flight stack gets the vehicle state from. The controllers take a
/// `msgs::StateEstimate` and do not care which source made it: the
/// simulator's truth (as the paper's SITL did, before the EKF) or the EKF.

#include "aerie/msgs/state_estimate.hpp"
#include "aerie/sim/simulator.hpp"

namespace aerie::runtime {

class StateSource {
 public:
  virtual ~StateSource() = default;
  /// The latest estimate available at `t`.
  [[nodiscard]] virtual msgs::StateEstimate estimate(Timestamp t) = 0;
  /// The latest raw IMU sample (the emergency landing controller's touchdown
  /// detection and the health monitor use it).
  [[nodiscard]] virtual const msgs::ImuSample& latest_imu() const = 0;
};

/// The simulator's true state (scoring and truth-state flights only).
class TruthStateSource final : public StateSource {
 public:
  explicit TruthStateSource(sim::Simulator& sim) : sim_(sim) {
    imu_.f_B = Eigen::Vector3d(0, 0, 9.80665);
  }
  [[nodiscard]] msgs::StateEstimate estimate(Timestamp t) override {
    for (const auto& imu : sim_.take_imu(t)) imu_ = imu;
    const sim::BodyState& s = sim_.state();
    msgs::StateEstimate e;
    e.t = t;
    e.p_WB = s.p_WB;
    e.v_WB = s.v_WB;
    e.q_WB = s.q_WB;
    e.w_WB_B = s.w_WB_B;
    e.valid = true;
    return e;
  }
  [[nodiscard]] const msgs::ImuSample& latest_imu() const override { return imu_; }

 private:
  sim::Simulator& sim_;
  msgs::ImuSample imu_;
};

}  // namespace aerie::runtime
