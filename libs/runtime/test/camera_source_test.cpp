// The companion's camera from a file (runtime::CaptureCameraSource through
// OpenCV's VideoCapture): an image sequence is read at the camera's rate,
// stamped on the companion's clock less the camera's latency, turned gray;
// a frame of another size than the camera file's ends it with the reason;
// a bad source is one sentence.

#include "aerie/runtime/camera_source.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

namespace fs = std::filesystem;
namespace rt = aerie::runtime;
using aerie::Timestamp;

namespace {

aerie::vision::CameraConfig downward() {
  return aerie::vision::load_camera_file(std::string(AERIE_SOURCE_DIR) +
                                         "/config/cameras/downward.yaml")
      .value();
}

struct Frames {
  fs::path dir = fs::temp_directory_path() / ("aerie_frames_" + std::to_string(::getpid()));
  Frames(int n, int w, int h) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (int i = 0; i < n; ++i) {
      // Blue-green-red (30, 60, 90) plus the frame's number: gray 0.114 B + 0.587 G + 0.299 R.
      cv::Mat m(h, w, CV_8UC3, cv::Scalar(30 + i, 60, 90));
      char name[32];
      std::snprintf(name, sizeof name, "%02d.png", i);
      cv::imwrite((dir / name).string(), m);
    }
  }
  ~Frames() { fs::remove_all(dir); }
};

}  // namespace

TEST(CameraSource, AnImageSequenceIsReadAtTheCamerasRateOnTheCompanionsClock) {
  const auto cam = downward();
  Frames f(3, cam.model.width(), cam.model.height());
  auto src = rt::open_camera_source((f.dir / "%02d.png").string(), cam);
  ASSERT_TRUE(src.ok()) << src.error().message;
  std::vector<aerie::msgs::CameraFrame> got;
  for (double t = 1.0; t < 2.0; t += 0.01) {
    for (auto& fr : (*src)->take(Timestamp::from_seconds(t))) got.push_back(std::move(fr));
  }
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ((*src)->frames(), 3u);
  EXPECT_NE((*src)->last_error().find("no more frames"), std::string::npos);
  for (size_t i = 0; i < got.size(); ++i) {
    const double due_s = 1.0 + static_cast<double>(i) / cam.rate_hz;
    EXPECT_NEAR(got[i].t.seconds(), due_s - cam.latency_s, 0.011) << i;
    EXPECT_EQ(got[i].image.width_px, cam.model.width());
    EXPECT_EQ(got[i].image.height_px, cam.model.height());
    const int gray = static_cast<int>(got[i].image.at(5, 5));
    EXPECT_NEAR(gray, 0.114 * (30.0 + static_cast<double>(i)) + 0.587 * 60 + 0.299 * 90, 1.0);
  }
}

TEST(CameraSource, AFrameOfAnotherSizeIsRefusedAndABadSourceIsOneSentence) {
  const auto cam = downward();
  Frames f(2, cam.model.width() / 2, cam.model.height() / 2);
  auto src = rt::open_camera_source((f.dir / "%02d.png").string(), cam);
  ASSERT_TRUE(src.ok()) << src.error().message;
  EXPECT_TRUE((*src)->take(Timestamp::from_seconds(1.0)).empty());
  EXPECT_NE((*src)->last_error().find("but the camera file says"), std::string::npos)
      << (*src)->last_error();
  EXPECT_TRUE((*src)->take(Timestamp::from_seconds(2.0)).empty()) << "it stays ended";

  auto none = rt::open_camera_source((f.dir / "missing.mp4").string(), cam);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("missing.mp4: no such file or device"), std::string::npos);
  auto scheme = rt::open_camera_source("rtsp://example/cam", cam);
  ASSERT_FALSE(scheme.ok());
  EXPECT_NE(scheme.error().message.find("expected sitl://HOST:PORT, /dev/videoN"),
            std::string::npos);
  auto text = rt::open_camera_source((f.dir / "00.png").string() + ".txt", cam);
  EXPECT_FALSE(text.ok());
}
