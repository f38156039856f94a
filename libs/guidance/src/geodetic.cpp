#include "aerie/guidance/geodetic.hpp"

namespace aerie::guidance {

HomeFrame::HomeFrame(const GeoPoint& home)
    : home_(home), local_(home.lat_deg, home.lon_deg, home.alt_m) {}

Eigen::Vector3d HomeFrame::to_enu(const GeoPoint& above_home) const {
  Eigen::Vector3d p;
  local_.Forward(above_home.lat_deg, above_home.lon_deg, home_.alt_m + above_home.alt_m, p.x(),
                 p.y(), p.z());
  return p;
}

GeoPoint HomeFrame::to_geo(const Eigen::Vector3d& p_W) const {
  GeoPoint g;
  local_.Reverse(p_W.x(), p_W.y(), p_W.z(), g.lat_deg, g.lon_deg, g.alt_m);
  g.alt_m -= home_.alt_m;
  return g;
}

}  // namespace aerie::guidance
