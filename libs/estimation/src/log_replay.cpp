#include "aerie/estimation/log_replay.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "aerie/geometry/frames.hpp"
#include "aerie/geometry/rotation.hpp"

namespace aerie::estimation {

namespace fs = std::filesystem;
using Eigen::Vector3d;

namespace {

// Rows of whitespace-separated numbers; every row must have at least
// `min_cols` finite numbers.
Result<std::vector<std::vector<double>>> read_table(const fs::path& path, size_t min_cols) {
  std::ifstream in(path);
  if (!in) return Error{path.string() + ": cannot open the file for reading"};
  std::vector<std::vector<double>> rows;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream ss(line);
    std::vector<double> row;
    std::string tok;
    while (ss >> tok) {
      char* end = nullptr;
      const double v = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0' || !std::isfinite(v)) {
        return Error{path.string() + ":" + std::to_string(n) + ": '" + tok + "' is not a number"};
      }
      row.push_back(v);
    }
    if (row.size() < min_cols) {
      return Error{path.string() + ":" + std::to_string(n) + ": expected at least " +
                   std::to_string(min_cols) + " columns, got " + std::to_string(row.size()) +
                   " (truncated row?)"};
    }
    if (!rows.empty() && row[0] < rows.back()[0]) {
      return Error{path.string() + ":" + std::to_string(n) + ": time goes backwards"};
    }
    rows.push_back(std::move(row));
  }
  if (rows.empty()) return Error{path.string() + ": no data rows"};
  return rows;
}

Timestamp ms(double t) {
  return Timestamp::from_seconds(t * 1e-3);
}

}  // namespace

Result<FlightLog> read_inertialnav_log(const std::string& dir) {
  const fs::path d(dir);
  if (!fs::is_directory(d)) return Error{dir + ": not a directory (unzip the log first)"};
  FlightLog log;
  auto imu = read_table(d / "IMU.txt", 8);
  if (!imu) return imu.error();
  for (const auto& r : *imu) {
    msgs::ImuSample s;
    s.t = ms(r[0]);
    s.w_B = geometry::frd_to_flu(Vector3d(r[2], r[3], r[4]));
    s.f_B = geometry::frd_to_flu(Vector3d(r[5], r[6], r[7]));
    log.imu.push_back(s);
  }
  auto gps = read_table(d / "GPS.txt", 13);
  if (!gps) return gps.error();
  for (const auto& r : *gps) {
    msgs::GpsFix f;
    f.t = ms(r[0]);
    f.fix = r[1] >= 3 ? msgs::GpsFixType::kFix3d : msgs::GpsFixType::kNone;
    f.lat_deg = r[6];
    f.lon_deg = r[7];
    f.alt_m = r[8];
    // Ground speed and course (clockwise from north), vertical speed down.
    const double course = geometry::deg_to_rad(r[11]);
    f.v_W = Vector3d(r[10] * std::sin(course), r[10] * std::cos(course), -r[12]);
    log.gps.push_back(f);
  }
  auto mag = read_table(d / "MAG.txt", 8);
  if (!mag) return mag.error();
  for (const auto& r : *mag) {
    msgs::MagSample m;
    m.t = ms(r[0]);
    // milligauss minus the autopilot's offsets -> gauss -> uT (1 G = 100 uT).
    const Vector3d frd(r[2] - r[5], r[3] - r[6], r[4] - r[7]);
    m.m_B_uT = geometry::frd_to_flu(frd) * 0.1;
    log.mag.push_back(m);
  }
  if (fs::exists(d / "NTUN.txt")) {
    auto ntun = read_table(d / "NTUN.txt", 9);
    if (!ntun) return ntun.error();
    for (const auto& r : *ntun) {
      if (r[8] == 0.0) continue;  // no barometer reading in this row
      msgs::BaroSample b;
      b.t = ms(r[0]);
      b.pressure_pa = 101325.0 * std::pow(1.0 - 2.25577e-5 * r[8], 5.25588);
      log.baro.push_back(b);
    }
  }
  if (fs::exists(d / "GPOSonboard.txt")) {
    auto ref = read_table(d / "GPOSonboard.txt", 7);
    if (!ref) return ref.error();
    for (const auto& r : *ref) {
      log.reference.push_back(
          {ms(r[0]), r[1], r[2], r[3], geometry::ned_to_enu(Vector3d(r[4], r[5], r[6]))});
    }
  }
  return log;
}

