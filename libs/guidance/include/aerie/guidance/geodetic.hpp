#pragma once
/// Geodetic waypoints (docs/mission-file.md, "Geodetic waypoints"): WGS-84
/// latitude and longitude, and an altitude relative to home, converted to the
/// local ENU frame of home with GeographicLib's LocalCartesian (an exact
/// geodetic -> ECEF -> ENU transform, so the earth's curvature is kept: a
/// point 3 km away at home's height lies 0.7 m below home's horizontal plane).

#include <Eigen/Core>
#include <GeographicLib/LocalCartesian.hpp>

namespace aerie::guidance {

/// A WGS-84 position: latitude and longitude [deg], and a height [m] whose
/// reference the user says (above the ellipsoid for an origin, above home
/// for a waypoint).
struct GeoPoint {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_m = 0.0;
};

/// The ENU frame of home: its origin is the station origin `home`, whose
/// `alt_m` is its height above the WGS-84 ellipsoid.
class HomeFrame {
 public:
  explicit HomeFrame(const GeoPoint& home);
  [[nodiscard]] const GeoPoint& home() const { return home_; }
  /// A point `alt_m` above home's height to ENU metres from home.
  [[nodiscard]] Eigen::Vector3d to_enu(const GeoPoint& above_home) const;
  /// The inverse: ENU metres from home to latitude, longitude and height
  /// above home.
  [[nodiscard]] GeoPoint to_geo(const Eigen::Vector3d& p_W) const;

 private:
  GeoPoint home_;
  GeographicLib::LocalCartesian local_;
};

}  // namespace aerie::guidance
