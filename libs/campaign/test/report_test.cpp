#include "aerie/campaign/report.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace aerie::campaign {
namespace {

namespace fs = std::filesystem;

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("aerie_report_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
  }
  fs::path dir_;
};

TEST_F(ReportTest, ABundleStudysCsvFilesAreItsData) {
  write("flight.csv",
        "height_m,detected_fraction,height_std_m,lateral_std_m,yaw_std_deg\n"
        "1.000,1.0000,0.000937,0.000949,0.02166\n15.000,0.0000,0.000000,0.000000,0.00000\n");
  write("notes.csv", "a,b\n1,2\n");  // not a study's: left out
  const auto d = report_data(dir_);
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_EQ((*d)["kind"], "bundle_study");
  ASSERT_EQ((*d)["study"].size(), 1u);
  const auto& s = (*d)["study"][0];
  EXPECT_EQ(s["name"], "flight");
  EXPECT_EQ(s["height_m"][1], 15.0);
  EXPECT_EQ(s["detected_fraction"][1], 0.0);
  EXPECT_TRUE(s["lateral_std_m"][1].is_null()) << "no spread where nothing was seen";
  write("flight.csv",
        "height_m,detected_fraction,height_std_m,lateral_std_m,yaw_std_deg\n1.0,x,0,0,0\n");
  const auto bad = report_data(dir_);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("flight.csv: row 2 is not numbers"), std::string::npos);
}

TEST_F(ReportTest, ADirectoryOfNothingIsOneSentence) {
  auto d = report_data(dir_);
  ASSERT_FALSE(d);
  EXPECT_NE(d.error().message.find("neither a campaign's directory"), std::string::npos);
  EXPECT_FALSE(report_data(dir_ / "missing"));
  write("summary.json", "{\"sim_s\": 1}");  // a run's, cut short: no flights.csv
  d = report_data(dir_);
  ASSERT_FALSE(d);
  EXPECT_NE(d.error().message.find("flights.csv"), std::string::npos) << d.error().message;
}

TEST_F(ReportTest, ThePageInlinesEverythingAndTheDataCannotEndItsScript) {
  write("report.js", "// script\n");
  write("report.css", "/* style */\n");
  write("chart.js", "/* chart */\n");
  ReportAssets assets{dir_, dir_ / "chart.js"};
  const nlohmann::json data = {{"title", "a <b> & c"}, {"note", "</script><script>alert(1)"}};
  const auto html = report_html(data, assets);
  ASSERT_TRUE(html) << html.error().message;
  EXPECT_NE(html->find("<title>a &lt;b&gt; &amp; c</title>"), std::string::npos);
  EXPECT_NE(html->find("<\\/script><script>alert(1)"), std::string::npos);
  EXPECT_EQ(html->find("</script><script>alert"), std::string::npos);
  EXPECT_NE(html->find("/* chart */"), std::string::npos);
  EXPECT_EQ(html->find("http"), std::string::npos) << "no network reference";
  assets.chart_js = dir_ / "no-chart.js";
  const auto missing = report_html(data, assets);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("libjs-chart.js"), std::string::npos);
}

}  // namespace
}  // namespace aerie::campaign
