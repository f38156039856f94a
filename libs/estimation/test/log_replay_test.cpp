#include "aerie/estimation/log_replay.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace e = aerie::estimation;
namespace fs = std::filesystem;

namespace {

TEST(LogReplay, MalformedAndTruncatedLogsNameFileAndLine) {
  const fs::path d = fs::temp_directory_path() / "aerie_bad_log";
  fs::create_directories(d);
  std::ofstream(d / "IMU.txt") << "0 0 0 0 0 0 0 -9.8\n25 25 0 0 0 0 0\n";
  std::ofstream(d / "GPS.txt") << "0 3 0 0 0 0 39.8 -105.2 1800 1800 0 0 0 0\n";
  std::ofstream(d / "MAG.txt") << "0 0 300 -90 300 0 0 0\n";
  auto r = e::read_inertialnav_log(d.string());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            (d / "IMU.txt").string() + ":2: expected at least 8 columns, got 7 (truncated row?)");
  std::ofstream(d / "IMU.txt") << "0 0 0 0 0 0 0 -9.8\n25 25 0 x 0 0 0 -9.8\n";
  r = e::read_inertialnav_log(d.string());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, (d / "IMU.txt").string() + ":2: 'x' is not a number");
  r = e::read_inertialnav_log((d / "nothing").string());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("not a directory"), std::string::npos);
}

}  // namespace
