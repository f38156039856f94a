#include "aerie/runtime/fault_matrix.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "aerie/core/params.hpp"
#include "aerie/guidance/mission_file.hpp"

namespace aerie::runtime {

using params::Bounds;

std::string_view to_string(SafeOutcome o) {
  switch (o) {
    case SafeOutcome::kContinue:
      return "continue";
    case SafeOutcome::kReturn:
      return "return";
    case SafeOutcome::kSearch:
      return "search";
    case SafeOutcome::kLandInPlace:
      return "land_in_place";
    case SafeOutcome::kEmergencyControl:
      return "emergency_control";
    case SafeOutcome::kStayOnPad:
      return "stay_on_pad";
  }
  return "?";
}

namespace {

constexpr std::array kOutcomes{SafeOutcome::kContinue,         SafeOutcome::kReturn,
                               SafeOutcome::kSearch,           SafeOutcome::kLandInPlace,
                               SafeOutcome::kEmergencyControl, SafeOutcome::kStayOnPad};

SafeOutcome read_outcome(const params::Reader& r, std::string_view key) {
  const std::string s = r.choice(
      key, {"continue", "return", "search", "land_in_place", "emergency_control", "stay_on_pad"});
  for (SafeOutcome o : kOutcomes) {
    if (to_string(o) == s) return o;
  }
  return SafeOutcome::kContinue;  // not reached: choice() accepted only these
}

FaultMatrix read_matrix(params::Reader& r, const std::string& base_dir) {
  FaultMatrix m;
  m.base_scenario = (std::filesystem::path(base_dir) / r.text("base")).lexically_normal().string();
  m.flights = static_cast<int>(r.integer("flights", Bounds::closed(1, 100)));
  m.duration_s = r.number("duration_h", Bounds::positive()) * 3600.0;
  for (double s : r.number_list("seeds", 1, Bounds::closed(0, 1e9))) {
    m.seeds.push_back(static_cast<uint64_t>(s));
  }
  m.margin_m = r.number("fly_away_margin_m", Bounds::positive());
  for (const params::Reader& row : r.list("rows", 1)) {
    FaultMatrixRow f;
    f.name = row.text("name");
    f.fault = row.text("fault");
    f.at_s = row.number("at_s", Bounds::non_negative());
    f.why = row.text("why");
    const params::Reader e = row.section("expect");
    for (size_t i = 0; i < kMatrixPhases.size(); ++i) {
      f.expect[i] = read_outcome(e, sim::to_string(kMatrixPhases[i]));
    }
    e.finish();
    row.finish();
    m.rows.push_back(std::move(f));
  }
  r.finish();
  return m;
}

}  // namespace

Result<FaultMatrix> load_fault_matrix(const std::string& path) {
  const std::string base = std::filesystem::path(path).parent_path().string();
  return params::load<FaultMatrix>(
      path, [&](params::Reader& r) { return read_matrix(r, base.empty() ? "." : base); });
}

std::string cell_override(const FaultMatrixRow& row, sim::FaultPhase phase) {
  std::string f = row.fault;
  const auto close = f.rfind('}');
  std::ostringstream extra;
  extra << ", at_s: " << row.at_s << ", phase: " << sim::to_string(phase) << "}";
  f = f.substr(0, close) + extra.str();
  return "faults=[" + f + "]";
}

NominalFlight nominal_flight(const guidance::Trajectory& mission, const Eigen::Vector2d& home_xy) {
  NominalFlight n;
  n.mission_s = mission.duration();
  for (double t = 0.0; t <= n.mission_s; t += 0.1) {
    n.far_m = std::max(n.far_m, (mission.sample(t).p_WB.head<2>() - home_xy).norm());
  }
  return n;
}

CellVerdict judge_cell(const AutonomyRunReport& run, const NominalFlight& nominal,
                       double margin_m) {
  CellVerdict v;
  v.crashed = run.crashes > 0;
  const double nominal_far = nominal.far_m, nominal_mission_s = nominal.mission_s;
  bool away = false, searched = false, cut_short = false;
  for (const auto& f : run.flights) {
    v.max_distance_m = std::max(v.max_distance_m, f.max_distance_m);
    away = away || f.outcome == "emergency" || f.outcome == "off_pad";
    searched = searched || (f.engine.searched && f.outcome == "pad");
    cut_short = cut_short || (f.outcome == "pad" && f.engine.mission_s < nominal_mission_s - 2.0);
  }
  v.fly_away = v.max_distance_m > nominal_far + margin_m;
  bool lost = false;
  for (const auto& e : run.events) {
    lost = lost || e.event == "state_estimate_lost";
    if (e.from != e.to && e.event != "start" && e.event != "takeoff_done" &&
        e.event != "mission_done" && e.event != "touchdown" && e.event != "charging_complete" &&
        e.event != "mission_end_command") {
      v.detail += e.event + (e.detail.empty() ? "" : " (" + e.detail + ")") + "; ";
    }
  }
  if (lost) {
    v.outcome = SafeOutcome::kEmergencyControl;
  } else if (away) {
    v.outcome = SafeOutcome::kLandInPlace;
  } else if (run.final_state == "grounded" || run.final_state == "standby") {
    v.outcome = SafeOutcome::kStayOnPad;
  } else if (cut_short) {
    v.outcome = SafeOutcome::kReturn;
  } else if (searched) {
    v.outcome = SafeOutcome::kSearch;
  }
  return v;
}

Result<CellVerdict> fly_cell(const FaultMatrix& m, const FaultMatrixRow& row, sim::FaultPhase phase,
                             uint64_t seed) {
  auto scenario = sim::load_scenario(m.base_scenario,
                                     {"seed=" + std::to_string(seed), cell_override(row, phase)});
  if (!scenario) return scenario.error();
  auto vehicle = load_vehicle_config(scenario->vehicle_path);
  if (!vehicle) return vehicle.error();
  auto mission =
      guidance::load_mission_file(scenario->mission_path, mission_context(*scenario, *vehicle));
  if (!mission) return mission.error();
  auto planned = guidance::build_mission_trajectory(*mission, vehicle->limits, vehicle->planner);
  if (!planned) return planned.error();
  AutonomyRunOptions o;
  o.duration_s = m.duration_s;
  o.max_flights = m.flights;
  auto run = run_autonomy(*vehicle, *scenario, *mission, o);
  if (!run) return run.error();
  CellVerdict v = judge_cell(*run, nominal_flight(*planned, Eigen::Vector2d::Zero()), m.margin_m);
  v.crash_reason = run->crash_reason.value_or("");
  return v;
}

std::string fault_matrix_table(const FaultMatrix& m) {
  std::ostringstream t;
  t << "| fault | takeoff | mission | approach | final descent | charging |\n";
  t << "|---|---|---|---|---|---|\n";
  for (const auto& row : m.rows) {
    t << "| `" << row.name << "` ";
    for (SafeOutcome o : row.expect) t << "| " << to_string(o) << " ";
    t << "|\n";
  }
  return t.str();
}

}  // namespace aerie::runtime
