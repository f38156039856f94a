#include "aerie/payload/capture_store.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <set>

#include "aerie/core/durable_file.hpp"
#include "aerie/payload/png16.hpp"
#include "aerie/payload/sha256.hpp"

namespace aerie::payload {

namespace fs = std::filesystem;

namespace {

// The largest capture file read back (a 1280 x 1024 16-bit capture is 2.6 MB
// raw; PNG may add a little).
constexpr int64_t kMaxCaptureFileBytes = int64_t{8} << 20;

Result<std::vector<uint8_t>> read_file(const fs::path& p) {
  std::error_code ec;
  const auto size = fs::file_size(p, ec);
  if (ec) return Error{p.string() + ": cannot read the capture (" + ec.message() + ")"};
  if (static_cast<int64_t>(size) > kMaxCaptureFileBytes)
    return Error{p.string() + ": larger than any capture can be"};
  std::ifstream in(p, std::ios::binary);
  std::vector<uint8_t> bytes(size);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)))
    return Error{p.string() + ": cannot read the capture"};
  return bytes;
}

struct Statement {
  sqlite3_stmt* s = nullptr;
  ~Statement() { sqlite3_finalize(s); }
};

}  // namespace

CaptureStore::CaptureStore(sqlite3* db, fs::path dir, std::string index_path, int64_t quota)
    : db_(db), dir_(std::move(dir)), index_path_(std::move(index_path)), quota_bytes_(quota) {}

CaptureStore::~CaptureStore() {
  sqlite3_close(db_);
}

Error CaptureStore::db_error(const std::string& what) const {
  return Error{index_path_ + ": capture index " + what + " failed (" + sqlite3_errmsg(db_) + ")"};
}

Status CaptureStore::exec(const std::string& sql) {
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK)
    return db_error("statement");
  return {};
}

Result<std::unique_ptr<CaptureStore>> CaptureStore::open(const fs::path& dir,
                                                         const std::string& index_path,
                                                         int64_t quota_bytes) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Error{dir.string() + ": cannot create the capture store (" + ec.message() + ")"};
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(index_path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE,
                      nullptr) != SQLITE_OK) {
    const std::string msg = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    return Error{index_path + ": cannot open the capture index (" + msg + ")"};
  }
  std::unique_ptr<CaptureStore> s(new CaptureStore(db, dir, index_path, quota_bytes));
  sqlite3_busy_timeout(db, 2000);
  if (Status st = s->prepare_schema(); !st) return st.error();
  if (Status st = s->recover(); !st) return st.error();
  return s;
}

Status CaptureStore::prepare_schema() {
  // The files are the truth and the index can be rebuilt from them
  // (recover()), so the index's commits need not wait for the disk.
  for (const char* sql :
       {"PRAGMA journal_mode=WAL;", "PRAGMA synchronous=NORMAL;",
        "CREATE TABLE IF NOT EXISTS captures(seq INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE, "
        "flight INTEGER NOT NULL, t_ns INTEGER NOT NULL, sha256 TEXT NOT NULL, "
        "bytes INTEGER NOT NULL, meta TEXT NOT NULL, acknowledged INTEGER NOT NULL DEFAULT 0, "
        "on_board INTEGER NOT NULL DEFAULT 1);",
        "CREATE TABLE IF NOT EXISTS capture_counts(key TEXT PRIMARY KEY, value INTEGER NOT NULL);",
        "INSERT OR IGNORE INTO capture_counts(key, value) VALUES('refused_full', 0);"}) {
    if (Status st = exec(sql); !st) return st;
  }
  return {};
}

Result<std::vector<StoredCapture>> CaptureStore::query(const std::string& where,
                                                       size_t limit) const {
  Statement st;
  const std::string sql =
      "SELECT meta, sha256, bytes, acknowledged FROM captures " + where + " ORDER BY seq;";
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st.s, nullptr) != SQLITE_OK)
    return db_error("read");
  std::vector<StoredCapture> out;
  int rc;
  while (out.size() < limit && (rc = sqlite3_step(st.s)) == SQLITE_ROW) {
    const auto* meta = reinterpret_cast<const char*>(sqlite3_column_text(st.s, 0));
    auto m = CaptureMeta::from_json(meta ? meta : "", index_path_ + ": a capture's metadata");
    if (!m) return m.error();
    StoredCapture c;
    c.meta = std::move(m).value();
    c.sha256 = reinterpret_cast<const char*>(sqlite3_column_text(st.s, 1));
    c.bytes = sqlite3_column_int64(st.s, 2);
    c.acknowledged = sqlite3_column_int(st.s, 3) != 0;
    out.push_back(std::move(c));
  }
  return out;
}

