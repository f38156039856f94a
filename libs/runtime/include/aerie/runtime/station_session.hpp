#pragma once
/// The vehicle's conversation with its landing station while it rests on
/// the pad (paper §3): the downlink (StationLink), a check-in every
/// `checkin_period_s`, the flight reports, the campaign's state (started,
/// paused, ended) and the mission plans the operator uploads. A new mission
/// is checked again on board, against this vehicle's limits, before it is
/// offered to the engine; a refusal goes back to the station as an event.

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aerie/autonomy/engine.hpp"
#include "aerie/runtime/station_link.hpp"
#include "aerie/runtime/vehicle_config.hpp"
#include "aerie/sim/scenario.hpp"

namespace aerie::runtime {

/// Something the run's event log should show, from the station's side.
struct StationNote {
  double t_s = 0.0;
  std::string event;  ///< mission_refused, operator_upload, ...
  std::string detail;
};

class StationSession {
 public:
  /// `context`: what an uploaded mission is read against (the vehicle's
  /// home as the station origin of geodetic waypoints and plans).
  StationSession(std::unique_ptr<StationLink> link, const VehicleConfig& vehicle,
                 double checkin_period_s, int mission_version,
                 guidance::MissionContext context = {});

  /// One tick: the downlink (`store` may be null: no payload), then the
  /// check-in when one is due and the link is up. `checkin` fills the
  /// vehicle's report; it is called only then.
  template <class FillCheckIn>
  void step(Timestamp t, bool up, payload::CaptureStore* store, FillCheckIn&& checkin) {
    if (store) link_->step(t, up, *store);
    if (!up || t.seconds() < next_checkin_s_) return;
    next_checkin_s_ = t.seconds() + checkin_period_s_;
    station::CheckIn c;
    checkin(c);
    check_in(t, c);
  }
  /// The next step checks in whatever the period says (the run's last
  /// state, `done` say, reaches the station).
  void check_in_next_step() { next_checkin_s_ = -1.0; }
  /// Queued, and sent after the next check-in that gets an answer.
  void report_flight(station::FlightReport r) { flights_.push_back(std::move(r)); }
  /// Reports flight `f` with its `outcome` and where the vehicle's own
  /// estimate `p_WB` put the touchdown, in the frame of the surveyed `pad`.
  void report_flight(const autonomy::FlightRecord& f, std::string outcome,
                     const Eigen::Vector3d& p_WB, const autonomy::PadPrior& pad);
  /// The vehicle's computer reset: the transfer in progress is forgotten.
  void reset() { link_->reset(); }

  /// The campaign as last heard; nullopt before the station first answered.
  [[nodiscard]] const std::optional<station::Campaign>& campaign() const { return campaign_; }
  /// A mission that passed the vehicle's checks, to fly from the next takeoff.
  [[nodiscard]] std::optional<autonomy::MissionUpdate> take_mission();
  [[nodiscard]] std::vector<StationNote> take_notes();
  [[nodiscard]] const StationLink& link() const { return *link_; }

 private:
  void check_in(Timestamp t, const station::CheckIn& c);
  void fetch_mission(Timestamp t, int version);

  std::unique_ptr<StationLink> link_;
  const VehicleConfig& vehicle_;
  guidance::MissionContext context_;
  double checkin_period_s_;
  double next_checkin_s_ = 0.0;
  int mission_version_;      ///< adopted (flown or to be flown)
  int refused_version_ = 0;  ///< the last version refused on board
  std::optional<station::Campaign> campaign_;
  std::optional<autonomy::MissionUpdate> mission_;
  std::deque<station::FlightReport> flights_;
  std::vector<StationNote> notes_;
};

/// The operator's scripted actions (a scenario's `operator:` timeline),
/// carried out at their simulated times through the station's API with the
/// operator's token, as `aerie station mission upload` and `aerie station
/// command` would.
class OperatorScript {
 public:
  /// A run resumed at `from` has carried out the actions before it already.
  OperatorScript(std::vector<sim::OperatorAction> actions,
                 std::unique_ptr<station::StationClient> client, Timestamp from = {});
  /// Carries out every action due by `t`.
  void step(Timestamp t);
  [[nodiscard]] std::vector<StationNote> take_notes();

 private:
  std::vector<sim::OperatorAction> actions_;
  size_t next_ = 0;
  std::unique_ptr<station::StationClient> client_;
  std::vector<StationNote> notes_;
};

}  // namespace aerie::runtime
