// Storage snapshots: a consistent copy of the engine's database, with a note
// (a run's checkpoint), put in place by an atomic rename.
#include <fcntl.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "aerie/autonomy/storage.hpp"

namespace aerie::autonomy {

namespace {

// Runs `sql` with `text` bound to its one parameter.
bool exec_with_text(sqlite3* db, const char* sql, const std::string& text) {
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db, sql, -1, &st, nullptr) != SQLITE_OK) return false;
  sqlite3_bind_text(st, 1, text.c_str(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
  const bool ok = sqlite3_step(st) == SQLITE_DONE;
  sqlite3_finalize(st);
  return ok;
}

// The rename is durable once the directory holding it is synced.
bool sync_directory_of(const std::string& path) {
  const auto dir = std::filesystem::path(path).parent_path();
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

}  // namespace

Status Storage::snapshot(const std::string& path, const std::string& note) const {
  if (full_) return full_error("snapshot");
  const std::string tmp = path + ".tmp";
  std::remove(tmp.c_str());
  if (!exec_with_text(db_, "VACUUM INTO ?1;", tmp)) return error("snapshot to " + tmp);
  sqlite3* copy = nullptr;
  bool ok = sqlite3_open_v2(tmp.c_str(), &copy, SQLITE_OPEN_READWRITE, nullptr) == SQLITE_OK;
  // The copy is written in rollback-journal mode with synchronous=FULL
  // (SQLite's defaults): the note's commit is on the disk when it returns.
  ok = ok &&
       sqlite3_exec(copy, "CREATE TABLE IF NOT EXISTS checkpoint(note TEXT NOT NULL);", nullptr,
                    nullptr, nullptr) == SQLITE_OK &&
       sqlite3_exec(copy, "DELETE FROM checkpoint;", nullptr, nullptr, nullptr) == SQLITE_OK &&
       exec_with_text(copy, "INSERT INTO checkpoint(note) VALUES(?1);", note);
  const std::string copy_error = copy ? sqlite3_errmsg(copy) : "out of memory";
  sqlite3_close(copy);
  if (!ok) return Error{tmp + ": storage snapshot failed (" + copy_error + ")"};
  if (std::rename(tmp.c_str(), path.c_str()) != 0 || !sync_directory_of(path)) {
    return Error{path + ": cannot put the storage snapshot in place"};
  }
  return {};
}

Result<std::string> Storage::snapshot_note(const std::string& path) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(db);
    return Error{path + ": cannot open the checkpoint"};
  }
  sqlite3_stmt* st = nullptr;
  std::optional<std::string> note;
  if (sqlite3_prepare_v2(db, "SELECT note FROM checkpoint;", -1, &st, nullptr) == SQLITE_OK &&
      sqlite3_step(st) == SQLITE_ROW) {
    const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(st, 0));
    if (text) note = text;
  }
  sqlite3_finalize(st);
  sqlite3_close(db);
  if (!note) return Error{path + ": not a checkpoint (it holds no checkpoint note)"};
  return *note;
}

}  // namespace aerie::autonomy