Status CaptureStore::index(const StoredCapture& c) {
  Statement st;
  if (sqlite3_prepare_v2(db_,
                         "INSERT INTO captures(seq, name, flight, t_ns, sha256, bytes, meta) "
                         "VALUES(?, ?, ?, ?, ?, ?, ?);",
                         -1, &st.s, nullptr) != SQLITE_OK)
    return db_error("insert");
  const std::string meta = c.meta.to_json();
  sqlite3_bind_int64(st.s, 1, c.meta.seq);
  sqlite3_bind_text(st.s, 2, c.meta.name.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int(st.s, 3, c.meta.flight);
  sqlite3_bind_int64(st.s, 4, c.meta.t_ns);
  sqlite3_bind_text(st.s, 5, c.sha256.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int64(st.s, 6, c.bytes);
  sqlite3_bind_text(st.s, 7, meta.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(st.s) != SQLITE_DONE) return db_error("insert of " + c.meta.name);
  used_bytes_ += c.bytes;
  total_bytes_ += c.bytes;
  ++count_;
  last_seq_ = std::max(last_seq_, c.meta.seq);
  return {};
}

Status CaptureStore::recover() {
  recovery_ = {};
  {
    Statement st;
    if (sqlite3_prepare_v2(db_, "SELECT value FROM capture_counts WHERE key = 'refused_full';", -1,
                           &st.s, nullptr) != SQLITE_OK ||
        sqlite3_step(st.s) != SQLITE_ROW)
      return db_error("read");
    refused_ = sqlite3_column_int64(st.s, 0);
  }
  // What the index holds, on board or not.
  std::set<std::string> indexed, dropped;
  std::vector<std::string> gone;  // acknowledged, deleted, the index not yet told
  {
    Statement st;
    if (sqlite3_prepare_v2(db_, "SELECT name, on_board, acknowledged, bytes, seq FROM captures;",
                           -1, &st.s, nullptr) != SQLITE_OK)
      return db_error("read");
    while (sqlite3_step(st.s) == SQLITE_ROW) {
      const std::string name = reinterpret_cast<const char*>(sqlite3_column_text(st.s, 0));
      const bool on_board = sqlite3_column_int(st.s, 1) != 0;
      const bool acknowledged = sqlite3_column_int(st.s, 2) != 0;
      ++count_;
      total_bytes_ += sqlite3_column_int64(st.s, 3);
      last_seq_ = std::max(last_seq_, static_cast<int64_t>(sqlite3_column_int64(st.s, 4)));
      if (!on_board) {
        dropped.insert(name);
        continue;
      }
      indexed.insert(name);
      if (fs::exists(dir_ / name)) {
        used_bytes_ += sqlite3_column_int64(st.s, 3);
      } else if (acknowledged) {
        gone.push_back(name);
      } else {
        recovery_.missing.push_back(name);
      }
    }
  }
  for (const std::string& name : gone) {
    if (Status s = mark_dropped(name); !s) return s;
  }
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir_, ec)) files.push_back(e.path());
  if (ec) return Error{dir_.string() + ": cannot list the capture store (" + ec.message() + ")"};
  std::sort(files.begin(), files.end());
  for (const fs::path& p : files) {
    const std::string name = p.filename().string();
    if (is_durable_temporary(p)) {
      fs::remove(p, ec);
      ++recovery_.temporaries_removed;
    } else if (is_capture_name(name) && dropped.count(name)) {
      fs::remove(p, ec);  // dropped from the index, not yet from the disk
    } else if (is_capture_name(name) && !indexed.count(name)) {
      auto bytes = read_file(p);
      if (!bytes) return bytes.error();
      auto img = decode_png16(*bytes, p.string());
      if (!img) return img.error();
      auto meta = CaptureMeta::from_json(img->text, p.string() + "'s metadata");
      if (!meta) return meta.error();
      StoredCapture c{*meta, sha256_hex(bytes->data(), bytes->size()),
                      static_cast<int64_t>(bytes->size()), false};
      if (Status s = index(c); !s) return s;
      ++recovery_.reindexed;
    }
  }
  return {};
}

