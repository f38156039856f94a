#pragma once
/// Where the flight stack gets the vehicle state from. The controllers take a
/// `msgs::StateEstimate` and do not care which source made it: the EKF fed by
/// the vehicle's sensors (ekf_state_source.hpp), or in SITL the simulator's
/// truth, as the paper's SITL flew (truth_state_source.hpp).

#include "aerie/msgs/sensors.hpp"
#include "aerie/msgs/state_estimate.hpp"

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

}  // namespace aerie::runtime
