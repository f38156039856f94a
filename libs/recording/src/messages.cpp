#include "messages.hpp"

#include <cmath>

#include "aerie/recording/json_text.hpp"

namespace aerie::recording::detail {
namespace {

using Eigen::Vector3d;

void time(Json& j, std::string_view key, Timestamp t) {
  const int64_t ns = std::max<int64_t>(t.ns(), 0);
  j.key(key).begin().key("sec").integer(ns / 1000000000).key("nsec").integer(ns % 1000000000).end();
}

void vec3(Json& j, std::string_view key, const Vector3d& v) {
  j.key(key).begin().key("x").number(v.x()).key("y").number(v.y()).key("z").number(v.z()).end();
}

void quat(Json& j, std::string_view key, const Eigen::Quaterniond& q) {
  j.key(key).begin().key("x").number(q.x()).key("y").number(q.y()).key("z").number(q.z());
  j.key("w").number(q.w()).end();
}

void pose(Json& j, std::string_view key, const runtime::FramePose& T) {
  j.key(key).begin();
  vec3(j, "position", T.p);
  quat(j, "orientation", T.q);
  j.end();
}

struct Rgba {
  double r, g, b, a;
};

void color(Json& j, std::string_view key, Rgba c) {
  j.key(key).begin().key("r").number(c.r).key("g").number(c.g).key("b").number(c.b);
  j.key("a").number(c.a).end();
}

constexpr Rgba kPadGrey{0.55, 0.55, 0.55, 1.0};
constexpr Rgba kTagBlack{0.05, 0.05, 0.05, 1.0};
constexpr Rgba kTrack{0.2, 0.6, 1.0, 1.0};
constexpr Rgba kEstimated{1.0, 0.55, 0.0, 0.45};
constexpr Rgba kConverged{0.1, 0.8, 0.2, 0.45};
constexpr Rgba kTagOutline{0.0, 1.0, 0.3, 1.0};
constexpr Rgba kNone{0.0, 0.0, 0.0, 0.0};
constexpr Rgba kWhite{1.0, 1.0, 1.0, 1.0};

// A scene entity: everything Foxglove's SceneEntity holds, `fill` writing
// the cubes, lines and texts between.
template <typename Fill>
void entity(Json& j, Timestamp t, std::string_view frame, std::string_view id, Fill fill) {
  j.begin();
  time(j, "timestamp", t);
  j.key("frame_id").string(frame).key("id").string(id);
  j.key("lifetime").begin().key("sec").integer(0).key("nsec").integer(0).end();
  j.key("frame_locked").boolean(true).key("metadata").begin_array().end();
  j.key("arrows").begin_array().end();
  fill(j);
  for (const char* empty : {"spheres", "cylinders", "triangles", "models"})
    j.key(empty).begin_array().end();
  j.end();
}

void cube(Json& j, const runtime::FramePose& T, const Vector3d& size, Rgba c) {
  j.begin();
  pose(j, "pose", T);
  vec3(j, "size", size);
  color(j, "color", c);
  j.end();
}

}  // namespace

std::string frame_transform(Timestamp t, std::string_view parent, std::string_view child,
                            const runtime::FramePose& T) {
  Json j;
  j.begin();
  time(j, "timestamp", t);
  j.key("parent_frame_id").string(parent).key("child_frame_id").string(child);
  vec3(j, "translation", T.p);
  quat(j, "rotation", T.q);
  return j.end().take();
}

std::string pose_in_frame(Timestamp t, std::string_view frame, const runtime::FramePose& T) {
  Json j;
  j.begin();
  time(j, "timestamp", t);
  j.key("frame_id").string(frame);
  pose(j, "pose", T);
  return j.end().take();
}

std::string setpoint(const runtime::RunTick& k) {
  Json j;
  j.begin();
  time(j, "timestamp", k.t);
  vec3(j, "position_m", k.setpoint.p_WB);
  vec3(j, "velocity_mps", k.setpoint.v_WB);
  vec3(j, "acceleration_mps2", k.setpoint.a_WB);
  j.key("yaw_rad").number(k.setpoint.yaw);
  vec3(j, "error_m", k.T_WB.p - k.setpoint.p_WB);  // truth against setpoint
  return j.end().take();
}

std::string covariance(const runtime::RunTick& k) {
  const std::array<double, 9> v = k.variance.value_or(std::array<double, 9>{});
  Json j;
  j.begin();
  time(j, "timestamp", k.t);
  j.key("valid").boolean(k.estimate_valid && k.variance.has_value());
  vec3(j, "position_var_m2", Vector3d(v[0], v[1], v[2]));
  vec3(j, "velocity_var_m2ps2", Vector3d(v[3], v[4], v[5]));
  vec3(j, "attitude_var_rad2", Vector3d(v[6], v[7], v[8]));
  vec3(j, "position_error_m", k.T_WE.p - k.T_WB.p);  // estimate against truth
  return j.end().take();
}

std::string battery(const runtime::RunTick& k) {
  Json j;
  j.begin();
  time(j, "timestamp", k.t);
  j.key("soc").number(k.soc).key("voltage_v").number(k.voltage_v);
  j.key("current_a").number(k.current_a).key("charging").boolean(k.charging);
  return j.end().take();
}

std::string wind(const runtime::RunTick& k) {
  Json j;
  j.begin();
  time(j, "timestamp", k.t);
  vec3(j, "velocity_mps", k.wind_W);
  j.key("speed_mps").number(k.wind_W.norm());
  return j.end().take();
}

std::string motors(const runtime::RunTick& k) {
  Json j;
  j.begin();
  time(j, "timestamp", k.t);
  j.key("rpm").begin_array();
  for (double r : k.rotor_rpm) j.number(r);
  return j.end().end().take();
}

std::string location_fix(const runtime::TickGps& g) {
  Json j;
  j.begin();
  time(j, "timestamp", g.t);
  j.key("frame_id").string("gps");
  j.key("latitude").number(g.lat_deg).key("longitude").number(g.lon_deg);
  j.key("altitude").number(g.alt_m);
  // East, north, up variances from the receiver's 1-sigma accuracies.
  const double h = g.h_acc_m * g.h_acc_m, v = g.v_acc_m * g.v_acc_m;
  j.key("position_covariance").begin_array();
  for (double c : {h, 0.0, 0.0, 0.0, h, 0.0, 0.0, 0.0, v}) j.number(c);
  j.end();
  j.key("position_covariance_type").integer(2);  // DIAGONAL_KNOWN
  return j.end().take();
}

std::string pad_filter(const runtime::RunTick& k, const runtime::FramePose& T_WP) {
  Json j;
  j.begin();
  time(j, "timestamp", k.t);
  j.key("initialised").boolean(k.pad.initialised).key("converged").boolean(k.pad.converged);
  vec3(j, "position_m", k.pad.p_WP);
  j.key("yaw_rad").number(k.pad.yaw_rad);
  vec3(j, "position_var_m2", Vector3d(k.pad.variance[0], k.pad.variance[1], k.pad.variance[2]));
  j.key("yaw_var_rad2").number(k.pad.variance[3]);
  j.key("measurements").integer(k.pad.measurements);
  vec3(j, "error_m", k.pad.p_WP - T_WP.p);  // estimate against the true pad
  return j.end().take();
}

std::string pad_estimate(Timestamp t, const runtime::TickPad& pad, double size_m) {
  runtime::FramePose T;
  T.p = pad.p_WP;
  T.q = Eigen::Quaterniond(Eigen::AngleAxisd(pad.yaw_rad, Vector3d::UnitZ()));
  Json j;
  j.begin().key("deletions").begin_array().end().key("entities").begin_array();
  entity(j, t, "world", "pad_estimate", [&](Json& e) {
    e.key("cubes").begin_array();
    if (pad.initialised)
      cube(e, T, Vector3d(size_m, size_m, 0.02), pad.converged ? kConverged : kEstimated);
    e.end().key("lines").begin_array().end().key("texts").begin_array();
    if (pad.initialised) {
      runtime::FramePose above = T;
      above.p.z() += 0.3;
      e.begin();
      pose(e, "pose", above);
      e.key("billboard").boolean(true).key("font_size").number(14.0);
      e.key("scale_invariant").boolean(true);
      color(e, "color", kWhite);
      e.key("text").string((pad.converged ? "pad estimate (converged, " : "pad estimate (") +
                           std::to_string(pad.measurements) + " measurements)");
      e.end();
    }
    e.end();
  });
  return j.end().end().take();
}

std::string scene(Timestamp t, const runtime::RunSetup& s) {
  Json j;
  j.begin().key("deletions").begin_array().end().key("entities").begin_array();
  entity(j, t, "pad", "pad", [&](Json& e) {
    e.key("cubes").begin_array();
    runtime::FramePose surface;
    surface.p.z() = -0.01;
    cube(e, surface, Vector3d(s.pad_size_m, s.pad_size_m, 0.02), kPadGrey);
    for (const runtime::SetupTag& tag : s.tags) {
      runtime::FramePose T = tag.T_PT;
      T.p.z() += 0.001;
      cube(e, T, Vector3d(tag.size_m, tag.size_m, 0.002), kTagBlack);
    }
    e.end().key("lines").begin_array().end().key("texts").begin_array().end();
  });
  entity(j, t, "world", "planned_track", [&](Json& e) {
    e.key("cubes").begin_array().end().key("lines").begin_array();
    if (!s.planned_W.empty()) {
      e.begin().key("type").integer(0);  // LINE_STRIP
      pose(e, "pose", runtime::FramePose{});
      e.key("thickness").number(2.0).key("scale_invariant").boolean(true);
      e.key("points").begin_array();
      for (const Vector3d& p : s.planned_W) {
        e.begin().key("x").number(p.x()).key("y").number(p.y()).key("z").number(p.z()).end();
      }
      e.end();
      color(e, "color", kTrack);
      e.key("colors").begin_array().end().key("indices").begin_array().end();
      e.end();
    }
    e.end().key("texts").begin_array().end();
  });
  return j.end().end().take();
}

std::string compressed_jpeg(Timestamp t, const std::vector<uint8_t>& jpeg) {
  std::string data;
  append_base64(data, jpeg.data(), jpeg.size());
  Json j;
  j.begin();
  time(j, "timestamp", t);
  j.key("frame_id").string("camera").key("data").string(data).key("format").string("jpeg");
  return j.end().take();
}

std::string image_annotations(Timestamp t, const std::vector<runtime::FrameTag>& tags) {
  Json j;
  j.begin().key("circles").begin_array().end().key("points").begin_array();
  for (const runtime::FrameTag& tag : tags) {
    j.begin();
    time(j, "timestamp", t);
    j.key("type").integer(2);  // LINE_LOOP
    j.key("points").begin_array();
    for (const Eigen::Vector2d& c : tag.corners_px)
      j.begin().key("x").number(c.x()).key("y").number(c.y()).end();
    j.end();
    color(j, "outline_color", kTagOutline);
    j.key("outline_colors").begin_array().end();
    color(j, "fill_color", kNone);
    j.key("thickness").number(2.0).end();
  }
  j.end().key("texts").begin_array();
  for (const runtime::FrameTag& tag : tags) {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& c : tag.corners_px) centre += 0.25 * c;
    j.begin();
    time(j, "timestamp", t);
    j.key("position").begin().key("x").number(centre.x()).key("y").number(centre.y()).end();
    j.key("text").string(std::to_string(tag.id)).key("font_size").number(14.0);
    color(j, "text_color", kTagOutline);
    color(j, "background_color", Rgba{0.0, 0.0, 0.0, 0.6});
    j.end();
  }
  return j.end().end().take();
}

