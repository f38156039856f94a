#include "aerie/payload/capture.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace aerie::payload {

using nlohmann::json;

std::string capture_name(int flight, int64_t seq) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "f%04d-%06lld.png", flight, static_cast<long long>(seq));
  return buf;
}

bool is_capture_name(const std::string& name) {
  if (name.size() > 32 || name.size() < 1 + 4 + 1 + 6 + 4 || name.front() != 'f') return false;
  if (!name.ends_with(".png")) return false;
  const size_t dash = name.find('-');
  if (dash == std::string::npos || dash < 5) return false;
  auto digits = [&](size_t from, size_t to) {
    for (size_t i = from; i < to; ++i)
      if (name[i] < '0' || name[i] > '9') return false;
    return true;
  };
  const size_t dot = name.size() - 4;
  return dot - dash - 1 >= 6 && digits(1, dash) && digits(dash + 1, dot);
}

std::string CaptureMeta::to_json() const {
  json j = {{"name", name},       {"flight", flight},     {"seq", seq},
            {"t_ns", t_ns},       {"lat_deg", lat_deg},   {"lon_deg", lon_deg},
            {"alt_m", alt_m},     {"roll_deg", roll_deg}, {"pitch_deg", pitch_deg},
            {"yaw_deg", yaw_deg}, {"width_px", width_px}, {"height_px", height_px}};
  return j.dump();
}

namespace {

// A required number of `j` within [lo, hi]; throws the sentence.
double field(const json& j, const char* key, double lo, double hi) {
  const auto it = j.find(key);
  if (it == j.end()) throw std::invalid_argument(std::string("missing key '") + key + "'");
  if (!it->is_number()) throw std::invalid_argument(std::string("'") + key + "' is not a number");
  const double v = it->get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) {
    throw std::invalid_argument(std::string("'") + key + "' is out of range");
  }
  return v;
}

int64_t whole(const json& j, const char* key, double lo, double hi) {
  const double v = field(j, key, lo, hi);
  if (v != std::floor(v)) throw std::invalid_argument(std::string("'") + key + "' is not whole");
  return static_cast<int64_t>(v);
}

}  // namespace

Result<CaptureMeta> CaptureMeta::from_json(const std::string& text, const std::string& what) {
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return Error{what + ": expected a JSON object"};
  try {
    CaptureMeta m;
    const auto name = j.find("name");
    if (name == j.end() || !name->is_string() || !is_capture_name(name->get<std::string>()))
      return Error{what + ": 'name' must be a capture name such as f0001-000001.png"};
    m.name = name->get<std::string>();
    m.flight = static_cast<int>(whole(j, "flight", 0, 1e9));
    m.seq = whole(j, "seq", 1, 9e15);
    m.t_ns = whole(j, "t_ns", 0, 9.2e18);
    m.lat_deg = field(j, "lat_deg", -90, 90);
    m.lon_deg = field(j, "lon_deg", -180, 180);
    m.alt_m = field(j, "alt_m", -1e4, 1e5);
    m.roll_deg = field(j, "roll_deg", -180, 180);
    m.pitch_deg = field(j, "pitch_deg", -90, 90);
    m.yaw_deg = field(j, "yaw_deg", -180, 180);
    m.width_px = static_cast<int>(whole(j, "width_px", 1, 1 << 14));
    m.height_px = static_cast<int>(whole(j, "height_px", 1, 1 << 14));
    if (m.name != capture_name(m.flight, m.seq))
      return Error{what + ": 'name' " + m.name + " does not match its flight and seq"};
    return m;
  } catch (const std::invalid_argument& e) {
    return Error{what + ": " + e.what()};
  }
}

}  // namespace aerie::payload
