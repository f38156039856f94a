// The landing station end to end: `aerie sim` downlinks every capture to
// its own station, the catalogue and the bytes on disk agree with the
// vehicle's onboard index, and a stand-alone `aerie station serve` process
// is driven by the `aerie station` commands and by a vehicle given --station.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "aerie/payload/sha256.hpp"
#include "run_aerie.hpp"

extern char** environ;

using aerie::testing::csv_rows;
using aerie::testing::run_aerie;
using aerie::testing::slurp;
using aerie::testing::source_path;

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct TempDir {
  fs::path path =
      fs::temp_directory_path() / ("aerie_station_cli_" + std::to_string(::getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::remove_all(path); }
  ~TempDir() { fs::remove_all(path); }
};

// name -> (sha256, bytes) of the rows of `sql` in the SQLite file `db`.
std::map<std::string, std::pair<std::string, int64_t>> rows(const fs::path& db, const char* sql) {
  std::map<std::string, std::pair<std::string, int64_t>> out;
  sqlite3* h = nullptr;
  EXPECT_EQ(sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK) << db;
  sqlite3_stmt* st = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(h, sql, -1, &st, nullptr), SQLITE_OK) << sqlite3_errmsg(h);
  while (st && sqlite3_step(st) == SQLITE_ROW) {
    out[reinterpret_cast<const char*>(sqlite3_column_text(st, 0))] = {
        reinterpret_cast<const char*>(sqlite3_column_text(st, 1)), sqlite3_column_int64(st, 2)};
  }
  sqlite3_finalize(st);
  sqlite3_close(h);
  return out;
}

// Every capture the vehicle indexed is complete at the station with the same
// checksum and size, stored once on disk under its checksum.
void expect_station_holds_everything(const fs::path& run, const fs::path& station) {
  const auto onboard = rows(run / "engine.sqlite", "SELECT name, sha256, bytes FROM captures;");
  const auto at_station =
      rows(station / "station.sqlite",
           "SELECT name, sha256, bytes FROM captures WHERE state = 'complete';");
  ASSERT_FALSE(onboard.empty());
  EXPECT_EQ(onboard, at_station);
  for (const auto& [name, c] : at_station) {
    const fs::path f = station / "captures" / c.first.substr(0, 2) / (c.first + ".png");
    ASSERT_TRUE(fs::exists(f)) << name;
    EXPECT_EQ(static_cast<int64_t>(fs::file_size(f)), c.second) << name;
    EXPECT_EQ(aerie::payload::sha256_hex(slurp(f)), c.first) << name;
  }
}

