#include "aerie/runtime/payload_recorder.hpp"

#include "aerie/geometry/rotation.hpp"
#include "aerie/payload/png16.hpp"

namespace aerie::runtime {

PayloadParams PayloadParams::read(const params::Reader& section) {
  PayloadParams p;
  p.camera = sim::ThermalCameraParams::read(section.section("thermal_camera"));
  const params::Reader store = section.section("store");
  // Up to 1 TB: a companion computer's disk, not its memory.
  p.store_quota_bytes =
      static_cast<int64_t>(store.number("quota_mb", params::Bounds::closed(1, 1e6)) * 1e6);
  store.finish();
  section.finish();
  return p;
}

PayloadRecorder::PayloadRecorder(const estimation::Site& site)
    : local_(site.lat_deg, site.lon_deg, site.alt_m) {}

Status PayloadRecorder::record(payload::CaptureStore& store, const msgs::ThermalImage& image,
                               const msgs::StateEstimate& e, int flight) {
  payload::CaptureMeta m;
  m.flight = flight;
  m.seq = store.next_seq();
  m.name = payload::capture_name(flight, m.seq);
  m.t_ns = image.t.ns();
  local_.Reverse(e.p_WB.x(), e.p_WB.y(), e.p_WB.z(), m.lat_deg, m.lon_deg, m.alt_m);
  const Eigen::Vector3d rpy = geometry::rpy_of(e.q_WB);
  m.roll_deg = geometry::rad_to_deg(rpy.x());
  m.pitch_deg = geometry::rad_to_deg(rpy.y());
  m.yaw_deg = geometry::rad_to_deg(rpy.z());
  m.width_px = image.width_px;
  m.height_px = image.height_px;
  auto png = payload::encode_png16({image.width_px, image.height_px, image.counts, m.to_json()});
  if (!png) return png.error();
  // A refusal (the store full of unacknowledged data) is counted by the store.
  auto added = store.add(m, *png);
  if (!added) return added.error();
  return {};
}

}  // namespace aerie::runtime
