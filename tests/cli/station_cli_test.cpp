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
#include <thread>

#include "aerie/payload/sha256.hpp"
#include "run_aerie.hpp"

extern char** environ;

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

// `aerie station serve` as its own process; its URL read from its first line.
struct StationProcess {
  pid_t pid = -1;
  std::string url;
  StationProcess(const fs::path& data, const fs::path& log) {
    std::vector<std::string> args{std::string(AERIE_BINARY_DIR) + "/bin/aerie",
                                  "station",
                                  "serve",
                                  "--data",
                                  data.string(),
                                  "--listen",
                                  "127.0.0.1:0"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    EXPECT_EQ(posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&fa);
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
