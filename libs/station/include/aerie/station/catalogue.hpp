#pragma once
/// The station's records: a SQLite catalogue (station.sqlite) and the files
/// under the station's data directory (docs/station.md, "Data layout"):
///   station.sqlite             captures, missions, flights, check-ins, events
///   captures/ab/abcdef....png  each capture once, named by its SHA-256
///   incoming/SEQ.part          a capture being uploaded, by sequence number
/// Names that come from the network never become paths: a capture's file is
/// named by its checksum (64 hexadecimal digits, checked) and a partial
/// upload by its sequence number (an integer).
///
/// Uploads resume: a capture's bytes arrive in chunks at increasing offsets,
/// and the partial file on disk says how far it got (also after the
/// station was killed). A complete capture is verified against its
/// SHA-256, synced and renamed into place before the catalogue says
/// "complete" -- the acknowledgement the vehicle may drop its copy on.

#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "aerie/core/result.hpp"
#include "aerie/payload/capture.hpp"
#include "aerie/station/api.hpp"

struct sqlite3;

namespace aerie::station {

struct CaptureRecord {
  payload::CaptureMeta meta;
  std::string sha256;
  int64_t bytes = 0;
  UploadState state = UploadState::kAbsent;
  int64_t received = 0;  ///< bytes at the station so far
};

struct MissionRecord {
  int version = 0;
  std::string name;
  std::string text;    ///< the file as uploaded
  std::string format;  ///< "yaml" or "plan"
};

struct CheckInRecord {
  CheckIn checkin;
  std::string received_utc;
};

/// Why an upload step was refused (the HTTP status follows from it).
enum class UploadRefusal { kNone, kUnknown, kConflict, kOffset, kTooLarge, kChecksum };

struct UploadStep {
  UploadRefusal refusal = UploadRefusal::kNone;
  CaptureRecord record;
  std::string message;
};

class Catalogue {
 public:
  [[nodiscard]] static Result<std::unique_ptr<Catalogue>> open(const std::filesystem::path& dir);
  ~Catalogue();
  Catalogue(const Catalogue&) = delete;
  Catalogue& operator=(const Catalogue&) = delete;

  // Captures.
  /// Announces a capture: creates its record or returns the one there is.
  /// The same name with another checksum or size is a conflict.
  [[nodiscard]] Result<UploadStep> announce(const payload::CaptureMeta& meta,
                                            const std::string& sha256, int64_t bytes);
  /// Appends `data` at `offset` of capture `name`'s upload.
  [[nodiscard]] Result<UploadStep> append(const std::string& name, int64_t offset,
                                          std::string_view data);
  [[nodiscard]] Result<std::optional<CaptureRecord>> capture(const std::string& name);
  [[nodiscard]] Result<std::vector<CaptureRecord>> captures(int flight = -1);
  /// A complete capture's file.
  [[nodiscard]] Result<std::vector<uint8_t>> capture_file(const CaptureRecord& c);

  // Missions.
  [[nodiscard]] Result<int> put_mission(const std::string& name, const std::string& text,
                                        const std::string& format);
  [[nodiscard]] Result<std::optional<MissionRecord>> mission();

  // The campaign.
  [[nodiscard]] Result<Campaign> campaign();
  [[nodiscard]] Status set_campaign(Campaign c);

  // The vehicle's reports.
  [[nodiscard]] Status record_checkin(const CheckIn& c);
  [[nodiscard]] Result<std::vector<CheckInRecord>> checkins(size_t last);
  [[nodiscard]] Status record_flight(const FlightReport& f);
  [[nodiscard]] Result<std::vector<FlightReport>> flights();

  [[nodiscard]] Status log(const StationEvent& e);
  [[nodiscard]] Result<std::vector<StationEvent>> events(size_t last);

  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }
  /// What the open found: partial uploads resumed, complete records whose
  /// file was gone (made absent again, to be sent again).
  [[nodiscard]] int resumed_uploads() const { return resumed_; }
  [[nodiscard]] int lost_files() const { return lost_; }

 private:
  Catalogue(sqlite3* db, std::filesystem::path dir);
  [[nodiscard]] Status prepare();
  [[nodiscard]] Status recover();
  [[nodiscard]] Status exec(const std::string& sql);
  [[nodiscard]] Error db_error(const std::string& what) const;
  [[nodiscard]] std::filesystem::path partial_path(int64_t seq) const;
  [[nodiscard]] std::filesystem::path capture_path(const std::string& sha256) const;
  [[nodiscard]] Status set_state(const std::string& name, UploadState s);
  [[nodiscard]] CaptureRecord with_partial_size(CaptureRecord c) const;
  [[nodiscard]] Result<UploadStep> complete(CaptureRecord c);

  sqlite3* db_;
  std::filesystem::path dir_;
  int resumed_ = 0, lost_ = 0;
};

}  // namespace aerie::station
