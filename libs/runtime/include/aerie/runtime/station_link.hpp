#pragma once
/// The vehicle's side of the landing station's link (paper §3): while the
/// vehicle rests on the pad it checks in with the station, and downlinks
/// its onboard store's captures over HTTP, at the link's throughput in
/// simulated time. A capture is dropped from the onboard store's duty
/// (acknowledged) only when the station reports it complete with the same
/// SHA-256. Transfers resume where the station's copy ends, after a link
/// loss, a station restart or a reset of the vehicle's computer.

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "aerie/core/timestamp.hpp"
#include "aerie/payload/capture_store.hpp"
#include "aerie/station/client.hpp"

namespace aerie::runtime {

struct LinkTally {
  int64_t downlinked = 0, downlinked_bytes = 0;  ///< acknowledged by the station
  double downlink_s = 0.0;                       ///< simulated time spent sending
  int64_t interruptions = 0;  ///< transfers cut by a lost link or station, or a reset
};

class StationLink {
 public:
  /// `mbps`: the link's throughput; `tick_s`: the period `step` is called at.
  StationLink(std::unique_ptr<station::StationClient> client, double mbps, double tick_s);

  /// One tick: `up` while the vehicle rests on the pad with the link and the
  /// station there. Sends at most one tick's worth of bytes.
  void step(Timestamp t, bool up, payload::CaptureStore& store);
  /// Checks in (when up); the station's answer, or nullopt without one.
  [[nodiscard]] std::optional<station::CheckInReply> check_in(const station::CheckIn& c);
  /// Forgets the transfer in progress (the vehicle's computer reset): the
  /// next step asks the station where it stands.
  void reset() {
    if (current_) ++tally_.interruptions;
    current_.reset();
    idle_at_count_.reset();
  }

  [[nodiscard]] const LinkTally& tally() const { return tally_; }
  [[nodiscard]] station::StationClient& client() { return *client_; }
  /// The last error a transfer met (a refusal, not a lost link), if any.
  [[nodiscard]] const std::optional<std::string>& last_error() const { return last_error_; }

 private:
  struct Transfer {
    payload::StoredCapture capture;
    std::vector<uint8_t> bytes;
    int64_t offset = 0;
  };
  [[nodiscard]] bool start_next(payload::CaptureStore& store);
  void acknowledge(payload::CaptureStore& store, const std::string& sha256);
  void failed(const std::string& why, const std::string& name);

  std::unique_ptr<station::StationClient> client_;
  double bytes_per_tick_;
  double tick_s_;
  double credit_ = 0.0;  ///< bytes the link may still send this tick
  std::optional<Transfer> current_;
  std::optional<int64_t> idle_at_count_;
  std::set<std::string> refused_;  ///< captures the station refused this time on the pad  ///< the
                                   ///< store's count when it had nothing pending
  bool was_up_ = false;
  LinkTally tally_;
  std::optional<std::string> last_error_;
};

}  // namespace aerie::runtime
