#include "aerie/estimation/inertialnav_log.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "aerie/core/text.hpp"
#include "aerie/geometry/frames.hpp"
#include "aerie/geometry/rotation.hpp"

namespace aerie::estimation {

namespace fs = std::filesystem;
using Eigen::Vector3d;

namespace {

// What a column may hold: a sensor's full scale, a coordinate's range. A
// value beyond it is a corrupt row, refused where it is read.
struct ColumnRange {
  size_t first, last;  // columns, inclusive
  double lo, hi;
  const char* what;
};

// The time column (ms) of every file: from 0 to about 30 years.
constexpr ColumnRange kTimeMs{0, 0, 0.0, 1e12, "a time in ms"};
// MEMS full scales: 2000 deg/s, 16 g.
constexpr ColumnRange kGyroRadps{2, 4, -35.0, 35.0, "a rate in rad/s (full scale 2000 deg/s)"};
constexpr ColumnRange kAccelMps2{5, 7, -160.0, 160.0, "a specific force in m/s^2 (16 g)"};
constexpr ColumnRange kLatDeg{6, 6, -90.0, 90.0, "a latitude in degrees"};
constexpr ColumnRange kLonDeg{7, 7, -180.0, 180.0, "a longitude in degrees"};
constexpr ColumnRange kAltM{8, 8, -1000.0, 20000.0, "an altitude in m"};
constexpr ColumnRange kGroundSpeed{10, 10, 0.0, 200.0, "a ground speed in m/s"};
constexpr ColumnRange kRawVelocity{4, 6, -200.0, 200.0, "a velocity in m/s"};
constexpr ColumnRange kMagMg{2, 7, -20000.0, 20000.0, "a field in milligauss"};

// The largest table read: 256 MiB, about ten hours of IMU rows at 200 Hz.
constexpr uintmax_t kMaxTableBytes = uintmax_t{256} << 20;

// Rows of whitespace-separated numbers; every row must have at least
// `min_cols` finite numbers, each column within its range.
Result<std::vector<std::vector<double>>> read_table(const fs::path& path, size_t min_cols,
                                                    std::initializer_list<ColumnRange> ranges,
                                                    bool time_ordered = true) {
  // Only regular files, and of bounded size: the rows are held in memory.
  std::error_code ec;
  if (!fs::exists(path, ec)) return Error{path.string() + ": no such file in the log folder"};
  if (!fs::is_regular_file(path, ec)) {
    return Error{path.string() + ": not a regular file (a log table must be a text file)"};
  }
  if (fs::file_size(path, ec) > kMaxTableBytes) {
    return Error{path.string() + ": larger than " + std::to_string(kMaxTableBytes >> 20) +
                 " MiB, more than a log table of many hours"};
  }
  std::ifstream in(path);
  if (!in) {
    return Error{path.string() + ": cannot open the file for reading (" + std::strerror(errno) +
                 ")"};
  }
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
        return Error{path.string() + ":" + std::to_string(n) + ": '" + printable(tok) +
                     "' is not a number"};
      }
      row.push_back(v);
    }
    if (row.size() < min_cols) {
      return Error{path.string() + ":" + std::to_string(n) + ": expected at least " +
                   std::to_string(min_cols) + " columns, got " + std::to_string(row.size()) +
                   " (truncated row?)"};
    }
    for (const ColumnRange& c : ranges) {
      for (size_t k = c.first; k <= c.last && k < row.size(); ++k) {
        if (row[k] < c.lo || row[k] > c.hi) {
          char why[160];
          std::snprintf(why, sizeof why, ": column %zu is %g, expected %s within [%g, %g]", k + 1,
                        row[k], c.what, c.lo, c.hi);
          return Error{path.string() + ":" + std::to_string(n) + why};
        }
      }
    }
    if (time_ordered && !rows.empty() && row[0] < rows.back()[0]) {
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

// All numbers of a file, in order (timing.txt holds one per line).
Result<std::vector<double>> read_numbers(const fs::path& path) {
  auto rows = read_table(path, 1, {}, /*time_ordered=*/false);
  if (!rows) return rows.error();
  std::vector<double> v;
  for (const auto& r : *rows) v.insert(v.end(), r.begin(), r.end());
  return v;
}

}  // namespace

Result<FlightLog> read_inertialnav_log(const std::string& dir) {
  const fs::path d(dir);
  if (!fs::is_directory(d)) return Error{dir + ": not a directory (unzip the log first)"};
  FlightLog log;
  auto imu = read_table(d / "IMU.txt", 8, {kTimeMs, kGyroRadps, kAccelMps2});
  if (!imu) return imu.error();
  for (const auto& r : *imu) {
    msgs::ImuSample s;
    s.t = ms(r[0]);
    s.w_B = geometry::frd_to_flu(Vector3d(r[2], r[3], r[4]));
    s.f_B = geometry::frd_to_flu(Vector3d(r[5], r[6], r[7]));
    log.imu.push_back(s);
  }
  auto gps = read_table(d / "GPS.txt", 13, {kTimeMs, kLatDeg, kLonDeg, kAltM, kGroundSpeed});
  if (!gps) return gps.error();
  // GPSraw.txt, where present, has the receiver's NED velocity row by row
  // (the original harness prefers it). Without it, velocity comes from ground
  // speed and course; the course column is in degrees in quad106 but in
  // radians in f450 (its values span 0..6.28), so the raw file is the safe source.
  std::vector<std::vector<double>> raw;
  if (fs::exists(d / "GPSraw.txt")) {
    auto r = read_table(d / "GPSraw.txt", 7, {kTimeMs, kRawVelocity});
    if (!r) return r.error();
    if (r->size() != gps->size()) {
      return Error{(d / "GPSraw.txt").string() + ": " + std::to_string(r->size()) +
                   " rows, but GPS.txt has " + std::to_string(gps->size()) +
                   " (expected one raw row per fix)"};
    }
    raw = std::move(*r);
    log.gps_velocity_ned = true;
  }
  for (size_t i = 0; i < gps->size(); ++i) {
    const auto& r = (*gps)[i];
    msgs::GpsFix f;
    f.t = ms(r[0]);
    f.fix = r[1] >= 3 ? msgs::GpsFixType::kFix3d : msgs::GpsFixType::kNone;
    f.lat_deg = r[6];
    f.lon_deg = r[7];
    f.alt_m = r[8];
    if (!raw.empty()) {
      if (std::abs(raw[i][0] - r[0]) > 1.0) {
        return Error{(d / "GPSraw.txt").string() + ":" + std::to_string(i + 1) +
                     ": time does not match GPS.txt's row (expected " + std::to_string(r[0]) +
                     " ms)"};
      }
      f.v_W = geometry::ned_to_enu(Vector3d(raw[i][4], raw[i][5], raw[i][6]));
    } else {
      // Ground speed and course (clockwise from north, degrees), vertical speed down.
      const double course = geometry::deg_to_rad(r[11]);
      f.v_W = Vector3d(r[10] * std::sin(course), r[10] * std::cos(course), -r[12]);
    }
    log.gps.push_back(f);
  }
  auto mag = read_table(d / "MAG.txt", 8, {kTimeMs, kMagMg});
  if (!mag) return mag.error();
  for (const auto& r : *mag) {
    msgs::MagSample m;
    m.t = ms(r[0]);
    // milligauss minus the autopilot's offsets -> uT (1 mG = 0.1 uT).
    const Vector3d frd(r[2] - r[5], r[3] - r[6], r[4] - r[7]);
    m.m_B_uT = geometry::frd_to_flu(frd) * 0.1;
    log.mag.push_back(m);
  }
  if (fs::exists(d / "NTUN.txt")) {
    auto ntun = read_table(d / "NTUN.txt", 9, {kTimeMs, kAltM});
    if (!ntun) return ntun.error();
    for (const auto& r : *ntun) {
      if (r[8] == 0.0) continue;  // no barometer reading in this row
      msgs::BaroSample b;
      b.t = ms(r[0]);
      // Column 8 is the barometric altitude: back to the ISA pressure the
      // estimator's barometer model expects.
      b.pressure_pa = 101325.0 * std::pow(1.0 - 2.25577e-5 * r[8], 5.25588);
      log.baro.push_back(b);
    }
  }
  if (fs::exists(d / "GPOSonboard.txt")) {
    auto ref = read_table(d / "GPOSonboard.txt", 7, {kTimeMs});
    if (!ref) return ref.error();
    for (const auto& r : *ref) {
      log.reference.push_back(
          {ms(r[0]), r[1], r[2], r[3], geometry::ned_to_enu(Vector3d(r[4], r[5], r[6]))});
    }
  }
  if (fs::exists(d / "timing.txt")) {
    // align, start, end [s]; delays of GPS velocity, GPS position, height,
    // magnetometer [ms]; ...
    auto t = read_numbers(d / "timing.txt");
    if (!t) return t.error();
    if (t->size() < 7) {
      return Error{(d / "timing.txt").string() + ": expected at least 7 numbers, got " +
                   std::to_string(t->size())};
    }
    for (int k = 3; k <= 6; ++k) {
      if ((*t)[k] < 0.0 || (*t)[k] > 1000.0) {
        return Error{(d / "timing.txt").string() + ": number " + std::to_string(k + 1) +
                     " is a sensor delay in ms, expected 0..1000"};
      }
    }
    log.delays = {(*t)[4] * 1e-3, (*t)[3] * 1e-3, (*t)[5] * 1e-3, (*t)[6] * 1e-3};
  }
  return log;
}

}  // namespace aerie::estimation
