// `aerie campaign` end to end: a small sweep run with one and with two
// processes, killed and resumed, and refused input.

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "aerie_process.hpp"
#include "run_aerie.hpp"
#include "small_campaign.hpp"

namespace aerie::testing {
namespace {

namespace fs = std::filesystem;

class CampaignCli : public SmallCampaignTest {
 protected:
  // Every aerie process whose command line names `needle`.
  static int processes_naming(const std::string& needle) {
    int n = 0;
    for (const auto& e : fs::directory_iterator("/proc")) {
      const std::string cmdline = slurp(e.path() / "cmdline");
      if (cmdline.find(needle) != std::string::npos &&
          cmdline.find("bin/aerie") != std::string::npos)
        ++n;
    }
    return n;
  }
  static size_t records(const fs::path& out) {
    size_t n = 0;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(out / "runs", ec))
      n += e.path().extension() == ".json";
    return n;
  }
};

TEST_F(CampaignCli, RecordedRunsKeepTheirRecordingAndTheSameResults) {
  const fs::path plain = dir_ / "plain", all = dir_ / "all", failed = dir_ / "failed";
  const auto p = run_aerie("campaign " + campaign_ + " --out " + plain.string() + " --jobs 2");
  ASSERT_EQ(p.exit_code, 0) << p.err;
  const auto a = run_aerie("campaign " + campaign_ + " --out " + all.string() + " --record all");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(slurp(plain / "flights.csv"), slurp(all / "flights.csv"));
  for (const char* id : {"c0-s1", "c1-s1", "c0-s2", "c1-s2"}) {
    const std::string mcap = slurp(all / "runs" / id / "run.mcap");
    ASSERT_GT(mcap.size(), 16u) << id;
    EXPECT_EQ(mcap.substr(1, 4), "MCAP");
    EXPECT_EQ(mcap.substr(mcap.size() - 7, 4), "MCAP");  // the closing magic: a finished file
  }
  // Only failed runs keep theirs: these all exited 0.
  const auto f =
      run_aerie("campaign " + campaign_ + " --out " + failed.string() + " --record failed");
  ASSERT_EQ(f.exit_code, 0) << f.err;
  for (const char* id : {"c0-s1", "c1-s1", "c0-s2", "c1-s2"})
    EXPECT_FALSE(fs::exists(failed / "runs" / id / "run.mcap")) << id;
  const auto bad =
      run_aerie("campaign " + campaign_ + " --out " + (dir_ / "bad").string() + " --record some");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("--record: expected none, all or failed, got 'some'"), std::string::npos)
      << bad.err;
}

TEST_F(CampaignCli, ResultsAreTheSameWithOneOrTwoProcesses) {
  const fs::path one = dir_ / "one", two = dir_ / "two";
  const auto r1 = run_aerie("campaign " + campaign_ + " --out " + one.string() + " --jobs 1");
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const auto r2 = run_aerie("campaign " + campaign_ + " --out " + two.string() + " --jobs 2");
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const std::string flights = slurp(one / "flights.csv");
  EXPECT_EQ(flights, slurp(two / "flights.csv"));
  EXPECT_EQ(slurp(one / "campaign.json"), slurp(two / "campaign.json"));
  // One row per flight of every run, in the plan's order, with its seed and wind.
  const auto rows = csv_rows(flights);
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0][0], "run");
  EXPECT_EQ(rows[0][2], "wind.mean_kmh");
  EXPECT_EQ(rows[1][0], "c0-s1");
  EXPECT_EQ(rows[2][0], "c1-s1");
  EXPECT_EQ(rows[2][2], "20");
  EXPECT_EQ(rows[4][0], "c1-s2");
  EXPECT_EQ(rows[4][1], "2");
  // Each row is the run's own flights.csv row.
  const auto own = csv_rows(slurp(one / "runs" / "c1-s2" / "flights.csv"));
  ASSERT_EQ(own.size(), 2u);
  EXPECT_EQ(std::vector<std::string>(rows[4].begin() + 3, rows[4].end()), own[1]);
  const auto j = nlohmann::json::parse(slurp(one / "campaign.json"));
  ASSERT_EQ(j["cells"].size(), 2u);
  EXPECT_EQ(j["cells"][1]["sweep"]["wind.mean_kmh"], 20.0);
  EXPECT_EQ(j["cells"][1]["runs"], 2);
  EXPECT_EQ(j["cells"][0]["flights"], 2);
  EXPECT_EQ(j["runs_finished"], 4);
  EXPECT_NE(r1.out.find("wind.mean_kmh=20: 2 runs, 2 landings"), std::string::npos) << r1.out;
  // flights.sqlite holds the same rows, the numbers as numbers.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2((one / "flights.sqlite").c_str(), &db, SQLITE_OPEN_READONLY, nullptr),
            SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db,
                               "SELECT count(*), sum(\"wind.mean_kmh\"), typeof(error_m) FROM "
                               "flights",
                               -1, &st, nullptr),
            SQLITE_OK);
  ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_int(st, 0), 4);
  EXPECT_EQ(sqlite3_column_double(st, 1), 40.0);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(st, 2)), "real");
  sqlite3_finalize(st);
  sqlite3_close(db);
  // Run again: every run is kept, none flown twice.
  const auto again = run_aerie("campaign " + campaign_ + " --out " + one.string());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("4 finished and kept; 0 to run"), std::string::npos) << again.err;
  EXPECT_EQ(slurp(one / "flights.csv"), flights);
}

