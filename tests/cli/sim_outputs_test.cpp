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
#include <fstream>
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
  EXPECT_NE(again.err.find("--force to replace its files"), std::string::npos) << again.err;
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

// Flights numbered 1, 2, ... with no gap, and events in time order.
void expect_one_run(const fs::path& dir) {
  const Csv flights = read_csv(dir / "flights.csv");
  for (size_t i = 1; i < flights.rows.size(); ++i) EXPECT_EQ(flights.rows[i][0], std::to_string(i));
  const Csv events = read_csv(dir / "events.csv");
  for (size_t i = 2; i < events.rows.size(); ++i)
    EXPECT_LE(std::stod(events.rows[i - 1][0]), std::stod(events.rows[i][0])) << "row " << i;
}

// Killed while it flies, a run resumes from its last checkpoint (the
// vehicle at rest on the pad) and runs to its own end; resuming the same
// checkpoint twice gives the same flights and events, byte for byte.
TEST(SimOutputs, AKilledRunResumesFromItsCheckpointToItsEnd) {
  TempDir d;
  const fs::path copy = d.path.string() + "_copy";
  fs::remove_all(copy);
  const pid_t pid = spawn_aerie({"sim", "--duration", "1h", "--out", d.path.string()});
  // Killed once two flights are written, wherever the third one is then.
  for (int i = 0; i < 600 && read_csv(d.path / "flights.csv").rows.size() < 3; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(fs::exists(d.path / "checkpoint.sqlite"));
  fs::copy(d.path, copy);
  const auto r = run_aerie("sim --resume --json --out " + d.path.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(run_aerie("sim --resume --json --out " + copy.string()).exit_code, 0);
  for (const char* f : {"events.csv", "flights.csv"})
    EXPECT_EQ(slurp(d.path / f), slurp(copy / f)) << f;
  fs::remove_all(copy);
  const auto j = nlohmann::json::parse(r.out);
  // The run's own duration (not the scenario's 4 h), a flight in the air
  // then flown to its end.
  EXPECT_GE(j["sim_s"].get<double>(), 3600.0);
  EXPECT_LT(j["sim_s"].get<double>(), 3600.0 + 900.0);
  EXPECT_GT(j["resumed_from_s"].get<double>(), 0.0);
  EXPECT_EQ(j["landed_on_pad"], j["flights"]);
  EXPECT_EQ(j["crashes"], 0);
  expect_valid(d.path / "events.csv", "t_s");
  expect_valid(d.path / "flights.csv", "flight");
  expect_one_run(d.path);
  const Csv flights = read_csv(d.path / "flights.csv");
  EXPECT_EQ(static_cast<int>(flights.rows.size()) - 1, j["flights"].get<int>());
  EXPECT_GE(j["flights"].get<int>(), 5);
  auto storage = aerie::autonomy::Storage::open((d.path / "engine.sqlite").string());
  ASSERT_TRUE(storage) << storage.error().message;
  EXPECT_EQ((*storage)->flight_count().value(), j["flights"].get<int>());
}

// A run that reached its duration goes on with a longer one, from its end.
TEST(SimOutputs, AFinishedRunIsExtendedByALongerDuration) {
  TempDir d;
  ASSERT_EQ(run_aerie("sim --duration 30m --out " + d.path.string()).exit_code, 0);
  const auto first = nlohmann::json::parse(slurp(d.path / "summary.json"));
  const auto same = run_aerie("sim --resume --out " + d.path.string());
  EXPECT_EQ(same.exit_code, 1);
  EXPECT_NE(same.err.find("already reached 30m"), std::string::npos) << same.err;
  const auto r = run_aerie("sim --resume --duration 60m --json --out " + d.path.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // To the new duration, or to the end of a flight still in the air then.
  EXPECT_GE(j["sim_s"].get<double>(), 3600.0);
  EXPECT_LT(j["sim_s"].get<double>(), 3600.0 + 900.0);
  EXPECT_GT(j["flights"].get<int>(), first["flights"].get<int>());
  EXPECT_EQ(j["landed_on_pad"], j["flights"]);
  expect_one_run(d.path);
}

TEST(SimOutputs, ResumeIsRefusedWithAReasonWhenItCannotContinue) {
  TempDir d;
  const std::string out = " --out " + d.path.string();
  auto nothing = run_aerie("sim --resume" + out);
  EXPECT_EQ(nothing.exit_code, 1);
  EXPECT_NE(nothing.err.find("no checkpoint to resume from"), std::string::npos) << nothing.err;
  ASSERT_EQ(run_aerie("sim --duration 10m" + out).exit_code, 0);
  for (const std::string& bad :
       {std::string("sim --resume --force"), std::string("sim --resume --seed 3"),
        std::string("sim --resume --set wind.mean_kmh=5")}) {
    const auto r = run_aerie(bad + " --duration 20m" + out);
    EXPECT_EQ(r.exit_code, 1) << bad;
    EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
  }
  EXPECT_EQ(run_aerie("sim --resume --duration 20m").exit_code, 1);  // no --out
  // The run's scenario is not the one its files were written from.
  { std::ofstream(d.path / "scenario.yaml", std::ios::app) << "# edited\n"; }
  const auto changed = run_aerie("sim --resume --duration 20m" + out);
  EXPECT_EQ(changed.exit_code, 1);
  EXPECT_NE(changed.err.find("cannot be resumed"), std::string::npos) << changed.err;
  // A CSV file cut shorter than its checkpoint.
  fs::resize_file(d.path / "flights.csv", 10);
  const auto cut = run_aerie("sim --resume --duration 20m" + out);
  EXPECT_EQ(cut.exit_code, 1);
}

// Python's csv module, an RFC 4180 reader we did not write, reads every
// output CSV back: each row with the header's number of fields, and the
// messages that hold commas intact (the motor check's "abort N, retry in").
TEST(SimOutputs, EveryCsvReadsBackWithPythonsCsvModule) {
  TempDir d;
  ASSERT_EQ(
      run_aerie("sim " + aerie::testing::source_path("config/scenarios/motor-check-fails.yaml") +
                " --duration 40m --out " + d.path.string())
          .exit_code,
      0);
  const std::string script =
      "import csv, sys\n"
      "for name in sys.argv[2:]:\n"
      "    rows = list(csv.reader(open(sys.argv[1] + '/' + name, newline='')))\n"
      "    widths = sorted(set(len(r) for r in rows[1:]))\n"
      "    commas = sum(1 for r in rows[1:] for f in r if ',' in f)\n"
      "    print(name, len(rows[0]), len(rows) - 1, widths, commas)\n";
  { std::ofstream(d.path / "read.py") << script; }
  const std::string cmd = "python3 " + (d.path / "read.py").string() + " " + d.path.string() +
                          " events.csv flights.csv resources.csv battery.csv > " +
                          (d.path / "read.out").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(d.path / "read.out");
  std::istringstream lines(slurp(d.path / "read.out"));
  int files = 0;
  for (std::string name, widths; lines >> name;) {
    int header = 0, rows = 0, commas = 0;
    lines >> header >> rows;
    std::getline(lines >> std::ws, widths);
    std::istringstream rest(widths.substr(widths.find(']') + 1));
    rest >> commas;
    widths = widths.substr(0, widths.find(']') + 1);
    ++files;
    if (name != "flights.csv") {  // its takeoffs never left the pad
      EXPECT_GT(rows, 0) << name;
    }
    if (rows > 0) {
      char one_width[32];
      std::snprintf(one_width, sizeof one_width, "[%d]", header);
      EXPECT_EQ(widths, one_width) << name << ": rows of other widths";
    }
    if (name == "events.csv") {
      EXPECT_GT(commas, 0) << "no message with a comma was read back";
    }
  }
  EXPECT_EQ(files, 4);
  // battery.csv: a row every 10 simulated seconds of the run (it ends
  // once the vehicle is grounded) and one at its end, its charge within [0, 1].
  const auto battery = aerie::testing::csv_rows(slurp(d.path / "battery.csv"));
  ASSERT_EQ(battery[0], (std::vector<std::string>{"t_s", "soc", "voltage_v", "state"}));
  const double sim_s = nlohmann::json::parse(slurp(d.path / "summary.json"))["sim_s"].get<double>();
  EXPECT_EQ(battery.size() - 1, static_cast<size_t>(std::floor(sim_s / 10.0)) + 2);
  EXPECT_NEAR(std::stod(battery.back()[0]), sim_s, 0.01);
  EXPECT_EQ(battery.back()[3], "grounded");
  for (size_t i = 1; i < battery.size(); ++i) {
    const double soc = std::stod(battery[i][1]);
    EXPECT_TRUE(soc >= 0.0 && soc <= 1.0) << i;
    if (i + 1 < battery.size()) {
      EXPECT_NEAR(std::stod(battery[i][0]), 10.0 * static_cast<double>(i - 1), 0.05) << i;
    }
  }
}

}  // namespace
