// `aerie sim`'s output directory: written as the run goes, refused when it
// holds another run, left readable by a signal or by SIGKILL at any moment.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "aerie/autonomy/storage.hpp"
#include "aerie/core/random.hpp"
#include "run_aerie.hpp"

extern char** environ;

using aerie::testing::run_aerie;
using aerie::testing::slurp;

namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path =
      fs::temp_directory_path() / ("aerie_out_" + std::to_string(::getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::remove_all(path); }
  ~TempDir() { fs::remove_all(path); }
};

// Rows of a CSV file, fields split with RFC 4180 quoting; `complete` is false
// when the file does not end with a line break (a torn last row).
struct Csv {
  std::vector<std::vector<std::string>> rows;
  bool complete = true;
};

Csv read_csv(const fs::path& p) {
  const std::string text = slurp(p);
  Csv c;
  c.complete = !text.empty() && text.back() == '\n';
  std::vector<std::string> row;
  std::string field;
  bool quoted = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (quoted) {
      if (ch == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        field += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      row.push_back(field);
      field.clear();
    } else if (ch == '\n') {
      row.push_back(field);
      field.clear();
      c.rows.push_back(row);
      row.clear();
    } else {
      field += ch;
    }
  }
  return c;
}

// Every row has the header's number of fields, and the file ends on a row.
void expect_valid(const fs::path& p, const std::string& header_start) {
  const Csv c = read_csv(p);
  ASSERT_TRUE(c.complete) << p << " ends in a torn row";
  ASSERT_FALSE(c.rows.empty()) << p << " has no header";
  ASSERT_EQ(c.rows[0][0], header_start) << p;
  for (size_t i = 1; i < c.rows.size(); ++i) {
    EXPECT_EQ(c.rows[i].size(), c.rows[0].size()) << p << " row " << i;
  }
}

pid_t spawn_aerie(const std::vector<std::string>& args) {
  std::vector<std::string> argv_s{std::string(AERIE_BINARY_DIR) + "/bin/aerie"};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

TEST(SimOutputs, ANonEmptyDirectoryIsRefusedUnlessForced) {
  TempDir d;
  fs::create_directories(d.path);
  { std::ofstream(d.path / "notes.txt") << "keep me\n"; }
  const auto r = run_aerie("sim --duration 2m --out " + d.path.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not empty (it holds notes.txt)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d.path / "events.csv"));
  // --force replaces a run's own files only: the notes stay, and the
  // directory (still not empty of them) is refused.
  const auto f = run_aerie("sim --duration 2m --force --out " + d.path.string());
  EXPECT_EQ(f.exit_code, 1);
  EXPECT_EQ(slurp(d.path / "notes.txt"), "keep me\n");
  fs::remove(d.path / "notes.txt");
  ASSERT_EQ(run_aerie("sim --duration 2m --out " + d.path.string()).exit_code, 0);
  const auto again = run_aerie("sim --duration 2m --out " + d.path.string());
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.err.find("give --force"), std::string::npos);
  ASSERT_EQ(run_aerie("sim --duration 2m --force --out " + d.path.string()).exit_code, 0);
  expect_valid(d.path / "events.csv", "t_s");
}

TEST(SimOutputs, SigtermEndsTheRunCleanlyWithItsFilesWritten) {
  TempDir d;
  const pid_t pid = spawn_aerie({"sim", "--duration", "4h", "--out", d.path.string()});
  std::this_thread::sleep_for(std::chrono::seconds(3));
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  const auto summary = nlohmann::json::parse(slurp(d.path / "summary.json"));
  EXPECT_EQ(summary["interrupted"], "SIGTERM");
  EXPECT_LT(summary["sim_s"].get<double>(), 4 * 3600.0);
  expect_valid(d.path / "events.csv", "t_s");
  expect_valid(d.path / "flights.csv", "flight");
  EXPECT_EQ(static_cast<int>(read_csv(d.path / "flights.csv").rows.size()) - 1,
            summary["flights"].get<int>());
}

// SIGKILL at five moments drawn from a seeded generator: whatever was
// happening, the CSV files hold whole rows up to the last completed flight
// (every flight on the pad has its touchdown event), and the storage opens.
TEST(SimOutputs, SigkillAtAnyMomentLeavesValidFilesAndAReadableStorage) {
  aerie::Rng rng(2026);
  for (int k = 0; k < 5; ++k) {
    TempDir d;
    const double delay_s = rng.uniform(0.5, 7.0);
    const pid_t pid = spawn_aerie({"sim", "--duration", "4h", "--out", d.path.string()});
    std::this_thread::sleep_for(std::chrono::duration<double>(delay_s));
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status));
    SCOPED_TRACE("killed after " + std::to_string(delay_s) + " s");
    EXPECT_FALSE(fs::exists(d.path / "summary.json.tmp") && fs::exists(d.path / "summary.json"));
    expect_valid(d.path / "events.csv", "t_s");
    expect_valid(d.path / "flights.csv", "flight");
    const Csv events = read_csv(d.path / "events.csv");
    const Csv flights = read_csv(d.path / "flights.csv");
    // Written as the run went: a landing's touchdown event is followed at once
    // by its flight's row, so every landing but one the kill came between
    // has its row.
    int landings = 0;
    for (size_t i = 1; i + 1 < events.rows.size(); ++i) {
      const auto& e = events.rows[i];
      landings += e[1] == "touchdown" && e[2] != "relanding";
    }
    EXPECT_GE(static_cast<int>(flights.rows.size()) - 1, landings);
    for (size_t i = 1; i < flights.rows.size(); ++i) {
      const auto& f = flights.rows[i];
      EXPECT_EQ(f[0], std::to_string(i));  // flights numbered 1, 2, ... with no gap
      if (f[3] != "pad") continue;
      const bool touchdown =
          std::any_of(events.rows.begin(), events.rows.end(),
                      [&](const auto& e) { return e[1] == "touchdown" && e[0] == f[2]; });
      EXPECT_TRUE(touchdown) << "flight " << f[0] << " has no touchdown event at " << f[2];
    }
    auto storage = aerie::autonomy::Storage::open((d.path / "engine.sqlite").string());
    ASSERT_TRUE(storage) << storage.error().message;
    const auto n = (*storage)->event_count();
    ASSERT_TRUE(n) << n.error().message;
    // The storage logs an event before the CSV file does.
    EXPECT_GE(*n, static_cast<int>(events.rows.size()) - 1);
    const auto count = (*storage)->flight_count();
    ASSERT_TRUE(count);
    EXPECT_GE(*count, static_cast<int>(flights.rows.size()) - 1);
  }
}

}  // namespace
