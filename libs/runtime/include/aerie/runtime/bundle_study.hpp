#pragma once
/// The bundle-noise study of paper §8.1.1: the camera straight down above the
/// landing point, stationary, many noisy renders per height; per height the
/// fraction of frames in which the bundle was detected and the spread of the
/// pad pose measured from them.

#include <functional>
#include <string>
#include <vector>

#include "aerie/runtime/vehicle_config.hpp"
#include "aerie/sim/scenario.hpp"
#include "aerie/vision/tag_bundle.hpp"

namespace aerie::runtime {

struct StudyRow {
  double height_m = 0.0;
  double detected_fraction = 0.0;
  double height_std_m = 0.0;   ///< of the measured camera height above the pad
  double lateral_std_m = 0.0;  ///< sqrt(var x + var y) of the landing point
  double yaw_std_deg = 0.0;
  double height_bias_m = 0.0;  ///< mean measured minus true height
};

/// `samples` renders per height from `from` to `to` in steps of `step` [m];
/// `progress`, when given, is called with each row as it is done.
[[nodiscard]] std::vector<StudyRow> run_bundle_study(
    const VehicleConfig& vehicle, const sim::Scenario& scenario, const vision::TagBundle& bundle,
    double from, double step, double to, int samples,
    const std::function<void(const StudyRow&)>& progress = {});

[[nodiscard]] std::string study_csv(const std::vector<StudyRow>& rows);

}  // namespace aerie::runtime
