#include "aerie/estimation/log_replay.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "aerie/geometry/rotation.hpp"

namespace aerie::estimation {

using Eigen::Vector3d;

namespace {

struct Accumulator {
  double h2 = 0, v2 = 0, vel2 = 0, vel_h2 = 0;
  int n = 0;
  template <class C>
  void add(const C& c) {
    h2 += c.h2, v2 += c.v2, vel2 += c.vel2, vel_h2 += c.vel_h2;
    ++n;
  }
};

// Log time the vehicle first moves: the first IMU sample turning faster than
// `gyro` or whose specific force is off the first second's mean magnitude by
// more than `accel`. Empty when it never moves.
std::optional<Timestamp> first_motion(const std::vector<msgs::ImuSample>& imu, double gyro,
                                      double accel) {
  if (imu.empty()) return std::nullopt;
  double g = 0.0;
  int n = 0;
  for (const auto& s : imu) {
    if ((s.t - imu.front().t).seconds() > 1.0) break;
    g += s.f_B.norm(), ++n;
  }
  g /= n;
  for (const auto& s : imu) {
    if (s.w_B.norm() > gyro || std::abs(s.f_B.norm() - g) > accel) return s.t;
  }
  return std::nullopt;
}

// The vertical velocity's change over each `window_s` against the IMU's
// integral of upward acceleration, in flight (after the still period) and up
// to the glitch; gravity is the still period's mean upward specific force.
void imu_consistency(double window_s, ReplayReport& rep) {
  const auto& tr = rep.track;
  double g = 0.0;
  int n_g = 0;
  for (const auto& row : tr) {
    if (row.t_s >= rep.rest_to_s) break;
    g += row.f_up_mps2, ++n_g;
  }
  if (n_g == 0) return;  // no still period to take gravity from
  g /= n_g;
  const double end_s = rep.glitch_t_s.value_or(tr.back().t_s + 1.0);
  double ss = 0.0, ss_ref = 0.0;
  int n = 0, n_ref = 0;
  size_t j = 0;
  for (size_t i = 0; i < tr.size(); ++i) {
    if (tr[i].t_s < rep.rest_to_s) continue;
    j = std::max(j, i);
    while (j + 1 < tr.size() && tr[j].t_s < tr[i].t_s + window_s) ++j;
    if (tr[j].t_s < tr[i].t_s + window_s || tr[j].t_s >= end_s) break;
    double dv_imu = 0.0;  // trapezoidal integral of f_up - g over [t_i, t_j]
    for (size_t k = i + 1; k <= j; ++k) {
      dv_imu +=
          0.5 * (tr[k].f_up_mps2 + tr[k - 1].f_up_mps2 - 2.0 * g) * (tr[k].t_s - tr[k - 1].t_s);
    }
    const double d = tr[j].v_W.z() - tr[i].v_W.z() - dv_imu;
    ss += d * d, ++n;
    if (tr[i].v_ref_W && tr[j].v_ref_W) {
      const double d_ref = tr[j].v_ref_W->z() - tr[i].v_ref_W->z() - dv_imu;
      ss_ref += d_ref * d_ref, ++n_ref;
    }
  }
  if (n > 0) rep.vz_change_vs_imu_rms_mps = std::sqrt(ss / n);
  if (n_ref > 0) rep.ref_vz_change_vs_imu_rms_mps = std::sqrt(ss_ref / n_ref);
}

// Before takeoff the true velocity is zero: how far our estimate and the
// reference are from it, over the still period (from our initialisation).
void rest_figures(const FlightLog& log, const ReplayOptions& o, ReplayReport& rep) {
  const auto moved = first_motion(log.imu, o.rest_gyro_radps, o.rest_accel_mps2);
  if (!moved || rep.track.empty()) return;
  const double to = moved->seconds() - o.rest_margin_s;
  double ss = 0, ss_v = 0, ss_ref = 0, ss_ref_v = 0;
  int n = 0, n_ref = 0;
  for (const auto& row : rep.track) {
    if (row.t_s >= to) break;
    ss += row.v_W.squaredNorm(), ss_v += row.v_W.z() * row.v_W.z(), ++n;
    if (row.v_ref_W) {
      ss_ref += row.v_ref_W->squaredNorm(), ss_ref_v += row.v_ref_W->z() * row.v_ref_W->z();
      ++n_ref;
    }
  }
  if (n == 0) return;  // the log starts in flight (or we initialised after it moved)
  rep.rest_from_s = rep.track.front().t_s, rep.rest_to_s = to;
  rep.rest_vel_rms_mps = std::sqrt(ss / n), rep.rest_vel_v_rms_mps = std::sqrt(ss_v / n);
  if (n_ref > 0) {
    rep.rest_ref_vel_rms_mps = std::sqrt(ss_ref / n_ref);
    rep.rest_ref_vel_v_rms_mps = std::sqrt(ss_ref_v / n_ref);
  }
}

}  // namespace

ReplayReport replay(const FlightLog& log_in, const EstimatorParams& params,
                    const ReplayOptions& o) {
  ReplayReport rep;
  FlightLog stripped;
  if (o.ignore_delays) {
    stripped = log_in;
    stripped.delays = {};
  }
  const FlightLog& log = o.ignore_delays ? stripped : log_in;
  // The datum: the first 3-D fix.
  Site site;
  for (const auto& g : log.gps) {
    if (g.fix == msgs::GpsFixType::kFix3d) {
      site.lat_deg = g.lat_deg, site.lon_deg = g.lon_deg, site.alt_m = g.alt_m;
      break;
    }
  }
  EstimatorParams p = params;
  double strength = 0.0;
  if (o.fit_hard_iron) {
    std::vector<Vector3d> m;
    for (const auto& s : log.mag) m.push_back(s.m_B_uT);
    rep.hard_iron = fit_hard_iron(m);
    if (rep.hard_iron) {
      p.mag_hard_iron_ut = rep.hard_iron->offset;
      strength = rep.hard_iron->radius;
    }
  }
  if (strength == 0.0) {  // no fit: the mean strength of the (corrected) samples
    for (const auto& m : log.mag) strength += (m.m_B_uT - p.mag_hard_iron_ut).norm();
    strength /= static_cast<double>(std::max<size_t>(1, log.mag.size()));
  }
  // The site field: direction from declination and inclination.
  const double dec = geometry::deg_to_rad(o.declination_deg),
               inc = geometry::deg_to_rad(o.inclination_deg);
  site.field_W_ut = strength * Vector3d(std::cos(inc) * std::sin(dec),
                                        std::cos(inc) * std::cos(dec), -std::sin(inc));
  // Timeouts sized for the log's rates (its IMU runs at ~37 Hz, not 200).
  p.imu_timeout_s = std::max(p.imu_timeout_s, 0.5);
  p.gps_timeout_s = std::max(p.gps_timeout_s, 2.0);
  Estimator est(p, site);
  GeographicLib::LocalCartesian local(site.lat_deg, site.lon_deg, site.alt_m);

  auto delayed = [](Timestamp t, double delay_s) { return t - Duration::seconds(delay_s); };
  struct Compared {
    Timestamp t;
    double h2, v2, vel2, vel_h2;
  };
  std::vector<Compared> compared;
  struct GpsAfter {
    Timestamp t;
    Vector3d p_W;
  };
  std::vector<GpsAfter> fixes;  // every fed fix, for the after-glitch distances
  Timestamp streak;             // first fix of the current run of rejections
  bool in_streak = false;
  std::optional<double> height_offset;
  size_t ig = 0, im = 0, ib = 0, ir = 0;
  std::optional<msgs::StateEstimate> prev;
  std::vector<std::pair<double, Vector3d>> ref_track;  // log time [s], reference position
  for (const auto& s : log.imu) {
    // Feed every aiding measurement that reached the log by this IMU sample,
    // stamped with its sample time (the estimator fuses it there).
    for (; ig < log.gps.size() && log.gps[ig].t <= s.t; ++ig) {
      msgs::GpsFix f = log.gps[ig];
      f.t = delayed(f.t, log.delays.gps_position_s);
      const int rejected_before = est.health().gps_rejected;
      const bool was_initialised = est.initialised();
      est.add_gps(f);
      if (f.fix != msgs::GpsFixType::kFix3d || !was_initialised) continue;
      fixes.push_back({log.gps[ig].t, est.to_local(f)});
      if (est.health().gps_rejected > rejected_before) {
        if (!in_streak) streak = log.gps[ig].t, in_streak = true;
        if (!rep.glitch_t_s && (log.gps[ig].t - streak).seconds() >= o.glitch_rejection_s) {
          rep.glitch_t_s = streak.seconds();
        }
      } else {
        in_streak = false;
      }
    }
    for (; im < log.mag.size() && log.mag[im].t <= s.t; ++im) {
      msgs::MagSample m = log.mag[im];
      m.t = delayed(m.t, log.delays.mag_s);
      est.add_mag(m);
    }
    for (; ib < log.baro.size() && log.baro[ib].t <= s.t; ++ib) {
      msgs::BaroSample b = log.baro[ib];
      b.t = delayed(b.t, log.delays.baro_s);
      est.add_baro(b);
    }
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
      if (!rep.glitch_t_s)
        rep.max_jump_before_glitch_m = std::max(rep.max_jump_before_glitch_m, jump);
    }
    prev = e;
    rep.track.push_back(
        {s.t.seconds(), e.p_WB, e.v_WB, e.q_WB, (e.q_WB * s.f_B).z(), std::nullopt, std::nullopt});
    for (; ir < log.reference.size() && log.reference[ir].t <= s.t; ++ir) {
      const ReferenceSample& r = log.reference[ir];
      if ((s.t - r.t).seconds() > 0.05) continue;  // compare only close in time
      Vector3d p_ref;
      local.Forward(r.lat_deg, r.lon_deg, r.alt_m, p_ref.x(), p_ref.y(), p_ref.z());
      // The onboard estimator keeps its own height datum: remove the offset
      // between the two at the first comparison.
      if (!height_offset) height_offset = p_ref.z() - e.p_WB.z();
      p_ref.z() -= *height_offset;
      ref_track.emplace_back(s.t.seconds(), p_ref);
      rep.track.back().p_ref_W = p_ref;
      rep.track.back().v_ref_W = r.v_W;
      const Vector3d d = e.p_WB - p_ref;
      const Vector3d dv = e.v_WB - r.v_W;
      compared.push_back({s.t, d.head<2>().squaredNorm(), d.z() * d.z(), dv.squaredNorm(),
                          dv.head<2>().squaredNorm()});
    }
  }
  rest_figures(log, o, rep);
  imu_consistency(o.imu_consistency_window_s, rep);
  Accumulator before, all;
  for (const auto& c : compared) {
    all.add(c);
    if (!rep.glitch_t_s || c.t.seconds() < *rep.glitch_t_s) before.add(c);
  }
  auto rms = [](double ss, int n) { return n > 0 ? std::sqrt(ss / n) : 0.0; };
  rep.compared = before.n;
  rep.has_reference = before.n > 0;
  rep.log_has_reference = !log.reference.empty();
  rep.pos_h_rms_m = rms(before.h2, before.n);
  rep.pos_v_rms_m = rms(before.v2, before.n);
  rep.vel_rms_mps = rms(before.vel2, before.n);
  rep.vel_h_rms_mps = rms(before.vel_h2, before.n);
  rep.vel_v_rms_mps = rms(before.vel2 - before.vel_h2, before.n);
  rep.pos_h_rms_all_m = rms(all.h2, all.n);
  rep.pos_v_rms_all_m = rms(all.v2, all.n);
  rep.vel_rms_all_mps = rms(all.vel2, all.n);
  rep.reference_height_offset_m = height_offset.value_or(0.0);
  if (rep.glitch_t_s) {
    // How far the GPS got from our estimate and from the onboard one after
    // the glitch began (at the nearest earlier estimate of each).
    auto at = [](const auto& tr, double t, auto time_of) {
      auto it = std::upper_bound(tr.begin(), tr.end(), t,
                                 [&](double a, const auto& b) { return a < time_of(b); });
      return it == tr.begin() ? tr.end() : std::prev(it);
    };
    const auto row_time = [](const ReplayTrackRow& r) { return r.t_s; };
    const auto ref_time = [](const std::pair<double, Vector3d>& r) { return r.first; };
    for (const auto& f : fixes) {
      if (f.t.seconds() < *rep.glitch_t_s) continue;
      if (auto it = at(rep.track, f.t.seconds(), row_time); it != rep.track.end()) {
        rep.glitch_gps_distance_m =
            std::max(rep.glitch_gps_distance_m, (f.p_W - it->p_W).head<2>().norm());
      }
      if (auto it = at(ref_track, f.t.seconds(), ref_time); it != ref_track.end()) {
        rep.glitch_reference_gps_distance_m =
            std::max(rep.glitch_reference_gps_distance_m, (f.p_W - it->second).head<2>().norm());
      }
    }
  }
  rep.duration_s = log.imu.empty() ? 0.0 : (log.imu.back().t - log.imu.front().t).seconds();
  rep.gps_rejected = est.health().gps_rejected;
  rep.gps_used = static_cast<int>(fixes.size()) - rep.gps_rejected;
  return rep;
}

}  // namespace aerie::estimation
