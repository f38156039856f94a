#include "run_view.hpp"

#include <cmath>
#include <numbers>

namespace aerie::runtime::detail {

using Eigen::Vector3d;

namespace {

FramePose pose_of(const geometry::Pose& T) {
  return {T.p, T.q};
}

}  // namespace

void world_setup(RunSetup& s, const sim::Scenario& scenario, const estimation::Site& site) {
  s.scenario = scenario.name;
  s.T_WP.p = Vector3d(scenario.pad.x_m, scenario.pad.y_m, 0.0);
  s.T_WP.q = Eigen::Quaterniond(Eigen::AngleAxisd(scenario.pad.yaw_rad, Vector3d::UnitZ()));
  s.pad_size_m = scenario.pad.size_m;
  s.origin_lat_deg = site.lat_deg;
  s.origin_lon_deg = site.lon_deg;
  s.origin_alt_m = site.alt_m;
}

void world_tick(RunTick& k, Timestamp t, const sim::Simulator& sim) {
  k.t = t;
  const sim::BodyState& truth = sim.state();
  k.T_WB = {truth.p_WB, truth.q_WB};
  k.v_WB = truth.v_WB;
  k.soc = sim.battery().state_of_charge();
  k.voltage_v = sim.battery().terminal_voltage();
  k.current_a = sim.battery().current();
  k.charging = sim.charger_state() == msgs::ChargerState::kConstantCurrent ||
               sim.charger_state() == msgs::ChargerState::kConstantVoltage;
  k.wind_W = sim.wind_W();
  constexpr double kRpmPerRadps = 60.0 / (2.0 * std::numbers::pi);
  for (size_t i = 0; i < 4; ++i) k.rotor_rpm[i] = truth.rotor_speed_radps[i] * kRpmPerRadps;
}

std::optional<TickGps> new_fix(const EkfStateSource& ekf, Timestamp& last_gps) {
  const auto& fix = ekf.last_fix();
  if (!fix || fix->t == last_gps) return std::nullopt;
  last_gps = fix->t;
  return TickGps{fix->t, fix->lat_deg, fix->lon_deg, fix->alt_m, fix->h_acc_m, fix->v_acc_m};
}

std::array<double, 9> ekf_variances(const EkfStateSource& ekf) {
  const estimation::Covariance& P = ekf.estimator().ekf().covariance();
  std::array<double, 9> var{};
  for (int i = 0; i < 9; ++i) var[static_cast<size_t>(i)] = P(i, i);  // p, v, theta blocks
  return var;
}

std::vector<Vector3d> track_of(const guidance::Trajectory& trajectory, const Vector3d& home_W) {
  std::vector<Vector3d> track;
  if (trajectory.empty()) return track;
  const double T = trajectory.duration();
  for (double t = 0.0; t < T; t += 1.0) track.push_back(home_W + trajectory.sample(t).p_WB);
  track.push_back(home_W + trajectory.sample(T).p_WB);
  return track;
}

RunSetup setup_of(const sim::Scenario& scenario, const VehicleConfig& vehicle,
                  const vision::TagBundle& bundle, const Onboard& onboard,
                  const estimation::Site& site) {
  RunSetup s;
  world_setup(s, scenario, site);
  s.vehicle = vehicle.name;
  s.navigation = sim::to_string(scenario.navigation);
  for (const vision::BundleTag& tag : bundle.tags)
    s.tags.push_back({tag.id, tag.size_m, pose_of(tag.T_PT)});
  s.T_BC = pose_of(vehicle.camera.T_BC);
  s.camera_width_px = vehicle.camera.model.width();
  s.camera_height_px = vehicle.camera.model.height();
  if (const auto& mission = onboard.engine_config().mission)
    s.planned_W = track_of(*mission, site.home_p_WB.value_or(Vector3d::Zero()));
  return s;
}

RunTick tick_of(Timestamp t, const sim::Simulator& sim, Onboard& onboard, Timestamp& last_gps) {
  RunTick k;
  world_tick(k, t, sim);
  const msgs::StateEstimate& e = onboard.inputs().state;
  k.T_WE = {e.p_WB, e.q_WB};
  k.v_WE = e.v_WB;
  k.estimate_valid = e.valid;
  k.variance = ekf_variances(onboard.estimator());
  k.setpoint = onboard.stack().reference();
  const autonomy::MasterState state = onboard.engine().state();
  k.airborne = autonomy::MasterStateMachine::airborne(state);
  k.master = state;
  k.state = autonomy::to_string(state);
  k.gps = new_fix(onboard.estimator(), last_gps);
  const vision::PadFilter& pad = onboard.vision().filter();
  k.pad.initialised = pad.initialised();
  k.pad.converged = pad.converged();
  k.pad.p_WP = pad.p_WP();
  k.pad.yaw_rad = pad.yaw();
  for (int i = 0; i < 4; ++i) k.pad.variance[static_cast<size_t>(i)] = pad.covariance()(i, i);
  k.pad.measurements = pad.measurements();
  k.flights = onboard.engine().flight_count();
  return k;
}

std::vector<FrameTag> tags_in_raw_image(const vision::LandingVision& vision,
                                        const vision::FrameResult& r) {
  std::vector<FrameTag> tags;
  const vision::CameraModel& rectified = vision.pinhole();
  const vision::CameraModel& raw = vision.camera().model;
  for (const vision::TagDetection& d : r.detections) {
    FrameTag tag{d.id, {}};
    bool inside = true;  // a corner the raw lens model cannot place: the tag is left out
    for (size_t i = 0; i < 4 && inside; ++i) {
      const std::optional<Eigen::Vector2d> px = raw.project(rectified.unproject(d.corners[i]));
      if (px) tag.corners_px[i] = *px;
      inside = px.has_value();
    }
    if (inside) tags.push_back(tag);
  }
  return tags;
}

}  // namespace aerie::runtime::detail
