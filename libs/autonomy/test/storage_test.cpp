// Permanent storage (SQLite, WAL, synchronous=FULL): what is written
// survives a reopen, and every failure is an error naming the file.

#include "aerie/autonomy/storage.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using aerie::autonomy::PadPrior;
using aerie::autonomy::Storage;

struct TempDb {
  fs::path dir =
      fs::temp_directory_path() / ("aerie_storage_" + std::to_string(::getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDb() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~TempDb() { fs::remove_all(dir); }
  [[nodiscard]] std::string path() const { return (dir / "engine.sqlite").string(); }
};

std::string pragma(const std::string& path, const char* name) {
  sqlite3* db = nullptr;
  sqlite3_open(path.c_str(), &db);
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db, (std::string("PRAGMA ") + name + ";").c_str(), -1, &st, nullptr);
  std::string out;
  if (sqlite3_step(st) == SQLITE_ROW)
    out = reinterpret_cast<const char*>(sqlite3_column_text(st, 0));
  sqlite3_finalize(st);
  sqlite3_close(db);
  return out;
}

TEST(Storage, WhatIsWrittenSurvivesAReopenExactly) {
  TempDb t;
  {
    auto s = Storage::open(t.path());
    ASSERT_TRUE(s) << s.error().message;
    auto& db = **s;
    ASSERT_TRUE(db.save_home({1.0 / 3.0, -2.5, 0.1234567890123}));
    ASSERT_TRUE(db.save_pad(PadPrior{{0.5, -0.25, 0.0}, 0.7}));
    ASSERT_TRUE(db.save_flight_count(17));
    ASSERT_TRUE(db.save_state("charging", 42.5));
    ASSERT_TRUE(db.save_state_of_charge(0.8125));
    ASSERT_TRUE(db.log_event(1.5, "touchdown", "landing", "charging"));
    ASSERT_TRUE(db.log_event(2.5, "charging_complete", "charging", "takeoff"));
  }
  auto s = Storage::open(t.path());
  ASSERT_TRUE(s) << s.error().message;
  auto& db = **s;
  EXPECT_EQ(db.home().value().value(), Eigen::Vector3d(1.0 / 3.0, -2.5, 0.1234567890123));
  EXPECT_EQ(db.pad().value()->p_WP, Eigen::Vector3d(0.5, -0.25, 0.0));
  EXPECT_EQ(db.pad().value()->yaw, 0.7);
  EXPECT_EQ(db.flight_count().value(), 17);
  EXPECT_EQ(db.master_state().value().value(), "charging");
  EXPECT_EQ(db.mission_progress_s().value(), 42.5);
  EXPECT_EQ(db.state_of_charge().value().value(), 0.8125);
  EXPECT_EQ(db.event_count().value(), 2);
}

TEST(Storage, AFreshFileHoldsNothing) {
  TempDb t;
  auto s = Storage::open(t.path());
  ASSERT_TRUE(s);
  EXPECT_FALSE((*s)->home().value().has_value());
  EXPECT_FALSE((*s)->pad().value().has_value());
  EXPECT_EQ((*s)->flight_count().value(), 0);
  EXPECT_FALSE((*s)->master_state().value().has_value());
  EXPECT_FALSE((*s)->state_of_charge().value().has_value());
}

TEST(Storage, WalAndFullSynchronousWrites) {
  TempDb t;
  auto s = Storage::open(t.path());
  ASSERT_TRUE(s);
  EXPECT_EQ(pragma(t.path(), "journal_mode"), "wal");
  // synchronous is per connection: the storage's own must be FULL (2).
  EXPECT_EQ((*s)->synchronous().value(), 2);
  EXPECT_TRUE(fs::exists(t.path() + "-wal"));
}

TEST(Storage, UnopenableAndCorruptFilesAreErrorsNamingTheFile) {
  TempDb t;
  // A directory where the file should be.
  fs::create_directories(t.path());
  auto a = Storage::open(t.path());
  ASSERT_FALSE(a);
  EXPECT_NE(a.error().message.find(t.path()), std::string::npos) << a.error().message;
  fs::remove_all(t.path());
  // Not a database.
  std::ofstream(t.path()) << "this is not an SQLite database, just text long enough to look "
                             "like a header and fail the format check of the library.";
  auto b = Storage::open(t.path());
  ASSERT_FALSE(b);
  EXPECT_NE(b.error().message.find(t.path()), std::string::npos) << b.error().message;
  fs::remove(t.path());
  // A missing directory.
  auto c = Storage::open((t.dir / "no" / "such" / "dir" / "e.sqlite").string());
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().message.find("cannot open the storage database"), std::string::npos);
}

TEST(Storage, MalformedValuesAreErrorsNamingTheKey) {
  TempDb t;
  {
    auto s = Storage::open(t.path());
    ASSERT_TRUE(s);
  }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(t.path().c_str(), &db), SQLITE_OK);
  sqlite3_exec(db,
               "INSERT INTO kv(key, value) VALUES('home_p_WB', '1 2'), ('flight_count', 'many'), "
               "('state_of_charge', 'full');",
               nullptr, nullptr, nullptr);
  sqlite3_close(db);
  auto s = Storage::open(t.path());
  ASSERT_TRUE(s);
  auto home = (*s)->home();
  ASSERT_FALSE(home);
  EXPECT_NE(home.error().message.find("home_p_WB holds '1 2', expected 3 numbers"),
            std::string::npos)
      << home.error().message;
  auto n = (*s)->flight_count();
  ASSERT_FALSE(n);
  EXPECT_NE(n.error().message.find("flight_count"), std::string::npos);
  auto soc = (*s)->state_of_charge();
  ASSERT_FALSE(soc);
  EXPECT_NE(soc.error().message.find("state_of_charge holds 'full'"), std::string::npos);
}

