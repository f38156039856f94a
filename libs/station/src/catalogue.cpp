#include "aerie/station/catalogue.hpp"

#include <fcntl.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <fstream>

#include "aerie/core/durable_file.hpp"
#include "aerie/payload/sha256.hpp"

namespace aerie::station {

namespace fs = std::filesystem;

namespace {

// One prepared statement, finalised on scope exit.
class Sql {
 public:
  Sql(sqlite3* db, const char* sql) {
    ok_ = sqlite3_prepare_v2(db, sql, -1, &s_, nullptr) == SQLITE_OK;
  }
  ~Sql() { sqlite3_finalize(s_); }
  Sql(const Sql&) = delete;
  Sql& operator=(const Sql&) = delete;
  [[nodiscard]] bool ok() const { return ok_; }
  Sql& text(int i, const std::string& v) {
    sqlite3_bind_text(s_, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Sql& integer(int i, int64_t v) {
    sqlite3_bind_int64(s_, i, v);
    return *this;
  }
  Sql& real(int i, double v) {
    sqlite3_bind_double(s_, i, v);
    return *this;
  }
  [[nodiscard]] bool row() { return sqlite3_step(s_) == SQLITE_ROW; }
  [[nodiscard]] bool done() { return sqlite3_step(s_) == SQLITE_DONE; }
  [[nodiscard]] std::string col_text(int i) const {
    const auto* t = reinterpret_cast<const char*>(sqlite3_column_text(s_, i));
    return t ? std::string(t, static_cast<size_t>(sqlite3_column_bytes(s_, i))) : std::string();
  }
  [[nodiscard]] int64_t col_int(int i) const { return sqlite3_column_int64(s_, i); }
  [[nodiscard]] double col_real(int i) const { return sqlite3_column_double(s_, i); }

 private:
  sqlite3_stmt* s_ = nullptr;
  bool ok_ = false;
};

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

int64_t file_size_or_zero(const fs::path& p) {
  std::error_code ec;
  const auto n = fs::file_size(p, ec);
  return ec ? 0 : static_cast<int64_t>(n);
}

constexpr const char* kCaptureColumns =
    "SELECT meta, sha256, bytes, state, received FROM captures ";

Result<CaptureRecord> capture_of(const Sql& q) {
  auto meta = payload::CaptureMeta::from_json(q.col_text(0), "the catalogue's metadata");
  if (!meta) return meta.error();
  CaptureRecord c;
  c.meta = std::move(meta).value();
  c.sha256 = q.col_text(1);
  c.bytes = q.col_int(2);
  c.state = parse_upload_state(q.col_text(3)).value_or(UploadState::kAbsent);
  c.received = q.col_int(4);
  return c;
}

// Built member by member: GCC 12 warns of uninitialised members (wrongly)
// when an UploadStep is brace-initialised with an empty record.
UploadStep step(UploadRefusal r, CaptureRecord c, std::string message) {
  UploadStep s;
  s.refusal = r;
  s.record = std::move(c);
  s.message = std::move(message);
  return s;
}

}  // namespace

Catalogue::Catalogue(sqlite3* db, fs::path dir) : db_(db), dir_(std::move(dir)) {}
Catalogue::~Catalogue() {
  sqlite3_close(db_);
}

Error Catalogue::db_error(const std::string& what) const {
  return Error{(dir_ / "station.sqlite").string() + ": " + what + " failed (" +
               sqlite3_errmsg(db_) + ")"};
}

Status Catalogue::exec(const std::string& sql) {
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK)
    return db_error("statement");
  return {};
}

fs::path Catalogue::partial_path(int64_t seq) const {
  return dir_ / "incoming" / (std::to_string(seq) + ".part");
}

fs::path Catalogue::capture_path(const std::string& sha256) const {
  return dir_ / "captures" / sha256.substr(0, 2) / (sha256 + ".png");
}

Result<std::unique_ptr<Catalogue>> Catalogue::open(const fs::path& dir) {
  std::error_code ec;
  for (const char* sub : {"", "captures", "incoming"}) {
    fs::create_directories(dir / sub, ec);
    if (ec) return Error{(dir / sub).string() + ": cannot create it (" + ec.message() + ")"};
  }
  const std::string path = (dir / "station.sqlite").string();
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string msg = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    return Error{path + ": cannot open the station's catalogue (" + msg + ")"};
  }
  std::unique_ptr<Catalogue> c(new Catalogue(db, dir));
  sqlite3_busy_timeout(db, 2000);
  if (Status s = c->prepare(); !s) return s.error();
  if (Status s = c->recover(); !s) return s.error();
  return c;
}

Status Catalogue::prepare() {
  // synchronous=NORMAL: in WAL mode a commit survives the station's process
  // being killed, and may be lost only with the machine's power. What the
  // vehicle drops its copy on, a capture's completion, is committed with
  // FULL (complete()); everything else can be told again.
  for (const char* sql : {
           "PRAGMA journal_mode=WAL;",
           "PRAGMA synchronous=NORMAL;",
           "CREATE TABLE IF NOT EXISTS captures(seq INTEGER PRIMARY KEY, name TEXT NOT NULL "
           "UNIQUE, flight INTEGER NOT NULL, sha256 TEXT NOT NULL, bytes INTEGER NOT NULL, "
           "meta TEXT NOT NULL, state TEXT NOT NULL, received INTEGER NOT NULL DEFAULT 0, "
           "completed_utc TEXT);",
           "CREATE TABLE IF NOT EXISTS missions(version INTEGER PRIMARY KEY, name TEXT NOT NULL, "
           "text TEXT NOT NULL, format TEXT NOT NULL, uploaded_utc TEXT NOT NULL);",
           "CREATE TABLE IF NOT EXISTS flights(number INTEGER PRIMARY KEY, body TEXT NOT NULL);",
           "CREATE TABLE IF NOT EXISTS checkins(id INTEGER PRIMARY KEY, body TEXT NOT NULL, "
           "received_utc TEXT NOT NULL);",
           "CREATE TABLE IF NOT EXISTS events(id INTEGER PRIMARY KEY, t_s REAL NOT NULL, "
           "source TEXT NOT NULL, text TEXT NOT NULL);",
           "CREATE TABLE IF NOT EXISTS settings(key TEXT PRIMARY KEY, value TEXT NOT NULL);",
       }) {
    if (Status s = exec(sql); !s) return s;
  }
  return {};
}

Status Catalogue::recover() {
  int partial = 0;
  std::vector<std::string> gone;
  {
    Sql q(db_, "SELECT name, seq, state, sha256 FROM captures WHERE state != 'absent';");
    if (!q.ok()) return db_error("read");
    while (q.row()) {
      if (q.col_text(2) == "partial") {
        ++partial;  // its file says how far it got (with_partial_size)
      } else if (!fs::exists(capture_path(q.col_text(3)))) {
        gone.push_back(q.col_text(0));
      }
    }
  }
  resumed_ = partial;
  for (const std::string& name : gone) {
    if (Status s = set_state(name, UploadState::kAbsent); !s) return s;
    ++lost_;
  }
  return {};
}

CaptureRecord Catalogue::with_partial_size(CaptureRecord c) const {
  // A partial upload has got as far as its file on disk.
  if (c.state == UploadState::kPartial) c.received = file_size_or_zero(partial_path(c.meta.seq));
  return c;
}

Status Catalogue::set_state(const std::string& name, UploadState s) {
  Sql u(db_, "UPDATE captures SET state = ?, received = 0 WHERE name = ?;");
  if (!u.ok() || !u.text(1, std::string(to_string(s))).text(2, name).done())
    return db_error("update of " + name);
  return {};
}

Result<std::optional<CaptureRecord>> Catalogue::capture(const std::string& name) {
  Sql q(db_, (std::string(kCaptureColumns) + "WHERE name = ?;").c_str());
  if (!q.ok()) return db_error("read");
  q.text(1, name);
  if (!q.row()) return std::optional<CaptureRecord>();
  auto c = capture_of(q);
  if (!c) return c.error();
  return std::optional<CaptureRecord>(with_partial_size(std::move(c).value()));
}

Result<std::vector<CaptureRecord>> Catalogue::captures(int flight) {
  Sql q(db_, (std::string(kCaptureColumns) + "WHERE ?1 < 0 OR flight = ?1 ORDER BY seq;").c_str());
  if (!q.ok()) return db_error("read");
  q.integer(1, flight);
  std::vector<CaptureRecord> out;
  while (q.row()) {
    auto c = capture_of(q);
    if (!c) return c.error();
    out.push_back(with_partial_size(std::move(c).value()));
  }
  return out;
}

Result<UploadStep> Catalogue::announce(const payload::CaptureMeta& meta, const std::string& sha256,
                                       int64_t bytes) {
  if (bytes <= 0 || bytes > kMaxCaptureBytes)
    return step(UploadRefusal::kTooLarge, CaptureRecord(),
                "a capture's size must be 1 byte to 8 MiB");
  auto existing = capture(meta.name);
  if (!existing) return existing.error();
  if (*existing) {
    const CaptureRecord& c = **existing;
    if (c.sha256 != sha256 || c.bytes != bytes || c.meta.seq != meta.seq)
      return step(UploadRefusal::kConflict, c,
                  meta.name + " is already catalogued with another checksum or size");
    if (c.state == UploadState::kAbsent) {
      if (Status s = set_state(meta.name, UploadState::kPartial); !s) return s.error();
      fs::remove(partial_path(c.meta.seq));
      CaptureRecord again = c;
      again.state = UploadState::kPartial;
      again.received = 0;
      return step(UploadRefusal::kNone, again, "");
    }
    return step(UploadRefusal::kNone, c, "");
  }
  // A sequence number belongs to one name.
  {
    Sql q(db_, "SELECT name FROM captures WHERE seq = ?;");
    if (!q.ok()) return db_error("read");
    q.integer(1, meta.seq);
    if (q.row())
      return step(UploadRefusal::kConflict, CaptureRecord(),
                  "sequence number " + std::to_string(meta.seq) + " belongs to " + q.col_text(0));
  }
  fs::remove(partial_path(meta.seq));
  Sql ins(db_,
          "INSERT INTO captures(seq, name, flight, sha256, bytes, meta, state) "
          "VALUES(?, ?, ?, ?, ?, ?, 'partial');");
  if (!ins.ok() || !ins.integer(1, meta.seq)
                        .text(2, meta.name)
                        .integer(3, meta.flight)
                        .text(4, sha256)
                        .integer(5, bytes)
                        .text(6, meta.to_json())
                        .done())
    return db_error("insert of " + meta.name);
  CaptureRecord fresh;
  fresh.meta = meta;
  fresh.sha256 = sha256;
  fresh.bytes = bytes;
  fresh.state = UploadState::kPartial;
  return step(UploadRefusal::kNone, std::move(fresh), "");
}

Result<UploadStep> Catalogue::append(const std::string& name, int64_t offset,
                                     std::string_view data) {
  auto found = capture(name);
  if (!found) return found.error();
  if (!*found)
    return step(UploadRefusal::kUnknown, CaptureRecord(), name + " has not been announced");
  CaptureRecord c = **found;
  if (c.state == UploadState::kComplete) return step(UploadRefusal::kNone, c, "");
  if (c.state == UploadState::kAbsent)
    return step(UploadRefusal::kUnknown, c, name + " must be announced again");
  const fs::path part = partial_path(c.meta.seq);
  const int64_t have = file_size_or_zero(part);
  if (offset != have) {
    c.received = have;
    return step(UploadRefusal::kOffset, c,
                "the upload of " + name + " continues at byte " + std::to_string(have));
  }
  if (have + static_cast<int64_t>(data.size()) > c.bytes)
    return step(UploadRefusal::kTooLarge, c, "more bytes than " + name + " was announced with");
  const int fd = ::open(part.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return Error{part.string() + ": cannot open (" + std::strerror(errno) + ")"};
  if (Status s = write_all(fd, {reinterpret_cast<const uint8_t*>(data.data()), data.size()}, part);
      !s) {
    ::close(fd);
    return s.error();
  }
  const bool finished = have + static_cast<int64_t>(data.size()) == c.bytes;
  const bool synced = !finished || ::fsync(fd) == 0;
  ::close(fd);
  if (!synced) return Error{part.string() + ": cannot sync"};
  c.received = have + static_cast<int64_t>(data.size());
  // The partial file's size is how far the upload got: no commit per chunk.
  if (!finished) return step(UploadRefusal::kNone, c, "");
  return complete(std::move(c));
}

Result<UploadStep> Catalogue::complete(CaptureRecord c) {
  const fs::path part = partial_path(c.meta.seq);
  payload::Sha256 h;
  {
    std::ifstream in(part, std::ios::binary);
    char buf[1 << 16];
    while (in.read(buf, sizeof buf) || in.gcount() > 0)
      h.add(buf, static_cast<size_t>(in.gcount()));
  }
  if (h.hex() != c.sha256) {
    fs::remove(part);
    if (Status s = set_state(c.meta.name, UploadState::kAbsent); !s) return s.error();
    c.state = UploadState::kAbsent;
    c.received = 0;
    return step(UploadRefusal::kChecksum, c,
                c.meta.name + ": the bytes received do not match the announced SHA-256");
  }
  const fs::path target = capture_path(c.sha256);
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (fs::exists(target)) {
    fs::remove(part);  // the same bytes are already here: kept once
  } else {
    fs::rename(part, target, ec);
    if (ec)
      return Error{target.string() + ": cannot put the capture in place (" + ec.message() + ")"};
    if (Status s = sync_directory(target.parent_path()); !s) return s.error();
  }
  if (Status s = exec("PRAGMA synchronous=FULL;"); !s) return s.error();
  Sql u(db_,
        "UPDATE captures SET state = 'complete', received = bytes, completed_utc = ? "
        "WHERE name = ?;");
  const bool ok = u.ok() && u.text(1, utc_now()).text(2, c.meta.name).done();
  if (Status s = exec("PRAGMA synchronous=NORMAL;"); !s) return s.error();
  if (!ok) return db_error("update");
  c.state = UploadState::kComplete;
  return step(UploadRefusal::kNone, c, "");
}

Result<std::vector<uint8_t>> Catalogue::capture_file(const CaptureRecord& c) {
  if (c.state != UploadState::kComplete || !payload::is_sha256_hex(c.sha256))
    return Error{c.meta.name + " is not complete at the station"};
  const fs::path p = capture_path(c.sha256);
  std::ifstream in(p, std::ios::binary);
  std::vector<uint8_t> bytes(static_cast<size_t>(c.bytes));
  if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size())))
    return Error{p.string() + ": cannot read the capture"};
  return bytes;
}

