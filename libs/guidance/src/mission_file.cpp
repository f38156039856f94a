#include "aerie/guidance/mission_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "aerie/geometry/rotation.hpp"
#include "aerie/guidance/qgc_plan.hpp"

namespace aerie::guidance {

using params::Bounds;

double nominal_lap_s(const MissionSpec& spec) {
  const auto& w = spec.waypoints;
  const size_t n = w.size();
  const size_t legs = spec.repeat == Repeat::kCyclic ? n : n - 1;
  double t = 0.0;
  for (size_t k = 0; k < n; ++k) t += w[k].hover_s;
  for (size_t k = 0; k < legs; ++k) {
    t += (w[(k + 1) % n].p_W - w[k].p_W).norm() / w[k].speed_mps.value_or(spec.cruise_speed_mps);
  }
  return t;
}

std::optional<std::string> lap_too_long(const MissionSpec& spec) {
  const double lap = nominal_lap_s(spec);
  if (lap <= kMaxLapS) return std::nullopt;
  char why[160];
  std::snprintf(why, sizeof why,
                "one pass of the mission takes at least %.1f h at its speeds, over the %.0f h "
                "that any flight could last",
                lap / 3600.0, kMaxLapS / 3600.0);
  return why;
}

namespace {

// A waypoint's position: `p` in ENU metres from home, or `geo` converted
// around the station origin; exactly one of the two.
Eigen::Vector3d read_position(const params::Reader& item, const std::optional<HomeFrame>& home) {
  const bool has_p = item.has("p"), has_geo = item.has("geo");
  if (has_p == has_geo) {
    item.fail(has_p ? "geo" : "p",
              has_p ? "give the waypoint either p or geo, not both"
                    : "expected p: [x, y, z] in metres from home, or geo: [lat_deg, lon_deg, "
                      "alt_m] with the altitude above home");
  }
  if (has_p) {
    const auto p = item.numbers("p", 3, Bounds::closed(-kMaxExtentM, kMaxExtentM));
    return {p[0], p[1], p[2]};
  }
  const auto g = item.numbers("geo", 3, Bounds::any());
  if (!(std::abs(g[0]) <= 90.0)) item.fail("geo", "expected a latitude in [-90, 90] degrees");
  if (!(std::abs(g[1]) <= 180.0)) item.fail("geo", "expected a longitude in [-180, 180] degrees");
  if (!(std::abs(g[2]) <= kMaxExtentM)) {
    item.fail("geo", "expected an altitude above home within +-10 km");
  }
  if (!home) {
    item.fail("geo",
              "a geodetic waypoint needs the station origin: fly it with a scenario (its "
              "`origin`), or give --origin LAT,LON,ALT");
  }
  const Eigen::Vector3d p = home->to_enu({g[0], g[1], g[2]});
  if (!(p.cwiseAbs().maxCoeff() <= kMaxExtentM)) {
    char why[200];
    std::snprintf(why, sizeof why,
                  "the waypoint is %.1f km from the station origin (%.6f, %.6f); a mission "
                  "stays within 10 km of home",
                  p.head<2>().norm() / 1000.0, home->home().lat_deg, home->home().lon_deg);
    item.fail("geo", why);
  }
  return p;
}

// The `geofence` section: inclusion and exclusion polygons and circles in
// ENU metres from home.
Geofence read_geofence(const params::Reader& f) {
  constexpr double kReachM = 2.0 * kMaxExtentM;
  constexpr size_t kMaxZones = 100, kMaxVertices = 1000;
  Geofence g;
  const auto polygons = f.optional_list("polygons");
  const auto circles = f.optional_list("circles");
  if (polygons.size() + circles.size() > kMaxZones) {
    f.fail("expected at most " + std::to_string(kMaxZones) + " zones");
  }
  for (const auto& p : polygons) {
    FencePolygon poly;
    poly.inclusion = p.boolean("inclusion");
    const auto v = p.rows("vertices", 2, 3, kMaxVertices, Bounds::closed(-kReachM, kReachM));
    for (size_t i = 0; i + 1 < v.size(); i += 2) poly.vertices_W.emplace_back(v[i], v[i + 1]);
    p.finish();
    g.polygons.push_back(std::move(poly));
  }
  for (const auto& c : circles) {
    FenceCircle circle;
    circle.inclusion = c.boolean("inclusion");
    const auto center = c.numbers("center", 2, Bounds::closed(-kReachM, kReachM));
    circle.center_W = {center[0], center[1]};
    circle.radius_m = c.number("radius_m", Bounds::open_closed(0.0, kReachM));
    c.finish();
    g.circles.push_back(circle);
  }
  f.finish();
  return g;
}

}  // namespace

MissionSpec read_mission(const params::Reader& r, const MissionContext& context) {
  MissionSpec spec;
  spec.name = r.text("name");
  spec.cruise_speed_mps = r.number("cruise_speed_mps", Bounds::closed(kMinSpeedMps, kMaxSpeedMps));
  spec.repeat =
      r.choice("repeat", {"once", "cyclic"}) == "cyclic" ? Repeat::kCyclic : Repeat::kOnce;
  spec.corner_tolerance_m = r.number_or("corner_tolerance_m", 1.0, Bounds::open_closed(0, 100));
  spec.yaw_rad = geometry::deg_to_rad(r.number_or("yaw_deg", 0.0, Bounds::closed(-360, 360)));
  const std::vector<params::Reader> items = r.list("waypoints");
  if (items.size() > kMaxWaypoints) {
    r.fail("waypoints", "expected at most " + std::to_string(kMaxWaypoints) + " waypoints, got " +
                            std::to_string(items.size()));
  }
  std::optional<HomeFrame> home;
  if (context.origin) home.emplace(*context.origin);
  for (const auto& item : items) {
    Waypoint wp;
    wp.p_W = read_position(item, home);
    wp.hover_s = item.number_or("hover_s", 0.0, Bounds::closed(0, kMaxHoverS));
    wp.speed_mps = item.optional_number("speed_mps", Bounds::closed(kMinSpeedMps, kMaxSpeedMps));
    wp.line = item.line();
    item.finish();
    spec.waypoints.push_back(wp);
  }
  if (auto f = r.optional_section("geofence")) spec.geofence = read_geofence(*f);
  r.finish();
  if (auto problem = find_problem(spec)) {
    if (problem->waypoint >= 0) items[problem->waypoint].fail(problem->key, problem->message);
    r.fail(problem->key, problem->message);
  }
  // Bounds the planner's and `mission check`'s work, which grows with it.
  if (auto why = lap_too_long(spec)) r.fail("waypoints", *why);
  return spec;
}

std::string to_yaml(const MissionSpec& m, const std::string& header) {
  std::string out;
  for (size_t at = 0; at <= header.size() && !header.empty();) {
    const size_t end = std::min(header.find('\n', at), header.size());
    out += "# " + header.substr(at, end - at) + "\n";
    at = end + 1;
  }
  char buf[256];
  // The name is quoted as a YAML double-quoted scalar (only \ and " escaped;
  // names hold no control characters).
  std::string name;
  for (char c : m.name) {
    if (c == '"' || c == '\\') name += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) name += c;
  }
  out += "name: \"" + name + "\"\n";
  std::snprintf(buf, sizeof buf, "cruise_speed_mps: %.9g\nrepeat: %s\ncorner_tolerance_m: %.9g\n",
                m.cruise_speed_mps, m.repeat == Repeat::kCyclic ? "cyclic" : "once",
                m.corner_tolerance_m);
  out += buf;
  if (m.yaw_rad != 0.0) {
    std::snprintf(buf, sizeof buf, "yaw_deg: %.9g\n", geometry::rad_to_deg(m.yaw_rad));
    out += buf;
  }
  out += "waypoints:\n";
  for (const Waypoint& w : m.waypoints) {
    std::snprintf(buf, sizeof buf, "  - {p: [%.4f, %.4f, %.4f]", w.p_W.x(), w.p_W.y(), w.p_W.z());
    out += buf;
    if (w.hover_s > 0.0) {
      std::snprintf(buf, sizeof buf, ", hover_s: %.9g", w.hover_s);
      out += buf;
    }
    if (w.speed_mps) {
      std::snprintf(buf, sizeof buf, ", speed_mps: %.9g", *w.speed_mps);
      out += buf;
    }
    out += "}\n";
  }
  if (m.geofence.empty()) return out;
  out += "geofence:            # ENU metres from home\n";
  if (!m.geofence.polygons.empty()) out += "  polygons:\n";
  for (const FencePolygon& p : m.geofence.polygons) {
    out += std::string("    - inclusion: ") + (p.inclusion ? "true" : "false") + "\n";
    out += "      vertices: [";
    for (size_t i = 0; i < p.vertices_W.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%s[%.4f, %.4f]", i ? ", " : "", p.vertices_W[i].x(),
                    p.vertices_W[i].y());
      out += buf;
    }
    out += "]\n";
  }
  if (!m.geofence.circles.empty()) out += "  circles:\n";
  for (const FenceCircle& c : m.geofence.circles) {
    std::snprintf(buf, sizeof buf, "    - {inclusion: %s, center: [%.4f, %.4f], radius_m: %.4f}\n",
                  c.inclusion ? "true" : "false", c.center_W.x(), c.center_W.y(), c.radius_m);
    out += buf;
  }
  return out;
}

Result<MissionSpec> load_mission_file(const std::string& path, const MissionContext& context) {
  if (std::filesystem::path(path).extension() == ".plan") return import_plan_file(path, context);
  return params::load<MissionSpec>(path, [&](params::Reader& r) {
    MissionSpec spec = read_mission(r, context);
    spec.source = path;
    return spec;
  });
}

Result<MissionSpec> load_mission_text(const std::string& text, const std::string& source_name,
                                      const MissionContext& context) {
  if (text.size() > params::Reader::kMaxFileBytes)
    return Error{source_name + ": larger than a mission file can be (1 MiB)"};
  try {
    params::Reader r = params::Reader::from_string(text, source_name);
    MissionSpec spec = read_mission(r, context);
    spec.source = source_name;
    return spec;
  } catch (const params::ConfigError& e) {
    return Error{e.what()};
  }
}

}  // namespace aerie::guidance
