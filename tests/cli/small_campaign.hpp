#pragma once
// The campaign the campaign tests fly: two winds, two seeds, one landing
// each -- four runs of a few seconds -- in a directory of the test's own.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_aerie.hpp"

namespace aerie::testing {

class SmallCampaignTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("aerie_campaign_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    campaign_ = (dir_ / "small.yaml").string();
    std::ofstream(campaign_) << "name: small\nscenario: "
                             << source_path("config/scenarios/landings-30kmh.yaml")
                             << "\nseeds: 1:2\nflights: 1\nduration: 2h\n"
                                "sweep: {wind.mean_kmh: [0, 20]}\n";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path dir_;
  std::string campaign_;
};

}  // namespace aerie::testing