ReplayReport replay(const FlightLog& log, const EstimatorParams& params, const ReplayOptions& o) {
  ReplayReport rep;
  // The datum: the first 3-D fix.
  Site site;
  for (const auto& g : log.gps) {
    if (g.fix == msgs::GpsFixType::kFix3d) {
      site.lat_deg = g.lat_deg, site.lon_deg = g.lon_deg, site.alt_m = g.alt_m;
      break;
    }
  }
  // The site field: direction from declination/inclination, strength from the data.
  double strength = 0.0;
  for (const auto& m : log.mag) strength += (m.m_B_uT - params.mag_hard_iron_ut).norm();
  strength /= static_cast<double>(std::max<size_t>(1, log.mag.size()));
  const double dec = geometry::deg_to_rad(o.declination_deg),
               inc = geometry::deg_to_rad(o.inclination_deg);
  site.field_W_ut = strength * Vector3d(std::cos(inc) * std::sin(dec),
                                        std::cos(inc) * std::cos(dec), -std::sin(inc));
  EstimatorParams p = params;
  p.imu_timeout_s = 0.5;  // the log's IMU runs at ~37 Hz
  p.gps_timeout_s = 2.0;
  Estimator est(p, site);
  GeographicLib::LocalCartesian local(site.lat_deg, site.lon_deg, site.alt_m);

  size_t ig = 0, im = 0, ib = 0, ir = 0;
  double sum_h = 0, sum_v = 0, sum_vel = 0;
  std::optional<msgs::StateEstimate> prev;
  for (const auto& s : log.imu) {
    // Feed every aiding measurement sampled up to this IMU sample first.
    while (ig < log.gps.size() && log.gps[ig].t <= s.t) est.add_gps(log.gps[ig++]);
    while (im < log.mag.size() && log.mag[im].t <= s.t) est.add_mag(log.mag[im++]);
    while (ib < log.baro.size() && log.baro[ib].t <= s.t) est.add_baro(log.baro[ib++]);
    est.add_imu(s);
    if (!est.initialised()) continue;
    const msgs::StateEstimate e = est.estimate();
    rep.finite =
        rep.finite && e.p_WB.allFinite() && e.v_WB.allFinite() && e.q_WB.coeffs().allFinite();
    if (prev) {
      // A jump is a change of position the estimated velocity does not explain.
      const double dt = (e.t - prev->t).seconds();
      const double jump = (e.p_WB - prev->p_WB - 0.5 * (e.v_WB + prev->v_WB) * dt).norm();
      rep.max_jump_m = std::max(rep.max_jump_m, jump);
    }
    prev = e;
    while (ir < log.reference.size() && log.reference[ir].t <= s.t) {
      const ReferenceSample& r = log.reference[ir++];
      if ((s.t - r.t).seconds() > 0.05) continue;  // compare only close in time
      Vector3d p_ref;
      local.Forward(r.lat_deg, r.lon_deg, r.alt_m, p_ref.x(), p_ref.y(), p_ref.z());
      const Vector3d d = e.p_WB - p_ref;
      sum_h += d.head<2>().squaredNorm();
      sum_v += d.z() * d.z();
      sum_vel += (e.v_WB - r.v_W).squaredNorm();
      ++rep.compared;
    }
  }
  rep.duration_s = log.imu.empty() ? 0.0 : (log.imu.back().t - log.imu.front().t).seconds();
  rep.has_reference = rep.compared > 0;
  if (rep.compared > 0) {
    rep.pos_h_rms_m = std::sqrt(sum_h / rep.compared);
    rep.pos_v_rms_m = std::sqrt(sum_v / rep.compared);
    rep.vel_rms_mps = std::sqrt(sum_vel / rep.compared);
  }
  rep.gps_rejected = est.health().gps_rejected;
  rep.gps_used = static_cast<int>(ig) - rep.gps_rejected;
  return rep;
}

}  // namespace aerie::estimation
