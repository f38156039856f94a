#include "aerie/campaign/campaign_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "aerie/campaign/plan.hpp"

namespace aerie::campaign {
namespace {

namespace fs = std::filesystem;

class CampaignFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("aerie_campaign_file_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "campaigns");
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text) {
    const fs::path p = dir_ / "campaigns" / "study.yaml";
    std::ofstream(p) << text;
    return p.string();
  }
  fs::path dir_;
};

TEST_F(CampaignFileTest, TheSweepIsCrossedAndEachSeedRunsInEveryCell) {
  const auto c = load_campaign(
      write("scenario: ../scenarios/s.yaml\nseeds: 3:4\nflights: 2\nduration: 6h\n"
            "set: {camera.illumination: 0.8}\n"
            "sweep:\n  wind.mean_kmh: [0, 15, 30]\n  bundle: [../b/a.yaml, /abs/b.yaml]\n"));
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->name, "study");
  EXPECT_EQ(c->scenario_path, (dir_ / "scenarios" / "s.yaml").string());
  EXPECT_EQ(c->cell_count(), 6u);
  const Plan p = make_plan(*c);
  ASSERT_EQ(p.cells.size(), 6u);
  ASSERT_EQ(p.runs.size(), 12u);
  // Seed after seed; the first axis varies slowest.
  EXPECT_EQ(p.runs[0].id, "c0-s3");
  EXPECT_EQ(p.runs[5].id, "c5-s3");
  EXPECT_EQ(p.runs[6].id, "c0-s4");
  EXPECT_EQ(p.cells[1].values[0].value, "0");
  EXPECT_EQ(p.cells[1].values[1].value, "/abs/b.yaml");
  EXPECT_EQ(p.cells[2].values[0].value, "15");
  // A file key's relative path is the campaign folder's; as written in the table.
  EXPECT_EQ(p.cells[0].values[1].value, "../b/a.yaml");
  EXPECT_EQ(p.cells[0].values[1].argument, (dir_ / "b" / "a.yaml").string());
  const std::vector<std::string> want{"sim",        c->scenario_path,
                                      "--seed",     "4",
                                      "--set",      "camera.illumination=0.8",
                                      "--set",      "wind.mean_kmh=30",
                                      "--set",      "bundle=/abs/b.yaml",
                                      "--flights",  "2",
                                      "--duration", "6h",
                                      "--json"};
  EXPECT_EQ(p.runs[11].sim_args, want);
}

TEST_F(CampaignFileTest, BadFilesAreOneSentenceNamingTheLineAndKey) {
  const auto expect_error = [&](const std::string& text, const std::string& part) {
    const auto c = load_campaign(write(text));
    ASSERT_FALSE(c) << text;
    EXPECT_NE(c.error().message.find(part), std::string::npos) << c.error().message;
  };
  expect_error("scenario: s.yaml\nseeds: 1:2\nwind: 3\n", "study.yaml:3: wind: unknown key");
  expect_error("scenario: s.yaml\nseeds: 5:2\n", ":2: seeds: expected seeds A:B with A <= B");
  expect_error("scenario: s.yaml\nseeds: x\n", "seeds: expected seeds A:B");
  expect_error("scenario: s.yaml\nseeds: 1:2\nsweep: {wind.mean_kmh: []}\n",
               "sweep.wind.mean_kmh: expected at least 1 values, got 0");
  expect_error("scenario: s.yaml\nseeds: 1:2\nsweep: {wind.mean_kmh: [[1]]}\n",
               "sweep.wind.mean_kmh[0]: expected a number, a text or true/false");
  expect_error("scenario: s.yaml\nseeds: 1:2\nduration: 3 weeks\n", ":3: duration:");
  expect_error("scenario: s.yaml\nseeds: 1:2\nflights: 0\n", "flights: expected an integer");
  expect_error("seeds: 1:2\n", "missing required key 'scenario'");
  expect_error("scenario: s.yaml\nseeds: 0:200000\n", "expected at most 100000 runs");
  expect_error("scenario: s.yaml\nseeds: 0:18446744073709551615\n",
               "expected at most 100000 runs");
  std::string many = "scenario: s.yaml\nseeds: 1:1\nsweep:\n";
  for (int k = 0; k < 5; ++k) {
    many += "  k" + std::to_string(k) + ": [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n";
  }
  expect_error(many, "sweep: expected at most 10000 cells");
}

TEST_F(CampaignFileTest, TheCommandLineMakesASmallVersion) {
  auto c = load_campaign(
      write("scenario: s.yaml\nseeds: 1:200\nflights: 5\nsweep: {wind.mean_kmh: [0, 30], "
            "navigation: [truth, ekf]}\n"));
  ASSERT_TRUE(c) << c.error().message;
  CampaignOverrides o;
  o.seeds = "7:8";
  o.flights = 1;
  o.duration = "2h";
  o.set = {"wind.mean_kmh=45", "imu.noise_scale=2"};
  const auto small = apply_overrides(*c, o);
  ASSERT_TRUE(small) << small.error().message;
  EXPECT_EQ(small->seeds, (SeedRange{7, 8}));
  EXPECT_EQ(small->flights, 1);
  EXPECT_EQ(small->duration, "2h");
  // The swept key is fixed at the value given: one axis is left.
  ASSERT_EQ(small->sweep.size(), 1u);
  EXPECT_EQ(small->sweep[0].key, "navigation");
  EXPECT_EQ(make_plan(*small).runs.size(), 4u);
  o = {};
  o.seeds = "9:1";
  EXPECT_FALSE(apply_overrides(*c, o));
  o = {};
  o.flights = 0;
  EXPECT_FALSE(apply_overrides(*c, o));
  o = {};
  o.set = {"novalue"};
  EXPECT_FALSE(apply_overrides(*c, o));
}

TEST_F(CampaignFileTest, ABadSweepValueIsFoundBeforeAnyRun) {
  const fs::path config = fs::path(AERIE_SOURCE_DIR) / "config";
  const auto c =
      load_campaign(write("scenario: " + (config / "scenarios" / "landings-30kmh.yaml").string() +
                          "\nseeds: 1:2\nflights: 1\nsweep: {wind.mean_kmh: [15, -4]}\n"));
  ASSERT_TRUE(c) << c.error().message;
  const auto st = check_cells(*c, make_plan(*c));
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("study.yaml: sweep cell wind.mean_kmh=-4: "), std::string::npos)
      << st.error().message;
  const auto good =
      load_campaign(write("scenario: " + (config / "scenarios" / "landings-30kmh.yaml").string() +
                          "\nseeds: 1:2\nsweep: {wind.mean_kmh: [15, 30]}\n"));
  ASSERT_TRUE(good);
  EXPECT_TRUE(check_cells(*good, make_plan(*good)).ok());
}

}  // namespace
}  // namespace aerie::campaign
