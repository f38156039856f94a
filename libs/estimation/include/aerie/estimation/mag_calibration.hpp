#pragma once
/// Hard-iron magnetometer calibration: a body-fixed field offset (the
/// vehicle's own magnetised parts) shifts every sample by the same vector, so
/// samples taken in many attitudes lie on a sphere centred on it whose radius
/// is the local field strength. The linear least-squares sphere fit
///   |m - c|^2 = r^2  <=>  2 m.c + (r^2 - |c|^2) = |m|^2
/// gives both in one solve (e.g. Vasconcelos et al., "Geometric approach to
/// strapdown magnetometer calibration in sensor frame", IEEE TAES 2011, for
/// the full ellipsoid version; the sphere is its hard-iron-only special case).

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace aerie::estimation {

struct HardIronFit {
  Eigen::Vector3d offset;  ///< sphere centre, in the samples' unit and frame
  double radius;           ///< field strength
  double rms_residual;     ///< RMS of |m - c| - r over the samples
};

/// Fits the sphere. nullopt when the samples do not span enough attitudes to
/// determine a centre (the normal matrix is near singular) or are fewer than 10.
[[nodiscard]] std::optional<HardIronFit> fit_hard_iron(const std::vector<Eigen::Vector3d>& m);

}  // namespace aerie::estimation