std::string log(Timestamp t, LogLevel level, std::string_view name, std::string_view message) {
  Json j;
  j.begin();
  time(j, "timestamp", t);
  j.key("level").integer(static_cast<int>(level)).key("message").string(message);
  j.key("name").string(name).key("file").string("").key("line").integer(0);
  return j.end().take();
}

void append_base64(std::string& out, const uint8_t* bytes, size_t n) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  out.reserve(out.size() + (n + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 3 <= n; i += 3) {
    const uint32_t v = (uint32_t{bytes[i]} << 16) | (uint32_t{bytes[i + 1]} << 8) | bytes[i + 2];
    for (int s = 18; s >= 0; s -= 6) out += kAlphabet[(v >> s) & 63];
  }
  if (i < n) {
    const uint32_t v = (uint32_t{bytes[i]} << 16) | (i + 1 < n ? uint32_t{bytes[i + 1]} << 8 : 0);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < n ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
}

bool decode_base64(std::string_view text, std::vector<uint8_t>& out) {
  const auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  if (text.size() % 4 != 0) return false;
  out.clear();
  out.reserve(text.size() / 4 * 3);
  for (size_t i = 0; i < text.size(); i += 4) {
    const bool last = i + 4 == text.size();
    const int pad = last ? (text[i + 3] == '=') + (text[i + 2] == '=') : 0;
    uint32_t v = 0;
    for (size_t k = 0; k < 4; ++k) {
      const int d = k >= 4 - static_cast<size_t>(pad) ? 0 : value(text[i + k]);
      if (d < 0) return false;
      v = (v << 6) | static_cast<uint32_t>(d);
    }
    out.push_back(static_cast<uint8_t>(v >> 16));
    if (pad < 2) out.push_back(static_cast<uint8_t>(v >> 8));
    if (pad < 1) out.push_back(static_cast<uint8_t>(v));
  }
  return true;
}

}  // namespace aerie::recording::detail