TEST_F(CampaignCli, AKilledCampaignResumesWithNoRunDoneTwice) {
  const fs::path out = dir_ / "killed";
  {
    AerieProcess p("campaign " + campaign_ + " --out " + out.string() + " --jobs 1", dir_, "first");
    ASSERT_TRUE(p.started());
    ASSERT_TRUE(wait_for([&] { return records(out) >= 1 || p.ended(); }, 120.0)) << p.err();
    ASSERT_FALSE(p.ended()) << p.err();
    p.kill(SIGKILL);
    EXPECT_EQ(p.wait(), 128 + SIGKILL);
  }
  // The run it was flying died with it.
  EXPECT_TRUE(wait_for([&] { return processes_naming(out.string()) == 0; }, 5.0));
  const size_t kept = records(out);
  ASSERT_GE(kept, 1u);
  ASSERT_LT(kept, 4u);
  std::map<std::string, std::string> before;
  for (const auto& e : fs::directory_iterator(out / "runs")) {
    if (e.path().extension() == ".json") before[e.path().string()] = slurp(e.path());
  }
  const auto r = run_aerie("campaign " + campaign_ + " --out " + out.string() + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(std::to_string(kept) + " finished and kept; " + std::to_string(4 - kept) +
                       " to run"),
            std::string::npos)
      << r.err;
  // The finished runs' records (with their wall times) are the ones written before the kill.
  for (const auto& [file, text] : before) EXPECT_EQ(slurp(file), text) << file;
  // And the result is the uninterrupted campaign's.
  const fs::path whole = dir_ / "whole";
  ASSERT_EQ(run_aerie("campaign " + campaign_ + " --out " + whole.string()).exit_code, 0);
  EXPECT_EQ(slurp(out / "flights.csv"), slurp(whole / "flights.csv"));
  EXPECT_EQ(slurp(out / "campaign.json"), slurp(whole / "campaign.json"));
}

TEST_F(CampaignCli, BadInputIsOneSentenceBeforeAnyRun) {
  const auto expect = [&](const std::string& args, const std::string& part) {
    const auto r = run_aerie(args);
    EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  };
  const std::string out = (dir_ / "bad").string();
  expect("campaign " + campaign_, "--out");
  expect("campaign " + campaign_ + " --out " + out + " --seeds 3:1", "--seeds: expected seeds A:B");
  expect("campaign " + campaign_ + " --out " + out + " --set wind.mean_kmh=-3",
         "small.yaml: --set wind.mean_kmh");
  expect("campaign " + campaign_ + " --out " + out + " --set no.such=1", "no");
  expect("campaign " + campaign_ + " --out " + out + " --backend cloud", "--backend");
  expect("campaign " + (dir_ / "missing.yaml").string() + " --out " + out, "missing.yaml");
  EXPECT_FALSE(fs::exists(out + "/runs")) << "nothing is written for bad input";
  // A directory holding something else is not a campaign's.
  fs::create_directories(dir_ / "other");
  std::ofstream(dir_ / "other" / "notes.txt") << "mine\n";
  expect("campaign " + campaign_ + " --out " + (dir_ / "other").string(),
         "holds files but no campaign");
  EXPECT_EQ(slurp(dir_ / "other" / "notes.txt"), "mine\n");
}

}  // namespace
}  // namespace aerie::testing