// A week of operations logs some 20 000 events; the log keeps the latest
// max_events, so the file stops growing.
TEST(Storage, TheEventLogIsBoundedAndTheFileStopsGrowing) {
  TempDb t;
  auto s = Storage::open(t.path(), 1000);
  ASSERT_TRUE(s);
  auto& db = **s;
  const auto size = [&] {
    uintmax_t n = 0;
    for (const char* suffix : {"", "-wal"}) {
      std::error_code ec;
      const auto b = fs::file_size(t.path() + suffix, ec);
      if (!ec) n += b;
    }
    return n;
  };
  for (int i = 0; i < 3000; ++i) ASSERT_TRUE(db.log_event(i, "touchdown", "landing", "charging"));
  const auto after_3000 = size();
  for (int i = 3000; i < 12000; ++i) {
    ASSERT_TRUE(db.log_event(i, "touchdown", "landing", "charging", "detail text"));
  }
  EXPECT_LE(db.event_count().value(), 1000 + 10);
  EXPECT_GE(db.event_count().value(), 1000);
  EXPECT_LT(size(), after_3000 + 200000) << "the file keeps growing";
}

TEST(Storage, EventsKeepTheirDetailAndAnOldFileGainsTheColumn) {
  TempDb t;
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(t.path().c_str(), &db), SQLITE_OK);
    sqlite3_exec(db,
                 "CREATE TABLE events(id INTEGER PRIMARY KEY, t_s REAL NOT NULL, event TEXT NOT "
                 "NULL, from_state TEXT NOT NULL, to_state TEXT NOT NULL);"
                 "INSERT INTO events(t_s, event, from_state, to_state) VALUES(1, 'start', 'idle', "
                 "'takeoff');",
                 nullptr, nullptr, nullptr);
    sqlite3_close(db);
  }
  auto s = Storage::open(t.path());
  ASSERT_TRUE(s) << s.error().message;
  ASSERT_TRUE((*s)->log_event(2.0, "takeoff_failed", "takeoff", "grounded", "motor 3, \"slow\""));
  EXPECT_EQ((*s)->event_count().value(), 2);
}

TEST(Storage, AFullDiskFailsEveryWriteWithSqlitesWordsAndReadsGoOn) {
  TempDb t;
  auto s = Storage::open(t.path());
  ASSERT_TRUE(s);
  auto& db = **s;
  ASSERT_TRUE(db.save_flight_count(3));
  db.simulate_full_disk(true);
  const auto w = db.save_flight_count(4);
  ASSERT_FALSE(w);
  EXPECT_NE(w.error().message.find("database or disk is full"), std::string::npos);
  EXPECT_NE(w.error().message.find(t.path()), std::string::npos);
  EXPECT_FALSE(db.log_event(1.0, "start", "idle", "takeoff"));
  EXPECT_FALSE(db.save_state("takeoff", 0.0));
  EXPECT_EQ(db.flight_count().value(), 3);
  db.simulate_full_disk(false);
  EXPECT_TRUE(db.save_flight_count(4));
  EXPECT_EQ(db.flight_count().value(), 4);
}

}  // namespace

namespace {

// A snapshot is the storage as it was, with its note, and a later write
// to the storage does not reach it; a full disk fails it and leaves the
// previous snapshot whole.
TEST(Storage, ASnapshotHoldsTheStorageAsItWasAndItsNote) {
  TempDb db;
  const std::string snap = (db.dir / "checkpoint.sqlite").string();
  auto s = Storage::open(db.path());
  ASSERT_TRUE(s) << s.error().message;
  ASSERT_TRUE((*s)->save_flight_count(7));
  ASSERT_TRUE((*s)->log_event(12.5, "touchdown", "landing", "charging"));
  ASSERT_TRUE((*s)->snapshot(snap, "{\"t_ns\": 1}"));
  ASSERT_TRUE((*s)->save_flight_count(8));
  EXPECT_FALSE(fs::exists(snap + ".tmp"));
  EXPECT_EQ(Storage::snapshot_note(snap).value(), "{\"t_ns\": 1}");
  {
    auto copy = Storage::open(snap);
    ASSERT_TRUE(copy) << copy.error().message;
    EXPECT_EQ((*copy)->flight_count().value(), 7);
    EXPECT_EQ((*copy)->event_count().value(), 1);
  }
  (*s)->simulate_full_disk(true);
  const aerie::Status full = (*s)->snapshot(snap, "{\"t_ns\": 2}");
  ASSERT_FALSE(full);
  EXPECT_NE(full.error().message.find("database or disk is full"), std::string::npos);
  EXPECT_EQ(Storage::snapshot_note(snap).value(), "{\"t_ns\": 1}");
}

TEST(Storage, AFileThatIsNoSnapshotHasNoNote) {
  TempDb db;
  { auto s = Storage::open(db.path()); }
  const auto note = Storage::snapshot_note(db.path());
  ASSERT_FALSE(note);
  EXPECT_NE(note.error().message.find("not a checkpoint"), std::string::npos);
  EXPECT_FALSE(Storage::snapshot_note((db.dir / "missing.sqlite").string()));
}

}  // namespace
