#pragma once
/// The vehicle's onboard data store (paper §3: mission data is kept on board
/// and downlinked to the landing station while landed).
///
/// Every capture is a PNG file in the store's directory, written durably
/// (durable_file.hpp) and then indexed, with its SHA-256, in the `captures`
/// table of the engine's SQLite storage. A capture stays until the station
/// has acknowledged it with a matching checksum.
///
/// Full: the store holds at most `quota_bytes` of capture files. A capture
/// that does not fit first makes room by deleting acknowledged captures,
/// oldest first; if it still does not fit it is refused (not taken) and
/// counted. Unacknowledged data is never deleted.
///
/// Recovery (at every open, so after a reset or a power loss): leftover
/// temporary files are deleted; a capture file that the index lacks (the
/// power failed between the rename and the index) is indexed again from the
/// metadata its PNG carries; an index row whose file is gone is reported.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aerie/core/result.hpp"
#include "aerie/payload/capture.hpp"

struct sqlite3;

namespace aerie::payload {

struct StoredCapture {
  CaptureMeta meta;
  std::string sha256;
  int64_t bytes = 0;
  bool acknowledged = false;
};

struct StoreRecovery {
  int temporaries_removed = 0;
  int reindexed = 0;                 ///< files the index had lost
  std::vector<std::string> missing;  ///< unacknowledged rows without their file
};

enum class AddOutcome { kStored, kRefusedFull };

class CaptureStore {
 public:
  /// Opens (creating) the store in `dir`, indexed in the SQLite file `index_path`.
  [[nodiscard]] static Result<std::unique_ptr<CaptureStore>> open(const std::filesystem::path& dir,
                                                                  const std::string& index_path,
                                                                  int64_t quota_bytes);
  ~CaptureStore();
  CaptureStore(const CaptureStore&) = delete;
  CaptureStore& operator=(const CaptureStore&) = delete;

  /// What the last open recovered.
  [[nodiscard]] const StoreRecovery& recovery() const { return recovery_; }

  /// Stores one capture (its PNG bytes, metadata inside): durably on disk,
  /// then in the index.
  [[nodiscard]] Result<AddOutcome> add(const CaptureMeta& meta, const std::vector<uint8_t>& png);
  /// The unacknowledged captures, oldest first (at most `limit`).
  [[nodiscard]] Result<std::vector<StoredCapture>> pending(size_t limit = SIZE_MAX) const;
  /// A capture's file, checked against its checksum.
  [[nodiscard]] Result<std::vector<uint8_t>> read(const StoredCapture& c) const;
  /// The station holds `name` with checksum `sha256`: it may be dropped when
  /// room is needed. A checksum that differs is refused.
  [[nodiscard]] Status acknowledge(const std::string& name, const std::string& sha256);

  [[nodiscard]] int64_t used_bytes() const { return used_bytes_; }
  [[nodiscard]] int64_t quota_bytes() const { return quota_bytes_; }
  /// Captures indexed since the store was first created, acknowledged ones included.
  [[nodiscard]] int64_t count() const { return count_; }
  /// The bytes of all of those.
  [[nodiscard]] int64_t total_bytes() const { return total_bytes_; }
  /// Captures refused because the store was full, since it was first created.
  [[nodiscard]] int64_t refused() const { return refused_; }
  /// The next capture's sequence number.
  [[nodiscard]] int64_t next_seq() const { return last_seq_ + 1; }
  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }
  /// Captures lost: indexed, never acknowledged, and their file gone.
  [[nodiscard]] Result<int64_t> lost() const;
  /// Every capture ever indexed (for the comparison against the station).
  [[nodiscard]] Result<std::vector<StoredCapture>> all() const;

 private:
  CaptureStore(sqlite3* db, std::filesystem::path dir, std::string index_path, int64_t quota);
  [[nodiscard]] Status prepare_schema();
  [[nodiscard]] Status recover();
  [[nodiscard]] Status index(const StoredCapture& c);
  [[nodiscard]] Status make_room(int64_t bytes);
  [[nodiscard]] Status mark_dropped(const std::string& name);
  /// Runs `sql`, an UPDATE with the capture's name as its one parameter.
  [[nodiscard]] Status update_one(const char* sql, const std::string& name);
  [[nodiscard]] Status exec(const std::string& sql);
  [[nodiscard]] Error db_error(const std::string& what) const;
  [[nodiscard]] Result<std::vector<StoredCapture>> query(const std::string& where,
                                                         size_t limit) const;

  sqlite3* db_;
  std::filesystem::path dir_;
  std::string index_path_;
  int64_t quota_bytes_;
  int64_t used_bytes_ = 0;
  int64_t count_ = 0;
  int64_t total_bytes_ = 0;
  int64_t refused_ = 0;
  int64_t last_seq_ = 0;
  StoreRecovery recovery_;
};

}  // namespace aerie::payload
