// `aerie campaign --backend slurm` against a real Slurm: the single-node
// cluster of scripts/slurm-local.sh (munged, slurmctld and slurmd on
// localhost), started here and stopped after. A cluster that cannot start
// fails the test with the daemons' own words.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "aerie_process.hpp"
#include "run_aerie.hpp"
#include "small_campaign.hpp"

namespace aerie::testing {
namespace {

namespace fs = std::filesystem;

class CampaignSlurm : public SmallCampaignTest {
 protected:
  static void SetUpTestSuite() {
    // One place for every test process (they run one at a time: the LOCK in
    // tests/CMakeLists.txt), so that daemons a crashed process left behind
    // are stopped here before a cluster is started again on their ports.
    cluster_ = fs::temp_directory_path() / "aerie_slurm_test_cluster";
    const std::string stop =
        "bash " + source_path("scripts/slurm-local.sh") + " stop " + cluster_.string();
    (void)std::system(stop.c_str());
    fs::remove_all(cluster_);
    const fs::path log = cluster_.string() + ".start";
    const std::string cmd = "bash " + source_path("scripts/slurm-local.sh") + " start " +
                            cluster_.string() + " >" + log.string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    const std::string out = slurp(log);
    fs::remove(log);
    const std::smatch m = [&] {
      std::smatch match;
      std::regex_search(out, match, std::regex("export SLURM_CONF=(\\S+)"));
      return match;
    }();
    if (status != 0 || m.empty()) {
      start_error_ = "scripts/slurm-local.sh start failed:\n" + out;
      return;
    }
    ::setenv("SLURM_CONF", m[1].str().c_str(), 1);
  }
  static void TearDownTestSuite() {
    const std::string cmd =
        "bash " + source_path("scripts/slurm-local.sh") + " stop " + cluster_.string();
    (void)std::system(cmd.c_str());
    fs::remove_all(cluster_);
  }
  void SetUp() override {
    ASSERT_TRUE(start_error_.empty()) << start_error_;
    SmallCampaignTest::SetUp();
  }

  static inline fs::path cluster_;
  static inline std::string start_error_;
};

TEST_F(CampaignSlurm, AJobArrayGivesTheLocalResultAndACancelledTaskIsSubmittedAgain) {
  const fs::path slurm = dir_ / "slurm", local = dir_ / "local";
  AerieProcess p("campaign " + campaign_ + " --out " + slurm.string() + " --backend slurm", dir_,
                 "campaign");
  ASSERT_TRUE(p.started());
  // A task lost on the cluster (here: cancelled) leaves its run without a
  // record; the campaign submits it again.
  std::string job;  // a copy: a match would point into the text read in the lambda
  ASSERT_TRUE(wait_for(
      [&] {
        const std::string err = p.err();
        std::smatch m;
        if (std::regex_search(err, m, std::regex("job array ([0-9]+) of 4 runs"))) job = m[1].str();
        return !job.empty() || p.ended();
      },
      60.0))
      << p.err();
  ASSERT_FALSE(job.empty()) << p.err();
  const std::string cancel = "scancel " + job + "_3";
  ASSERT_EQ(std::system(cancel.c_str()), 0);
  ASSERT_EQ(p.wait(), 0) << p.err();
  EXPECT_NE(p.err().find("of 1 runs (their tasks failed; submitted again)"), std::string::npos)
      << p.err();
  EXPECT_TRUE(fs::exists(slurm / "slurm" / "batch-0.sh"));
  EXPECT_TRUE(fs::exists(slurm / "slurm" / "batch-1.sh"));

  const auto r = run_aerie("campaign " + campaign_ + " --out " + local.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string flights = slurp(slurm / "flights.csv");
  EXPECT_EQ(csv_rows(flights).size(), 5u);
  EXPECT_EQ(flights, slurp(local / "flights.csv"));
  EXPECT_EQ(slurp(slurm / "campaign.json"), slurp(local / "campaign.json"));
}

TEST_F(CampaignSlurm, AKilledCampaignsArraysAreCancelledBeforeItsRunsAreSubmittedAgain) {
  const fs::path out = dir_ / "killed", local = dir_ / "local";
  {
    AerieProcess p("campaign " + campaign_ + " --out " + out.string() + " --backend slurm", dir_,
                   "first");
    ASSERT_TRUE(
        wait_for([&] { return p.err().find("job array") != std::string::npos || p.ended(); }, 60.0))
        << p.err();
    p.kill(SIGKILL);  // no scancel: its array keeps flying
    p.wait();
  }
  const auto again =
      run_aerie("campaign " + campaign_ + " --out " + out.string() + " --backend slurm");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("cancelling the arrays of an earlier start"), std::string::npos)
      << again.err;
  ASSERT_EQ(run_aerie("campaign " + campaign_ + " --out " + local.string()).exit_code, 0);
  EXPECT_EQ(slurp(out / "flights.csv"), slurp(local / "flights.csv"));
  EXPECT_EQ(slurp(out / "campaign.json"), slurp(local / "campaign.json"));
}

TEST_F(CampaignSlurm, ARefusedSubmissionIsSlurmsOwnSentence) {
  const auto r = run_aerie("campaign " + campaign_ + " --out " + (dir_ / "x").string() +
                           " --backend slurm --partition no-such-partition");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("--backend slurm: sbatch failed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("partition"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace aerie::testing
