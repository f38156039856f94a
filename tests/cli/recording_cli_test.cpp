// `--record`, `--live` and `aerie log export` end to end: the files, their
// determinism, and refused input.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "run_aerie.hpp"

namespace aerie::testing {
namespace {

namespace fs = std::filesystem;

class RecordingCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("aerie_recording_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string config(const std::string& f) {
    return std::string(AERIE_SOURCE_DIR) + "/config/" + f;
  }
  fs::path dir_;
};

TEST_F(RecordingCli, TheSameRunAndSeedGiveTheSameFileByteForByte) {
  const fs::path a = dir_ / "a.mcap", b = dir_ / "b.mcap";
  const std::string run =
      "sim " + config("scenarios/four-flights.yaml") + " --duration 6m --seed 5";
  const auto ra = run_aerie(run + " --record " + a.string());
  ASSERT_EQ(ra.exit_code, 0) << ra.err;
  EXPECT_NE(ra.out.find("recorded to " + a.string()), std::string::npos) << ra.out;
  const auto rb = run_aerie(run + " --record " + b.string());
  ASSERT_EQ(rb.exit_code, 0) << rb.err;
  const std::string bytes = slurp(a);
  EXPECT_GT(bytes.size(), 100000u);
  EXPECT_EQ(bytes, slurp(b));
  // Refused again without --force, and the file is kept as it was.
  const auto again = run_aerie(run + " --record " + a.string());
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.err.find(a.string() + ": exists already (give --force to replace it)"),
            std::string::npos)
      << again.err;
  EXPECT_EQ(slurp(a), bytes);
}

TEST_F(RecordingCli, AFlightIsRecordedAndExportedAsCsv) {
  const fs::path file = dir_ / "fly.mcap", csv = dir_ / "csv";
  const auto r =
      run_aerie("fly " + config("missions/survey-2min.yaml") + " --record " + file.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto e = run_aerie("log export " + file.string() + " --csv " + csv.string());
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const std::string poses = slurp(csv / "truth_pose.csv");
  EXPECT_EQ(poses.rfind("log_time_s,timestamp.sec,timestamp.nsec,frame_id,pose.position.x", 0), 0u);
  EXPECT_GT(std::count(poses.begin(), poses.end(), '\n'), 1000);
  const std::string states = slurp(csv / "autonomy_state.csv");
  EXPECT_NE(states.find("mission"), std::string::npos) << states;  // the pilot's phases
  EXPECT_TRUE(fs::exists(csv / "setpoint.csv"));
  EXPECT_FALSE(fs::exists(csv / "camera_image"));  // aerie fly lands on GPS: no camera
}

TEST_F(RecordingCli, BadInputIsOneSentenceAndExit1) {
  const fs::path junk = dir_ / "junk.mcap";
  std::ofstream(junk) << "not a recording";
  const auto e = run_aerie("log export " + junk.string() + " --csv " + (dir_ / "out").string());
  EXPECT_EQ(e.exit_code, 1);
  EXPECT_NE(e.err.find("junk.mcap: not an MCAP file"), std::string::npos) << e.err;
  const auto no_file = run_aerie("sim --duration 1m --record-no-images");
  EXPECT_EQ(no_file.exit_code, 1);
  EXPECT_NE(no_file.err.find("--record-no-images: give the file with --record"), std::string::npos);
  const auto dir = run_aerie("sim --duration 1m --record " + dir_.string());
  EXPECT_EQ(dir.exit_code, 1);
  EXPECT_NE(dir.err.find("is a directory"), std::string::npos) << dir.err;
  const auto rate = run_aerie("sim --duration 1m --record " + (dir_ / "r.mcap").string() +
                              " --record-image-hz 1e9");
  EXPECT_EQ(rate.exit_code, 1);
  EXPECT_NE(rate.err.find("--record-image-hz"), std::string::npos) << rate.err;
  const auto host = run_aerie("sim --duration 1m --live --live-host not-an-address");
  EXPECT_EQ(host.exit_code, 1);
  EXPECT_NE(host.err.find("expected an IP address, got 'not-an-address'"), std::string::npos)
      << host.err;
  const auto ap =
      run_aerie("sim --autopilot udp://127.0.0.1:0 --record " + (dir_ / "x.mcap").string());
  EXPECT_EQ(ap.exit_code, 1);
  EXPECT_NE(ap.err.find("give no --record or --live"), std::string::npos) << ap.err;
}

}  // namespace
}  // namespace aerie::testing
