#include "aerie/sim/scenario.hpp"

#include <cmath>
#include <filesystem>

#include "aerie/core/duration_text.hpp"
#include "aerie/core/text.hpp"
#include "aerie/geometry/rotation.hpp"

namespace aerie::sim {

using geometry::deg_to_rad;
using params::Bounds;

Eigen::Vector3d MagneticField::field_W() const {
  const double h = strength_ut * std::cos(inclination_rad);
  return {h * std::sin(declination_rad), h * std::cos(declination_rad),
          -strength_ut * std::sin(inclination_rad)};
}

bool PadParams::contains(const Eigen::Vector3d& p_W) const {
  const double dx = p_W.x() - x_m, dy = p_W.y() - y_m;
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const double u = c * dx + s * dy, v = -s * dx + c * dy;  // in the pad frame
  return std::abs(u) <= 0.5 * size_m && std::abs(v) <= 0.5 * size_m;
}

namespace {

// The file a path key names, relative to the scenario's folder; refused here,
// naming the key, when it is a directory (its loader, later, could only say
// that the folder is not a YAML file). A missing file is left to the loader,
// whose message names the path.
std::string resolve(const params::Reader& r, std::string_view key, const std::string& base_dir) {
  const std::string value = r.text(key);
  const std::filesystem::path p(value);
  const std::string path = p.is_absolute() || r.overridden(key)
                               ? value
                               : (std::filesystem::path(base_dir) / p).lexically_normal().string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    r.fail(key, "'" + printable(path) + "' is a directory; expected a file");
  }
  return path;
}

double noise_scale(const params::Reader& root, std::string_view section) {
  const auto s = root.optional_section(section);
  if (!s) return 1.0;
  // A sensor up to 100 times noisier than its vehicle file's model: beyond
  // that the noise swamps every measurement and no estimator is tested.
  const double k = s->number("noise_scale", Bounds::closed(0, 100));
  s->finish();
  return k;
}

// One entry of `operator:`, e.g. {at_s: 3600, upload: ../missions/square.yaml}
// or {at_s: 7200, command: end}; entries come in time order.
OperatorAction read_operator_action(const params::Reader& a, const std::string& base_dir,
                                    double after_s) {
  OperatorAction op;
  op.at_s = a.number("at_s", Bounds::closed(after_s, kMaxRunSeconds));
  const bool upload = a.has("upload");
  if (upload == a.has("command")) a.fail("give either upload (a mission file) or command");
  if (upload) {
    op.kind = OperatorActionKind::kUploadMission;
    op.mission_path = resolve(a, "upload", base_dir);
    try {
      op.mission_text = params::Reader::read_text_file(op.mission_path);
    } catch (const params::ConfigError& e) {
      a.fail("upload", e.what());
    }
  } else {
    const std::string c = a.choice("command", {"start", "end", "pause", "resume"});
    op.kind = c == "start"   ? OperatorActionKind::kStart
              : c == "end"   ? OperatorActionKind::kEnd
              : c == "pause" ? OperatorActionKind::kPause
                             : OperatorActionKind::kResume;
  }
  a.finish();
  return op;
}

Scenario read_scenario(const params::Reader& r, const std::string& base_dir) {
  Scenario sc;
  sc.name = r.text("name");
  sc.seed = static_cast<uint64_t>(r.integer("seed", Bounds::non_negative()));
  sc.vehicle_path = resolve(r, "vehicle", base_dir);
  sc.mission_path = resolve(r, "mission", base_dir);
  if (const auto text = r.optional_text("duration")) {
    auto d = parse_duration(*text);
    if (!d) r.fail("duration", d.error().message);
    sc.duration = *d;
  }
  if (auto o = r.optional_section("origin")) {
    sc.origin.lat_deg = o->number("lat_deg", Bounds::closed(-90, 90));
    sc.origin.lon_deg = o->number("lon_deg", Bounds::closed(-180, 180));
    sc.origin.alt_m = o->number("alt_m", Bounds::closed(-500, 9000));
    o->finish();
  }
  if (auto m = r.optional_section("magnetic_field")) {
    sc.magnetic_field.declination_rad =
        deg_to_rad(m->number("declination_deg", Bounds::closed(-180, 180)));
    sc.magnetic_field.inclination_rad =
        deg_to_rad(m->number("inclination_deg", Bounds::closed(-90, 90)));
    sc.magnetic_field.strength_ut = m->number("strength_ut", Bounds::positive());
    m->finish();
  }
  {
    const params::Reader pad = r.section("pad");
    // Within the 10 km that missions are bounded to.
    sc.pad.x_m = pad.number("x", Bounds::closed(-10000, 10000));
    sc.pad.y_m = pad.number("y", Bounds::closed(-10000, 10000));
    sc.pad.yaw_rad = deg_to_rad(pad.number("yaw_deg", Bounds::closed(-360, 360)));
    // The charging surface: at most 5 m across (its texture is drawn at 1.5 mm).
    sc.pad.size_m = pad.number_or("size_m", 0.9, Bounds::open_closed(0.0, 5.0));
    sc.pad.dust_probability = pad.number_or("dust_probability", 0.0, Bounds::closed(0, 1));
    pad.finish();
  }
  sc.initial_soc = r.number_or("initial_soc", 1.0, Bounds::closed(0, 1));
  sc.navigation = r.choice_or("navigation", "ekf", {"ekf", "truth"}) == "truth" ? Navigation::kTruth
                                                                                : Navigation::kEkf;
  {
    const params::Reader w = r.section("wind");
    sc.wind.mean_speed_mps = w.number("mean_kmh", Bounds::closed(0, 150)) / 3.6;
    sc.wind.turbulence = w.number("turbulence", Bounds::closed(0, 5));
    sc.wind.initial_direction_rad =
        deg_to_rad(w.number_or("direction_deg", 0.0, Bounds::closed(-360, 360)));
    sc.wind.direction_walk_radps =
        deg_to_rad(w.number_or("direction_walk_deg_per_sqrt_s", 3.0, Bounds::non_negative()));
    for (const auto& point : w.optional_list("schedule")) {
      WindSchedulePoint p;
      const double after = sc.wind.schedule.empty() ? 0.0 : sc.wind.schedule.back().at_s / 3600.0;
      p.at_s = 3600.0 * point.number("at_h", sc.wind.schedule.empty()
                                                 ? Bounds::non_negative()
                                                 : Bounds{after, Bounds::kInf, true, false});
      p.mean_speed_mps = point.number("mean_kmh", Bounds::closed(0, 150)) / 3.6;
      p.turbulence = point.number_or("turbulence", sc.wind.turbulence, Bounds::closed(0, 5));
      point.finish();
      sc.wind.schedule.push_back(p);
    }
    w.finish();
  }
  sc.imu_noise_scale = noise_scale(r, "imu");
  sc.gps_noise_scale = noise_scale(r, "gps");
  sc.baro_noise_scale = noise_scale(r, "baro");
  sc.mag_noise_scale = noise_scale(r, "mag");
  for (const auto& f : r.optional_list("faults")) sc.faults.push_back(read_fault(f));
  sc.bundle_path = resolve(r, "bundle", base_dir);
  if (auto cam = r.optional_section("camera")) {
    sc.illumination = cam->number("illumination", Bounds::open_closed(0, 10));
    sc.illumination_walk = cam->number_or("illumination_walk", 0.0, Bounds::closed(0, 1));
    cam->finish();
  }
  if (auto link = r.optional_section("link")) {
    // 802.11ac's fastest is a few Gbit/s.
    sc.link_mbps = link->number("mbps", Bounds::open_closed(0, 10000));
    link->finish();
  }
  if (auto p = r.optional_section("payload")) {
    // As the vehicle file's payload.store.quota_mb: 1 MB to 1 TB.
    sc.payload_store_quota_bytes =
        static_cast<int64_t>(p->number("store_quota_mb", Bounds::closed(1, 1e6)) * 1e6);
    p->finish();
  }
  for (const auto& a : r.optional_list("operator")) {
    const double after = sc.operator_actions.empty() ? 0.0 : sc.operator_actions.back().at_s;
    sc.operator_actions.push_back(read_operator_action(a, base_dir, after));
  }
  r.finish();
  sc.effective_yaml = r.dump();
  return sc;
}

}  // namespace

Result<Scenario> load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  const std::string base = std::filesystem::path(path).parent_path().string();
  return params::load<Scenario>(
      path, [&](params::Reader& r) { return read_scenario(r, base.empty() ? "." : base); },
      overrides);
}

const char* to_string(Navigation n) {
  return n == Navigation::kTruth ? "truth" : "ekf";
}

}  // namespace aerie::sim