Result<int> Catalogue::put_mission(const std::string& name, const std::string& text,
                                   const std::string& format) {
  Sql ins(db_,
          "INSERT INTO missions(version, name, text, format, uploaded_utc) VALUES("
          "(SELECT IFNULL(MAX(version), 0) + 1 FROM missions), ?, ?, ?, ?);");
  if (!ins.ok() || !ins.text(1, name).text(2, text).text(3, format).text(4, utc_now()).done())
    return db_error("mission upload");
  return static_cast<int>(sqlite3_last_insert_rowid(db_));
}

Result<std::optional<MissionRecord>> Catalogue::mission() {
  Sql q(db_, "SELECT version, name, text, format FROM missions ORDER BY version DESC LIMIT 1;");
  if (!q.ok()) return db_error("read");
  if (!q.row()) return std::optional<MissionRecord>();
  return std::optional<MissionRecord>(
      MissionRecord{static_cast<int>(q.col_int(0)), q.col_text(1), q.col_text(2), q.col_text(3)});
}

Result<Campaign> Catalogue::campaign() {
  Sql q(db_, "SELECT value FROM settings WHERE key = 'campaign';");
  if (!q.ok()) return db_error("read");
  if (!q.row()) return Campaign::kWaiting;
  return parse_campaign(q.col_text(0)).value_or(Campaign::kWaiting);
}