TEST(StationCli, TheRunsOwnStationReceivesEveryCaptureWithItsChecksum) {
  TempDir d;
  const auto r = run_aerie("sim --duration 1h --flights 2 --out " + d.path.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json s = json::parse(slurp(d.path / "summary.json"));
  EXPECT_GT(s["captures"].get<int>(), 20);
  EXPECT_EQ(s["downlinked"], s["captures"]);
  EXPECT_EQ(s["downlinked_bytes"], s["capture_bytes"]);
  EXPECT_EQ(s["data_lost"], 0);
  EXPECT_GT(s["downlink_s"].get<double>(), 0.0);
  expect_station_holds_everything(d.path, d.path / "station");
  EXPECT_NE(r.out.find("aerie station serve --data " + (d.path / "station").string()),
            std::string::npos)
      << r.out;
}

// The shipped mission-update scenario with its paths made absolute and the
// operator's timeline replaced by `timeline`.
std::string mission_update_scenario(const std::string& timeline) {
  std::string text = slurp(source_path("config/scenarios/mission-update.yaml"));
  text = text.substr(0, text.find("\noperator:") + 1);
  for (size_t at = 0; (at = text.find("../", at)) != std::string::npos;)
    text.replace(at, 3, source_path("config/"));
  return text + "operator:\n" + timeline;
}

TEST(StationCli, AnUploadIsFlownAfterTheNextLandingABadOneIsRefusedAndTheEndLeavesItCharged) {
  TempDir d;
  fs::create_directories(d.path);
  // A negative speed: refused at the station, naming the key.
  {
    std::ofstream(d.path / "bad.yaml") << "name: too-fast\ncruise_speed_mps: -1\nrepeat: once\n"
                                          "corner_tolerance_m: 1.5\nwaypoints:\n"
                                          "  - {p: [0, 0, 8]}\n  - {p: [20, 0, 8]}\n";
  }
  {
    std::ofstream(d.path / "scenario.yaml") << mission_update_scenario(
        "  - {at_s: 3600, upload: " + source_path("config/missions/survey-2min.yaml") +
        "}\n  - {at_s: 4500, upload: " + (d.path / "bad.yaml").string() +
        "}\n  - {at_s: 7200, command: end}\n");
  }
  const auto r = run_aerie("sim " + (d.path / "scenario.yaml").string() + " --out " +
                           (d.path / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string events = slurp(d.path / "run" / "events.csv");
  // The refusal names the key, and the vehicle flies on what it had.
  const auto refused = events.find("operator_upload_refused");
  ASSERT_NE(refused, std::string::npos) << events;
  EXPECT_NE(events.find("cruise_speed_mps", refused), std::string::npos) << events;
  const auto received = events.find(",mission_received,");
  ASSERT_NE(received, std::string::npos) << events;
  const double received_s = std::stod(events.substr(events.rfind('\n', received) + 1));
  const auto flights = csv_rows(slurp(d.path / "run" / "flights.csv"));
  ASSERT_GE(flights.size(), 6u);
  ASSERT_EQ(flights[0][13], "mission");
  ASSERT_EQ(flights[0][14], "mission_version");
  int before = 0, after = 0;
  double last_touchdown_before_s = 0.0;
  for (size_t i = 1; i < flights.size(); ++i) {
    const double takeoff_s = std::stod(flights[i][1]);
    if (takeoff_s < received_s) {
      ++before;
      EXPECT_EQ(flights[i][13], "outdoor-minute") << i;
      EXPECT_EQ(flights[i][14], "0") << i;
      last_touchdown_before_s = std::stod(flights[i][2]);
    } else {
      ++after;
      EXPECT_EQ(flights[i][13], "survey-2min") << i;
      EXPECT_EQ(flights[i][14], "1") << i;
    }
  }
  EXPECT_GE(before, 5);
  EXPECT_GE(after, 2);
  // Received at the first check-in after the landing that followed the upload.
  EXPECT_GE(last_touchdown_before_s, 3600.0);
  EXPECT_LE(received_s - last_touchdown_before_s, 31.0);
  // The end: done, charged, on the pad.
  const json s = json::parse(slurp(d.path / "run" / "summary.json"));
  EXPECT_EQ(s["final_state"], "done");
  EXPECT_TRUE(s["on_pad"].get<bool>());
  EXPECT_GE(s["final_soc"].get<double>(), 0.98);  // the charger said full
  EXPECT_LT(s["sim_s"].get<double>(), 3 * 3600.0);
  EXPECT_NE(r.out.find("final state done, on the pad, charge"), std::string::npos) << r.out;
}

// `aerie ARGS` as a process of its own, its output in `log`.
pid_t spawn_aerie(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> all{std::string(AERIE_BINARY_DIR) + "/bin/aerie"};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, (log.string() + ".err").c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

// `aerie station serve` as its own process; its URL read from its first line.
struct StationProcess {
  pid_t pid = -1;
  std::string url;
  StationProcess(const fs::path& data, const fs::path& log,
                 const std::string& listen = "127.0.0.1:0") {
    pid = spawn_aerie({"station", "serve", "--data", data.string(), "--listen", listen}, log);
    for (int i = 0; i < 200 && url.empty(); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
      const std::string text = slurp(log);
      const auto at = text.find("http://");
      const auto end = text.find('\n', at);
      if (at != std::string::npos && end != std::string::npos) url = text.substr(at, end - at);
    }
  }
  ~StationProcess() { stop(SIGTERM); }
  int stop(int sig) {
    if (pid <= 0) return -1;
    ::kill(pid, sig);
    int status = 0;
    ::waitpid(pid, &status, 0);
    pid = -1;
    return status;
  }
};

// The partial uploads the station holds on disk.
int partial_uploads(const fs::path& data) {
  std::error_code ec;
  int n = 0;
  for (fs::directory_iterator it(data / "incoming", ec), end; !ec && it != end; it.increment(ec))
    n += it->path().extension() == ".part" ? 1 : 0;
  return n;
}

// The captures the station holds complete.
int complete_uploads(const fs::path& data) {
  std::error_code ec;
  int n = 0;
  for (fs::recursive_directory_iterator it(data / "captures", ec), end; !ec && it != end;
       it.increment(ec))
    n += it->path().extension() == ".png" ? 1 : 0;
  return n;
}

// config/scenarios/link-faults.yaml against a real station process that is
// killed with SIGKILL in the middle of a transfer and restarted on its port:
// with the scenario's link drops, its unreachable station, its computer
// reset mid-upload and its 2 MB store, every capture reaches the station
// once, with its checksum, and none is lost.
TEST(StationCli, LinkFaultsAndAStationKilledMidTransferLoseNothingAndStoreNothingTwice) {
  TempDir d;
  fs::create_directories(d.path);
  const fs::path data = d.path / "data";
  auto station = std::make_unique<StationProcess>(data, d.path / "serve1.log");
  ASSERT_FALSE(station->url.empty()) << slurp(d.path / "serve1.log");
  const std::string url = station->url;
  const std::string op = " --token " + (data / "tokens" / "operator.token").string();
  ASSERT_EQ(run_aerie("station command " + url + op + " start").exit_code, 0);

  const fs::path run = d.path / "run";
  const pid_t sim = spawn_aerie(
      {"sim", source_path("config/scenarios/link-faults.yaml"), "--out", run.string(), "--station",
       url, "--station-token", (data / "tokens" / "vehicle.token").string()},
      d.path / "sim.log");
  // Kill the station while it holds a partial upload (mid-transfer), once
  // the scenario's own faults are over (after flight 4, 44 captures).
  bool mid_transfer = false;
  for (int i = 0; i < 60000 && !mid_transfer; ++i) {
    if (complete_uploads(data) >= 50 && partial_uploads(data) > 0) {
      const int status = station->stop(SIGKILL);
      EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
      mid_transfer = partial_uploads(data) > 0;  // still there: the kill caught it
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_TRUE(mid_transfer) << "no transfer seen to kill the station in";
  station = std::make_unique<StationProcess>(data, d.path / "serve2.log",
                                             url.substr(std::string("http://").size()));
  ASSERT_EQ(station->url, url) << slurp(d.path / "serve2.log");

  int status = 0;
  ASSERT_EQ(::waitpid(sim, &status, 0), sim);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0) << slurp(d.path / "sim.log.err");
  const json s = json::parse(slurp(run / "summary.json"));
  EXPECT_EQ(s["data_lost"], 0);
  EXPECT_EQ(s["captures_refused"], 0);
  EXPECT_GT(s["captures"].get<int>(), 60);
  EXPECT_EQ(s["downlinked"], s["captures"]);
  // Five link drops, the unreachable station and the reset (each
  // mid-transfer, as the scenario times them), and the kill.
  EXPECT_GE(s["link_interruptions"].get<int>(), 8);
  // The store reached its quota: what the station holds was dropped on board.
  int64_t on_board = 0;
  for (const auto& f : fs::directory_iterator(run / "payload"))
    on_board += f.path().extension() == ".png" ? static_cast<int64_t>(f.file_size()) : 0;
  EXPECT_LE(on_board, 2'000'000);
  EXPECT_GT(s["capture_bytes"].get<int64_t>(), 2 * on_board);
  // Every capture once at the station, with its checksum; nothing half-done.
  expect_station_holds_everything(run, data);
  EXPECT_EQ(complete_uploads(data), s["captures"].get<int>());
  EXPECT_EQ(partial_uploads(data), 0);
  EXPECT_TRUE(WIFEXITED(station->stop(SIGTERM)));
}

TEST(StationCli, AStandAloneStationIsDrivenByTheStationCommandsAndAVehicle) {
  TempDir d;
  fs::create_directories(d.path);
  StationProcess station(d.path / "data", d.path / "serve.log");
  ASSERT_FALSE(station.url.empty()) << slurp(d.path / "serve.log");
  const std::string op = " --token " + (d.path / "data" / "tokens" / "operator.token").string();
  // A new station waits for the operator's start.
  auto status = run_aerie("station status " + station.url + op);
  ASSERT_EQ(status.exit_code, 0) << status.err;
  EXPECT_EQ(json::parse(status.out)["campaign"], "waiting");
  // A mission that fails the checks is refused with their sentence.
  { std::ofstream(d.path / "bad.yaml") << "name: bad\ncruise_speed_mps: -1\nwaypoints: []\n"; }
  auto bad = run_aerie("station mission upload " + station.url + op + " " +
                       (d.path / "bad.yaml").string());
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("422 uploaded mission:2: cruise_speed_mps: expected a number in"),
            std::string::npos)
      << bad.err;
  auto good = run_aerie("station mission upload " + station.url + op + " " +
                        source_path("config/missions/outdoor-minute.yaml"));
  EXPECT_EQ(good.exit_code, 0) << good.err;
  EXPECT_NE(good.out.find("mission outdoor-minute is version 1"), std::string::npos) << good.out;
  ASSERT_EQ(run_aerie("station command " + station.url + op + " start").exit_code, 0);
  // A vehicle given the station downlinks to it.
  const auto run = d.path / "run";
  auto sim = run_aerie("sim --duration 1h --flights 1 --out " + run.string() + " --station " +
                       station.url + " --station-token " +
                       (d.path / "data" / "tokens" / "vehicle.token").string());
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  EXPECT_FALSE(fs::exists(run / "station"));
  expect_station_holds_everything(run, d.path / "data");
  // The export copies every capture with its metadata as JSON Lines.
  auto exported = run_aerie("station export " + station.url + op + " " + (d.path / "x").string());
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  const std::string lines = slurp(d.path / "x" / "captures.jsonl");
  const json summary = json::parse(slurp(run / "summary.json"));
  EXPECT_EQ(static_cast<int>(std::count(lines.begin(), lines.end(), '\n')),
            summary["captures"].get<int>());
  const json first = json::parse(lines.substr(0, lines.find('\n')));
  EXPECT_EQ(aerie::payload::sha256_hex(slurp(d.path / "x" / first["name"].get<std::string>())),
            first["sha256"]);
  EXPECT_TRUE(first.contains("lat_deg") && first.contains("yaw_deg") && first.contains("flight"));
  // The operator's token is needed: the vehicle's is refused for commands.
  auto refused = run_aerie("station command " + station.url + " --token " +
                           (d.path / "data" / "tokens" / "vehicle.token").string() + " end");
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("403 the vehicle token may not do this"), std::string::npos)
      << refused.err;
  EXPECT_TRUE(WIFEXITED(station.stop(SIGTERM)));
}

}  // namespace
