#include "aerie/runtime/station_session.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "aerie/runtime/mission_check.hpp"

namespace aerie::runtime {

StationSession::StationSession(std::unique_ptr<StationLink> link, const VehicleConfig& vehicle,
                               double checkin_period_s, int mission_version,
                               guidance::MissionContext context)
    : link_(std::move(link)),
      vehicle_(vehicle),
      context_(std::move(context)),
      checkin_period_s_(checkin_period_s),
      mission_version_(mission_version) {}

void StationSession::check_in(Timestamp t, const station::CheckIn& c) {
  const auto reply = link_->check_in(c);
  if (!reply) return;  // no answer: the campaign stays as last heard
  campaign_ = reply->campaign;
  while (!flights_.empty() && link_->client().report_flight(flights_.front())) flights_.pop_front();
  if (reply->mission_version > mission_version_ && reply->mission_version != refused_version_)
    fetch_mission(t, reply->mission_version);
}

void StationSession::fetch_mission(Timestamp t, int version) {
  auto m = link_->client().mission();
  if (!m) {
    if (!link_->client().unreachable())
      notes_.push_back({t.seconds(), "mission_unreadable", m.error().message});
    return;  // asked again at the next check-in
  }
  // The station may hold a newer one than its check-in said: take that;
  // never an older one than the vehicle has (a station rebuilt from scratch).
  if (m->version <= mission_version_ || m->version == refused_version_) return;
  const std::string source = "station mission version " + std::to_string(m->version);
  const auto format = mission_format(m->format);
  Result<CheckedMission> checked =
      format ? check_mission_text(m->text, source, vehicle_, *format, context_)
             : Result<CheckedMission>(
                   Error{source + ": format '" + m->format + "' is not one this vehicle reads"});
  if (!checked) {
    refused_version_ = std::max(version, m->version);
    const std::string why = checked.error().message;
    notes_.push_back({t.seconds(), "mission_refused", why});
    // The operator learns why from the station's event log.
    (void)link_->client().event(
        t.seconds(), "mission version " + std::to_string(m->version) + " refused on board: " + why);
    return;
  }
  mission_version_ = m->version;
  autonomy::MissionUpdate u;
  u.mission = std::make_shared<const guidance::Trajectory>(std::move(checked->trajectory));
  u.cyclic = checked->spec.repeat == guidance::Repeat::kCyclic;
  if (!checked->spec.geofence.empty()) {
    u.geofence = std::make_shared<const guidance::Geofence>(checked->spec.geofence);
  }
  u.name = checked->spec.name;
  u.version = m->version;
  notes_.push_back(
      {t.seconds(), "mission_received",
       u.name + " version " + std::to_string(u.version) + ": flown from the next takeoff"});
  (void)link_->client().event(t.seconds(), "mission version " + std::to_string(u.version) +
                                               " accepted on board: flown from the next takeoff");
  mission_ = std::move(u);
}

std::optional<autonomy::MissionUpdate> StationSession::take_mission() {
  std::optional<autonomy::MissionUpdate> m;
  m.swap(mission_);
  return m;
}

std::vector<StationNote> StationSession::take_notes() {
  std::vector<StationNote> out;
  out.swap(notes_);
  return out;
}

OperatorScript::OperatorScript(std::vector<sim::OperatorAction> actions,
                               std::unique_ptr<station::StationClient> client, Timestamp from)
    : actions_(std::move(actions)), client_(std::move(client)) {
  while (next_ < actions_.size() && actions_[next_].at_s < from.seconds()) ++next_;
}

namespace {

std::string_view command_name(sim::OperatorActionKind k) {
  switch (k) {
    case sim::OperatorActionKind::kStart:
      return "start";
    case sim::OperatorActionKind::kEnd:
      return "end";
    case sim::OperatorActionKind::kPause:
      return "pause";
    case sim::OperatorActionKind::kResume:
      return "resume";
    case sim::OperatorActionKind::kUploadMission:
      break;
  }
  return "upload";
}

}  // namespace

void OperatorScript::step(Timestamp t) {
  using nlohmann::json;
  for (; next_ < actions_.size() && actions_[next_].at_s <= t.seconds(); ++next_) {
    const sim::OperatorAction& a = actions_[next_];
    if (a.kind == sim::OperatorActionKind::kUploadMission) {
      // A QGroundControl plan goes up as one (docs/mission-file.md).
      const bool plan = std::filesystem::path(a.mission_path).extension() == ".plan";
      const station::Reply r =
          client_->post(std::string("/api/v1/mission?format=") + (plan ? "plan" : "yaml"),
                        a.mission_text, "text/plain");
      if (r.ok()) {
        const json j = json::parse(r.body, nullptr, false);
        const int version = j.is_object() ? j.value("version", 0) : 0;
        notes_.push_back({t.seconds(), "operator_upload",
                          a.mission_path + " accepted as version " + std::to_string(version)});
      } else {
        notes_.push_back({t.seconds(), "operator_upload_refused", r.describe(a.mission_path)});
      }
      continue;
    }
    const std::string c(command_name(a.kind));
    const station::Reply r = client_->post("/api/v1/commands", json{{"command", c}}.dump());
    notes_.push_back({t.seconds(), r.ok() ? "operator_command" : "operator_command_refused",
                      r.ok() ? c : r.describe(c)});
  }
}

std::vector<StationNote> OperatorScript::take_notes() {
  std::vector<StationNote> out;
  out.swap(notes_);
  return out;
}

void StationSession::report_flight(const autonomy::FlightRecord& f, std::string outcome,
                                   const Eigen::Vector3d& p_WB, const autonomy::PadPrior& pad) {
  const Eigen::Vector2d p_P = Eigen::Rotation2Dd(-pad.yaw) * (p_WB.head<2>() - pad.p_WP.head<2>());
  station::FlightReport r;
  r.number = f.number;
  r.takeoff_s = f.takeoff_s;
  r.touchdown_s = f.touchdown_s;
  r.outcome = std::move(outcome);
  r.x_m = p_P.x();
  r.y_m = p_P.y();
  r.mission_name = f.mission_name;
  r.mission_version = f.mission_version;
  report_flight(std::move(r));
}

}  // namespace aerie::runtime
