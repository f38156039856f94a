#include "aerie/autonomy/storage.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace aerie::autonomy {

namespace {

// Round-trip exact text for doubles.
std::string numbers_text(std::initializer_list<double> v) {
  std::string out;
  char buf[32];
  for (double x : v) {
    std::snprintf(buf, sizeof buf, "%.17g", x);
    if (!out.empty()) out += ' ';
    out += buf;
  }
  return out;
}

std::optional<std::vector<double>> parse_numbers(const std::string& s, size_t n) {
  std::istringstream in(s);
  std::vector<double> v;
  double x;
  while (in >> x) v.push_back(x);
  if (v.size() != n) return std::nullopt;
  return v;
}

}  // namespace

Result<std::unique_ptr<Storage>> Storage::open(const std::string& path, int max_events) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    std::string msg = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    return Error{path + ": cannot open the storage database (" + msg + ")"};
  }
  std::unique_ptr<Storage> s(new Storage(db, path, max_events));
  sqlite3_busy_timeout(db, 2000);
  for (const char* sql :
       {"PRAGMA journal_mode=WAL;", "PRAGMA synchronous=FULL;",
        "CREATE TABLE IF NOT EXISTS kv(key TEXT PRIMARY KEY, value TEXT NOT NULL);",
        "CREATE TABLE IF NOT EXISTS events(id INTEGER PRIMARY KEY, t_s REAL NOT NULL, "
        "event TEXT NOT NULL, from_state TEXT NOT NULL, to_state TEXT NOT NULL, "
        "detail TEXT NOT NULL DEFAULT '');"}) {
    if (Status st = s->exec(sql); !st) return st.error();
  }
  // A storage written before events had a detail column gains it.
  auto has_detail = s->has_column("events", "detail");
  if (!has_detail) return has_detail.error();
  if (!*has_detail) {
    if (Status st = s->exec("ALTER TABLE events ADD COLUMN detail TEXT NOT NULL DEFAULT '';"); !st)
      return st.error();
  }
  return s;
}

Result<bool> Storage::has_column(const std::string& table, const std::string& column) const {
  sqlite3_stmt* st = nullptr;
  const std::string sql = "PRAGMA table_info(" + table + ");";
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st, nullptr) != SQLITE_OK) {
    return error("schema read");
  }
  bool found = false;
  int rc;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
    const auto* name = reinterpret_cast<const char*>(sqlite3_column_text(st, 1));
    found = found || (name && column == name);
  }
  sqlite3_finalize(st);
  if (rc != SQLITE_DONE) return error("schema read");
  return found;
}

Storage::~Storage() {
  sqlite3_close(db_);
}

Error Storage::error(const std::string& what) const {
  return Error{path_ + ": storage " + what + " failed (" + sqlite3_errmsg(db_) + ")"};
}

Status Storage::exec(const std::string& sql) {
  char* msg = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &msg) != SQLITE_OK) {
    const std::string m = msg ? msg : "unknown error";
    sqlite3_free(msg);
    return Error{path_ + ": storage statement failed (" + m + ")"};
  }
  return {};
}

Status Storage::put(const std::string& key, const std::string& value) {
  if (full_) return full_error("write of " + key);
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db_,
                         "INSERT INTO kv(key, value) VALUES(?, ?) "
                         "ON CONFLICT(key) DO UPDATE SET value = excluded.value;",
                         -1, &st, nullptr) != SQLITE_OK) {
    return error("write of " + key);
  }
  sqlite3_bind_text(st, 1, key.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st, 2, value.c_str(), -1, SQLITE_TRANSIENT);
  const int rc = sqlite3_step(st);
  sqlite3_finalize(st);
  if (rc != SQLITE_DONE) return error("write of " + key);
  return {};
}

Result<std::optional<std::string>> Storage::get(const std::string& key) const {
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db_, "SELECT value FROM kv WHERE key = ?;", -1, &st, nullptr) !=
      SQLITE_OK) {
    return error("read of " + key);
  }
  sqlite3_bind_text(st, 1, key.c_str(), -1, SQLITE_TRANSIENT);
  const int rc = sqlite3_step(st);
  std::optional<std::string> out;
  if (rc == SQLITE_ROW) {
    out = reinterpret_cast<const char*>(sqlite3_column_text(st, 0));
  } else if (rc != SQLITE_DONE) {
    sqlite3_finalize(st);
    return error("read of " + key);
  }
  sqlite3_finalize(st);
  return out;
}

Status Storage::save_home(const Eigen::Vector3d& p) {
  return put("home_p_WB", numbers_text({p.x(), p.y(), p.z()}));
}

Result<std::optional<Eigen::Vector3d>> Storage::home() const {
  auto v = get("home_p_WB");
  if (!v) return v.error();
  if (!*v) return std::optional<Eigen::Vector3d>{};
  const auto n = parse_numbers(**v, 3);
  if (!n) return Error{path_ + ": storage key home_p_WB holds '" + **v + "', expected 3 numbers"};
  return std::optional<Eigen::Vector3d>(Eigen::Vector3d((*n)[0], (*n)[1], (*n)[2]));
}

