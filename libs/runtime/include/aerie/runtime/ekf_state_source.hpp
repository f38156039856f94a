#pragma once
/// The vehicle's own state estimate as the state source: the simulator's
/// sensor samples, as they are delivered, go into the estimator.

#include <optional>
#include <utility>

#include "aerie/estimation/estimator.hpp"
#include "aerie/runtime/state_source.hpp"

namespace aerie::runtime {

class EkfStateSource final : public StateSource {
 public:
  EkfStateSource(sim::Simulator& sim, const estimation::EstimatorParams& params,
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

 private:
  void pump(Timestamp t);

  sim::Simulator& sim_;
  estimation::Estimator estimator_;
  msgs::ImuSample imu_;
  Timestamp pumped_;
  std::optional<std::pair<Timestamp, Eigen::Vector3d>> gps_;
};

/// The site the simulated vehicle is told about: the scenario's datum and
/// field, and where it rests on the (surveyed) pad.
[[nodiscard]] estimation::Site site_of(const sim::Scenario& scenario,
                                       const sim::VehicleModel& model);

}  // namespace aerie::runtime