Status CaptureStore::update_one(const char* sql, const std::string& name) {
  Statement up;
  if (sqlite3_prepare_v2(db_, sql, -1, &up.s, nullptr) != SQLITE_OK) return db_error("update");
  sqlite3_bind_text(up.s, 1, name.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(up.s) != SQLITE_DONE) return db_error("update of " + name);
  return {};
}

Status CaptureStore::mark_dropped(const std::string& name) {
  return update_one("UPDATE captures SET on_board = 0 WHERE name = ?;", name);
}

Status CaptureStore::make_room(int64_t bytes) {
  while (used_bytes_ + bytes > quota_bytes_) {
    Statement st;
    if (sqlite3_prepare_v2(db_,
                           "SELECT name, bytes FROM captures WHERE on_board = 1 AND "
                           "acknowledged = 1 ORDER BY seq LIMIT 1;",
                           -1, &st.s, nullptr) != SQLITE_OK)
      return db_error("read");
    if (sqlite3_step(st.s) != SQLITE_ROW) return {};  // nothing acknowledged is left
    const std::string name = reinterpret_cast<const char*>(sqlite3_column_text(st.s, 0));
    const int64_t size = sqlite3_column_int64(st.s, 1);
    std::error_code ec;
    fs::remove(dir_ / name, ec);
    if (ec) return Error{(dir_ / name).string() + ": cannot delete (" + ec.message() + ")"};
    if (Status s = mark_dropped(name); !s) return s;
    used_bytes_ -= size;
  }
  return {};
}

Result<AddOutcome> CaptureStore::add(const CaptureMeta& meta, const std::vector<uint8_t>& png) {
  if (!is_capture_name(meta.name) || meta.name != capture_name(meta.flight, meta.seq))
    return Error{"a capture's name must be its flight and sequence number (" + meta.name + ")"};
  if (meta.seq <= last_seq_)
    return Error{meta.name + ": the capture store already holds sequence number " +
                 std::to_string(meta.seq)};
  const auto size = static_cast<int64_t>(png.size());
  if (Status s = make_room(size); !s) return s.error();
  if (used_bytes_ + size > quota_bytes_) {
    if (Status s = exec("UPDATE capture_counts SET value = value + 1 WHERE key = 'refused_full';");
        !s)
      return s.error();
    ++refused_;
    return AddOutcome::kRefusedFull;
  }
  if (Status s = write_durably(dir_ / meta.name, png); !s) return s.error();
  if (Status s = index({meta, sha256_hex(png.data(), png.size()), size, false}); !s)
    return s.error();
  return AddOutcome::kStored;
}

Result<std::vector<StoredCapture>> CaptureStore::pending(size_t limit) const {
  return query("WHERE on_board = 1 AND acknowledged = 0", limit);
}

Result<int64_t> CaptureStore::lost() const {
  auto rows = query("WHERE acknowledged = 0", SIZE_MAX);
  if (!rows) return rows.error();
  int64_t n = 0;
  for (const StoredCapture& c : *rows) n += fs::exists(dir_ / c.meta.name) ? 0 : 1;
  return n;
}

Result<std::vector<StoredCapture>> CaptureStore::all() const {
  return query("", SIZE_MAX);
}

Result<std::vector<uint8_t>> CaptureStore::read(const StoredCapture& c) const {
  auto bytes = read_file(dir_ / c.meta.name);
  if (!bytes) return bytes.error();
  if (sha256_hex(bytes->data(), bytes->size()) != c.sha256)
    return Error{(dir_ / c.meta.name).string() + ": the file no longer matches its checksum"};
  return bytes;
}

Status CaptureStore::acknowledge(const std::string& name, const std::string& sha256) {
  Statement st;
  if (sqlite3_prepare_v2(db_, "SELECT sha256 FROM captures WHERE name = ?;", -1, &st.s, nullptr) !=
      SQLITE_OK)
    return db_error("read");
  sqlite3_bind_text(st.s, 1, name.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(st.s) != SQLITE_ROW) return Error{name + ": not in the capture store"};
  if (sha256 != reinterpret_cast<const char*>(sqlite3_column_text(st.s, 0)))
    return Error{name + ": the station's checksum does not match the capture's"};
  return update_one("UPDATE captures SET acknowledged = 1 WHERE name = ?;", name);
}

}  // namespace aerie::payload