Status Storage::save_pad(const PadPrior& pad) {
  return put("pad_prior", numbers_text({pad.p_WP.x(), pad.p_WP.y(), pad.p_WP.z(), pad.yaw}));
}

Result<std::optional<PadPrior>> Storage::pad() const {
  auto v = get("pad_prior");
  if (!v) return v.error();
  if (!*v) return std::optional<PadPrior>{};
  const auto n = parse_numbers(**v, 4);
  if (!n) return Error{path_ + ": storage key pad_prior holds '" + **v + "', expected 4 numbers"};
  return std::optional<PadPrior>(PadPrior{Eigen::Vector3d((*n)[0], (*n)[1], (*n)[2]), (*n)[3]});
}

Status Storage::save_flight_count(int n) {
  return put("flight_count", std::to_string(n));
}

Result<int> Storage::flight_count() const {
  auto v = get("flight_count");
  if (!v) return v.error();
  if (!*v) return 0;
  try {
    return std::stoi(**v);
  } catch (const std::exception&) {
    return Error{path_ + ": storage key flight_count holds '" + **v + "', expected an integer"};
  }
}

Status Storage::save_state(const std::string& master_state, double mission_progress_s) {
  if (Status s = exec("BEGIN;"); !s) return s;
  Status a = put("master_state", master_state);
  Status b = a ? put("mission_progress_s", numbers_text({mission_progress_s})) : a;
  if (!b) {
    (void)exec("ROLLBACK;");
    return b;
  }
  return exec("COMMIT;");
}

Result<std::optional<std::string>> Storage::master_state() const {
  return get("master_state");
}

Result<std::optional<double>> Storage::get_number(const std::string& key) const {
  auto v = get(key);
  if (!v) return v.error();
  if (!*v) return std::optional<double>{};
  const auto n = parse_numbers(**v, 1);
  if (!n) return Error{path_ + ": storage key " + key + " holds '" + **v + "', expected a number"};
  return std::optional<double>((*n)[0]);
}

Result<double> Storage::mission_progress_s() const {
  auto v = get_number("mission_progress_s");
  if (!v) return v.error();
  return v->value_or(0.0);
}

Status Storage::save_state_of_charge(double soc) {
  return put("state_of_charge", numbers_text({soc}));
}

Result<std::optional<double>> Storage::state_of_charge() const {
  return get_number("state_of_charge");
}

Status Storage::log_event(double t_s, const std::string& event, const std::string& from,
                          const std::string& to, const std::string& detail) {
  if (full_) return full_error("event log write");
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db_,
                         "INSERT INTO events(t_s, event, from_state, to_state, detail) "
                         "VALUES(?, ?, ?, ?, ?);",
                         -1, &st, nullptr) != SQLITE_OK) {
    return error("event log write");
  }
  sqlite3_bind_double(st, 1, t_s);
  sqlite3_bind_text(st, 2, event.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st, 3, from.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st, 4, to.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st, 5, detail.c_str(), -1, SQLITE_TRANSIENT);
  const int rc = sqlite3_step(st);
  sqlite3_finalize(st);
  if (rc != SQLITE_DONE) return error("event log write");
  // The log is bounded: the oldest events go once there are max_events more
  // (in batches, so the delete runs once per 1 % of the bound).
  if (max_events_ > 0 && ++since_prune_ >= std::max(1, max_events_ / 100)) {
    since_prune_ = 0;
    return exec("DELETE FROM events WHERE id <= (SELECT MAX(id) FROM events) - " +
                std::to_string(max_events_) + ";");
  }
  return {};
}

Status Storage::save_takeoff_aborts(int n) {
  return put("takeoff_aborts", std::to_string(n));
}

Result<int> Storage::takeoff_aborts() const {
  auto v = get_number("takeoff_aborts");
  if (!v) return v.error();
  return static_cast<int>(v->value_or(0.0));
}

void Storage::simulate_full_disk(bool full) {
  full_ = full;
}

Error Storage::full_error(const std::string& what) const {
  // The words SQLite gives for SQLITE_FULL.
  return Error{path_ + ": storage " + what + " failed (database or disk is full)"};
}

Result<int> Storage::synchronous() const {
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db_, "PRAGMA synchronous;", -1, &st, nullptr) != SQLITE_OK) {
    return error("pragma read");
  }
  int n = -1;
  if (sqlite3_step(st) == SQLITE_ROW) n = sqlite3_column_int(st, 0);
  sqlite3_finalize(st);
  return n;
}

Result<int> Storage::event_count() const {
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db_, "SELECT COUNT(*) FROM events;", -1, &st, nullptr) != SQLITE_OK) {
    return error("event count");
  }
  int n = 0;
  if (sqlite3_step(st) == SQLITE_ROW) n = sqlite3_column_int(st, 0);
  sqlite3_finalize(st);
  return n;
}

}  // namespace aerie::autonomy