Status Catalogue::set_campaign(Campaign c) {
  Sql u(db_,
        "INSERT INTO settings(key, value) VALUES('campaign', ?) "
        "ON CONFLICT(key) DO UPDATE SET value = excluded.value;");
  if (!u.ok() || !u.text(1, std::string(to_string(c))).done()) return db_error("update");
  return {};
}

Status Catalogue::record_checkin(const CheckIn& c) {
  Sql ins(db_, "INSERT INTO checkins(body, received_utc) VALUES(?, ?);");
  if (!ins.ok() || !ins.text(1, c.to_json()).text(2, utc_now()).done()) return db_error("check-in");
  return {};
}

Result<std::vector<CheckInRecord>> Catalogue::checkins(size_t last) {
  Sql q(db_,
        "SELECT body, received_utc FROM (SELECT * FROM checkins ORDER BY id DESC LIMIT ?) "
        "ORDER BY id;");
  if (!q.ok()) return db_error("read");
  q.integer(1, static_cast<int64_t>(last));
  std::vector<CheckInRecord> out;
  while (q.row()) {
    auto c = CheckIn::from_json(q.col_text(0));
    if (c) out.push_back({std::move(c).value(), q.col_text(1)});
  }
  return out;
}

Status Catalogue::record_flight(const FlightReport& f) {
  Sql u(db_,
        "INSERT INTO flights(number, body) VALUES(?, ?) "
        "ON CONFLICT(number) DO UPDATE SET body = excluded.body;");
  if (!u.ok() || !u.integer(1, f.number).text(2, f.to_json()).done())
    return db_error("flight record");
  return {};
}

Result<std::vector<FlightReport>> Catalogue::flights() {
  Sql q(db_, "SELECT body FROM flights ORDER BY number;");
  if (!q.ok()) return db_error("read");
  std::vector<FlightReport> out;
  while (q.row()) {
    auto f = FlightReport::from_json(q.col_text(0));
    if (f) out.push_back(std::move(f).value());
  }
  return out;
}

Status Catalogue::log(const StationEvent& e) {
  Sql ins(db_, "INSERT INTO events(t_s, source, text) VALUES(?, ?, ?);");
  if (!ins.ok() || !ins.real(1, e.t_s).text(2, e.source).text(3, e.text).done())
    return db_error("event log");
  return {};
}

Result<std::vector<StationEvent>> Catalogue::events(size_t last) {
  Sql q(db_,
        "SELECT t_s, source, text FROM (SELECT * FROM events ORDER BY id DESC LIMIT ?) "
        "ORDER BY id;");
  if (!q.ok()) return db_error("read");
  q.integer(1, static_cast<int64_t>(last));
  std::vector<StationEvent> out;
  while (q.row()) out.push_back({q.col_real(0), q.col_text(1), q.col_text(2)});
  return out;
}

}  // namespace aerie::station
