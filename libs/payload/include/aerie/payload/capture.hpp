#pragma once
/// A thermal capture's metadata record: what the station catalogues and
/// `aerie station export` writes out (one JSON object per capture), and what
/// the capture's PNG file carries in its metadata chunk (png16.hpp).

#include <cstdint>
#include <string>

#include "aerie/core/result.hpp"

namespace aerie::payload {

struct CaptureMeta {
  std::string name;  ///< "f0003-000123.png": flight 3, the run's 123rd capture
  int flight = 0;    ///< the flight it was taken on (the engine's count)
  int64_t seq = 0;   ///< 1, 2, ... over the whole deployment
  int64_t t_ns = 0;  ///< the vehicle's clock at capture
  // Where the navigation solution put the vehicle at capture: WGS-84
  // latitude and longitude, height above the ellipsoid.
  double lat_deg = 0.0, lon_deg = 0.0, alt_m = 0.0;
  // Its attitude: Z-Y-X Euler angles of B (FLU) in W (ENU), yaw from east
  // counter-clockwise.
  double roll_deg = 0.0, pitch_deg = 0.0, yaw_deg = 0.0;
  int width_px = 0, height_px = 0;

  [[nodiscard]] std::string to_json() const;
  /// Parses a record; `what` names its source in the message. Every field
  /// is required and checked (finite, in range, the name well formed).
  [[nodiscard]] static Result<CaptureMeta> from_json(const std::string& text,
                                                     const std::string& what);
};

/// The file name of a capture (the name checked by `is_capture_name`).
[[nodiscard]] std::string capture_name(int flight, int64_t seq);
/// True for exactly the names `capture_name` makes: "f" 4+ digits "-" 6+
/// digits ".png", at most 32 characters; nothing that could be a path.
[[nodiscard]] bool is_capture_name(const std::string& name);

}  // namespace aerie::payload
