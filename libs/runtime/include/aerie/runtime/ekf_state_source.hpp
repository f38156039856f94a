#pragma once
/// The vehicle's own state estimate as the state source: the vehicle's
/// sensor samples, as they are delivered, go into the estimator.

#include <optional>
#include <utility>

#include "aerie/estimation/estimator.hpp"
#include "aerie/runtime/state_source.hpp"
#include "aerie/vehicle/vehicle.hpp"

namespace aerie::runtime {

class EkfStateSource final : public StateSource {
 public:
  EkfStateSource(vehicle::Vehicle& vehicle, const estimation::EstimatorParams& params,
                 const estimation::Site& site);

  [[nodiscard]] msgs::StateEstimate estimate(Timestamp t) override;
  [[nodiscard]] const msgs::ImuSample& latest_imu() const override { return imu_; }

  [[nodiscard]] estimation::Estimator& estimator() { return estimator_; }
  [[nodiscard]] const estimation::Estimator& estimator() const { return estimator_; }
  /// The latest raw GPS fix, in W (for comparisons). Only the latest: a run
  /// of days must not keep every fix (it did, 0.3 MB an hour).
  [[nodiscard]] const std::optional<std::pair<Timestamp, Eigen::Vector3d>>& last_gps() const {
    return gps_;
  }
  /// The latest raw 3-D fix, as the receiver gave it (for recordings).
  [[nodiscard]] const std::optional<msgs::GpsFix>& last_fix() const { return fix_; }

 private:
  void pump(Timestamp t);

  vehicle::Vehicle& vehicle_;
  estimation::Estimator estimator_;
  msgs::ImuSample imu_;
  Timestamp pumped_;
  std::optional<std::pair<Timestamp, Eigen::Vector3d>> gps_;
  std::optional<msgs::GpsFix> fix_;
};

}  // namespace aerie::runtime
