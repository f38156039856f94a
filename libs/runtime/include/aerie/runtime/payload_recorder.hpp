#pragma once
/// The vehicle's payload process: each thermal capture is tagged with the
/// navigation solution at its time (geodetic position and attitude), the
/// flight and a sequence number (the store's next), encoded as a 16-bit PNG with that record
/// inside, and handed to the onboard store (payload/capture_store.hpp).

#include <GeographicLib/LocalCartesian.hpp>
#include <cstdint>
#include <optional>
#include <string>

#include "aerie/core/params.hpp"
#include "aerie/core/result.hpp"
#include "aerie/estimation/estimator.hpp"
#include "aerie/msgs/state_estimate.hpp"
#include "aerie/msgs/thermal_image.hpp"
#include "aerie/payload/capture_store.hpp"
#include "aerie/sim/thermal_camera.hpp"

namespace aerie::runtime {

/// The vehicle file's `payload` section.
struct PayloadParams {
  friend bool operator==(const PayloadParams&, const PayloadParams&) = default;
  sim::ThermalCameraParams camera;
  int64_t store_quota_bytes = int64_t{4000} * 1000 * 1000;  ///< the onboard store's size
  [[nodiscard]] static PayloadParams read(const params::Reader& section);
};

class PayloadRecorder {
 public:
  explicit PayloadRecorder(const estimation::Site& site);
  /// Records one capture of flight `flight`, with the estimate `e` taken at
  /// its time. An error is the store's (a disk that fails).
  [[nodiscard]] Status record(payload::CaptureStore& store, const msgs::ThermalImage& image,
                              const msgs::StateEstimate& e, int flight);

 private:
  GeographicLib::LocalCartesian local_;
};

}  // namespace aerie::runtime
