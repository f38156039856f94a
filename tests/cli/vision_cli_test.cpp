#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_aerie.hpp"

using aerie::testing::run_aerie;
using aerie::testing::slurp;
using aerie::testing::source_path;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("aerie_vision_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

const std::string kCam = " --camera " + source_path("config/cameras/downward.yaml");
const std::string kBundle = " --bundle " + source_path("config/bundles/flight.yaml");

TEST(VisionCli, PadRenderWritesTrueScaleSvgAndPng) {
  const fs::path d = temp_dir();
  auto r = run_aerie("pad render " + source_path("config/bundles/flight.yaml") + " --out " +
                     (d / "pad.svg").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::stringstream svg;
  svg << std::ifstream(d / "pad.svg").rdbuf();
  EXPECT_NE(svg.str().find("mm\" height=\""), std::string::npos);  // millimetre page
  // The 48 cm tag: 8 cells of 60 mm across its black square.
  EXPECT_NE(svg.str().find("width=\"60\" height=\"60\""), std::string::npos);
  r = run_aerie("pad render " + source_path("config/bundles/flight.yaml") + " --dpi 50 --out " +
                (d / "pad.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(fs::file_size(d / "pad.png"), 1000u);
  r = run_aerie("pad render " + source_path("config/bundles/flight.yaml") + " --out " +
                (d / "pad.pdf").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("expected an output file ending in .svg or .png"), std::string::npos);
}

TEST(VisionCli, RenderThenDetectRecoversThePose) {
  const fs::path d = temp_dir();
  const fs::path frame = d / "frame.png";
  auto r = run_aerie("camera render" + kCam + kBundle + " --pose 0.8 0 3 180 0 0 --out " +
                     frame.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ofstream(d / "junk.png") << "not an image";
  // A PNG whose header claims 60000 x 60000 pixels (3.6 GB decoded).
  {
    std::string png = slurp(frame);
    for (const int at : {16, 20}) {
      png[at] = 0, png[at + 1] = 0, png[at + 2] = static_cast<char>(0xea),
      png[at + 3] = static_cast<char>(0x60);
    }
    std::ofstream(d / "bomb.png", std::ios::binary) << png;
  }
  {
    const std::string png = slurp(frame);  // cut off half-way through its image data
    std::ofstream(d / "cut.png", std::ios::binary) << png.substr(0, png.size() / 2);
  }
  fs::copy_file(frame, d / "last.png", fs::copy_options::overwrite_existing);
  r = run_aerie("detect" + kCam + kBundle + " --json " + frame.string() + " " +
                (d / "junk.png").string() + " " + (d / "bomb.png").string() + " " +
                (d / "cut.png").string() + " " + (d / "last.png").string());
  EXPECT_EQ(r.exit_code, 1);  // three files were bad...
  EXPECT_NE(r.err.find("junk.png: not a PNG or JPEG image"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bomb.png: image is 60000x60000, the camera's resolution is 752x480"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("cut.png: the image data cannot be decoded"), std::string::npos) << r.err;
  // ...each in one line of ours, then the batch's own line, and nothing from
  // the decoding libraries.
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 4) << r.err;
  EXPECT_NE(r.err.find("some images could not be processed"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("libpng"), std::string::npos) << r.err;
  std::istringstream lines(r.out);  // ...the good ones, before and after, were processed
  std::string line, last;
  ASSERT_TRUE(std::getline(lines, line));
  ASSERT_TRUE(std::getline(lines, last));
  EXPECT_NE(last.find("last.png"), std::string::npos) << last;
  const auto j = nlohmann::json::parse(line);
  EXPECT_TRUE(j["detected"].get<bool>());
  EXPECT_EQ(j["ids"].size(), 4u);
  // Camera 3 m above (0.8, 0): the pad origin is 0.8 m along camera -x... and 3 m ahead.
  EXPECT_NEAR(j["p_CP"][2].get<double>(), 3.0, 0.03);
  EXPECT_EQ(j["covariance"].size(), 36u);
  EXPECT_LT(j["reprojection_rms_px"].get<double>(), 1.0);
}

TEST(VisionCli, BadCameraOrPoseFailsWithOneSentence) {
  auto r = run_aerie("camera render --camera /nonexistent/c.yaml" + kBundle +
                     " --pose 0 0 3 180 0 0 --out /tmp/x.png");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent/c.yaml: cannot open the file"), std::string::npos);
  r = run_aerie("camera render" + kCam + kBundle + " --pose 0 0 -3 180 0 0 --out /tmp/x.png");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("the camera must be above the pad"), std::string::npos) << r.err;
  // NaN had rendered an image.
  const fs::path out =
      fs::temp_directory_path() / ("aerie_nan_pose_" + std::to_string(::getpid()) + ".png");
  r = run_aerie("camera render" + kCam + kBundle + " --pose nan 0 4 180 0 0 --out " + out.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--pose: number 1 must be finite and within"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(VisionCli, OutputsThatWouldMisleadOrExhaustMemoryAreRefusedAtOnce) {
  const fs::path d = temp_dir();
  // 1200 dpi is allowed, but the flight bundle would be 3 gigapixels.
  auto r = run_aerie("pad render " + source_path("config/bundles/flight.yaml") +
                     " --dpi 1200 --out " + (d / "big.png").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--dpi 1200: at 1200 dpi the pad would be"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("use at most"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "big.png"));
  r = run_aerie("camera render" + kCam + kBundle + " --pose 0 0 3 180 0 0 --out " +
                (d / "x.jpg").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("x.jpg: expected an output file ending in .png"), std::string::npos)
      << r.err;
  // 1.4e10 heights would never finish.
  r = run_aerie("bundle study " + source_path("config/bundles/flight.yaml") +
                " --heights 1:1e-9:15 --out " + (d / "study").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("at most 1000 heights"), std::string::npos) << r.err;
  r = run_aerie("detect" + kCam + " --camera-id cam3" + kBundle + " " + (d / "x.png").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("camera 'cam3' is not in this camchain (it has cam0)"), std::string::npos)
      << r.err;
}

}  // namespace
