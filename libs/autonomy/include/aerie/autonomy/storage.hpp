#pragma once
/// Permanent storage of the engine (paper §7.3: "saving the current location
/// to a database in permanent memory ... prevents this information from being
/// lost in case a software reset is required"): an SQLite file in WAL mode
/// with synchronous=FULL, so a committed write survives a power cut. It holds
/// the home position, the pad pose prior, the flight counter, the master
/// state and mission progress (to resume), and the event log. Every call
/// returns its error; none is ignored.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "aerie/core/result.hpp"

struct sqlite3;

namespace aerie::autonomy {

struct PadPrior {
  Eigen::Vector3d p_WP;
  double yaw = 0.0;
};

class Storage {
 public:
  /// Opens (creating if needed) the database at `path`. The event log keeps
  /// the latest `max_events` events (0: all), so the file stays bounded.
  [[nodiscard]] static Result<std::unique_ptr<Storage>> open(const std::string& path,
                                                             int max_events = 0);
  ~Storage();
  Storage(const Storage&) = delete;
  Storage& operator=(const Storage&) = delete;

  Status save_home(const Eigen::Vector3d& p_WB);
  [[nodiscard]] Result<std::optional<Eigen::Vector3d>> home() const;
  Status save_pad(const PadPrior& pad);
  [[nodiscard]] Result<std::optional<PadPrior>> pad() const;
  Status save_flight_count(int n);
  [[nodiscard]] Result<int> flight_count() const;
  /// The master state by name, and how much of the mission was flown [s].
  Status save_state(const std::string& master_state, double mission_progress_s);
  [[nodiscard]] Result<std::optional<std::string>> master_state() const;
  [[nodiscard]] Result<double> mission_progress_s() const;
  /// The battery's counted state of charge (a restart on the charger cannot
  /// read it from the charging voltage).
  Status save_state_of_charge(double soc);
  [[nodiscard]] Result<std::optional<double>> state_of_charge() const;
  Status log_event(double t_s, const std::string& event, const std::string& from,
                   const std::string& to, const std::string& detail = {});
  /// Takeoffs aborted on the pad in a row (the back-off survives a restart).
  Status save_takeoff_aborts(int n);
  [[nodiscard]] Result<int> takeoff_aborts() const;
  [[nodiscard]] Result<int> event_count() const;
  /// The connection's PRAGMA synchronous (2 = FULL).
  [[nodiscard]] Result<int> synchronous() const;

  /// Writes a consistent copy of the database to `path` (SQLite's VACUUM
  /// INTO), with `note` stored in it, and puts it in place atomically: a
  /// killed process leaves the previous copy or the new one, whole. A run
  /// resumed from the copy (`aerie sim --resume`) starts from its note.
  Status snapshot(const std::string& path, const std::string& note) const;
  /// The note of a snapshot written by `snapshot`.
  [[nodiscard]] static Result<std::string> snapshot_note(const std::string& path);

  /// Fault injection: while `full`, every write fails with the error a full
  /// disk gives (SQLITE_FULL, "database or disk is full"); reads still work.
  void simulate_full_disk(bool full);

  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  Storage(sqlite3* db, std::string path, int max_events)
      : db_(db), path_(std::move(path)), max_events_(max_events) {}
  Status exec(const std::string& sql);
  [[nodiscard]] Result<bool> has_column(const std::string& table, const std::string& column) const;
  Status put(const std::string& key, const std::string& value);
  [[nodiscard]] Result<std::optional<std::string>> get(const std::string& key) const;
  [[nodiscard]] Result<std::optional<double>> get_number(const std::string& key) const;
  [[nodiscard]] Error error(const std::string& what) const;
  [[nodiscard]] Error full_error(const std::string& what) const;

  sqlite3* db_;
  std::string path_;
  int max_events_ = 0;
  int since_prune_ = 0;
  bool full_ = false;
};

}  // namespace aerie::autonomy
