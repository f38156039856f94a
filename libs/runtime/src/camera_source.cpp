#include "aerie/runtime/camera_source.hpp"

#include <charconv>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "aerie/mavlink/transport.hpp"

namespace aerie::runtime {

struct CaptureCameraSource::Capture {
  cv::VideoCapture capture;
  cv::Mat bgr, gray;
};

namespace {

// /dev/videoN: the V4L2 device's index N.
std::optional<int> v4l2_index(const std::string& s) {
  constexpr std::string_view kPrefix = "/dev/video";
  if (s.rfind(kPrefix, 0) != 0 || s.size() == kPrefix.size()) return std::nullopt;
  int n = -1;
  const char* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data() + kPrefix.size(), end, n);
  if (ec != std::errc() || p != end || n < 0) return std::nullopt;
  return n;
}

}  // namespace

CaptureCameraSource::CaptureCameraSource(std::string source, const vision::CameraConfig& camera,
                                         std::unique_ptr<Capture> capture)
    : source_(std::move(source)),
      width_px_(camera.model.width()),
      height_px_(camera.model.height()),
      period_(Duration::period_of(camera.rate_hz)),
      latency_(Duration::seconds(camera.latency_s)),
      capture_(std::move(capture)) {}

CaptureCameraSource::~CaptureCameraSource() = default;

Result<std::unique_ptr<CaptureCameraSource>> CaptureCameraSource::open(
    const std::string& source, const vision::CameraConfig& camera) {
  auto c = std::make_unique<Capture>();
  try {
    if (const auto index = v4l2_index(source)) {
      c->capture.open(*index, cv::CAP_V4L2);
    } else {
      // A pattern's first file, or the file itself, must be there.
      const bool pattern = source.find('%') != std::string::npos;
      if (!pattern && !std::filesystem::is_regular_file(source))
        return Error{"--camera " + source + ": no such file or device"};
      c->capture.open(source, cv::CAP_ANY);
    }
  } catch (const cv::Exception& e) {
    return Error{"--camera " + source + ": cannot be opened (" + e.what() + ")"};
  }
  if (!c->capture.isOpened())
    return Error{"--camera " + source +
                 ": cannot be opened as a V4L2 device, a video file or an image sequence"};
  return std::unique_ptr<CaptureCameraSource>(
      new CaptureCameraSource(source, camera, std::move(c)));
}

std::vector<msgs::CameraFrame> CaptureCameraSource::take(Timestamp now) {
  if (ended_) return {};
  if (!next_) next_ = now;
  if (now < *next_) return {};
  *next_ = std::max(*next_ + period_, now);  // a slow reader skips, never bursts
  Capture& c = *capture_;
  try {
    if (!c.capture.read(c.bgr) || c.bgr.empty()) {
      ended_ = true;
      error_ = source_ + ": no more frames";
      return {};
    }
    if (c.bgr.cols != width_px_ || c.bgr.rows != height_px_) {
      ended_ = true;
      error_ = source_ + ": a frame of " + std::to_string(c.bgr.cols) + "x" +
               std::to_string(c.bgr.rows) + " px, but the camera file says " +
               std::to_string(width_px_) + "x" + std::to_string(height_px_);
      return {};
    }
    if (c.bgr.channels() == 1) {
      c.gray = c.bgr;
    } else {
      cv::cvtColor(c.bgr, c.gray, c.bgr.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
    }
    if (c.gray.depth() != CV_8U) c.gray.convertTo(c.gray, CV_8U);
  } catch (const cv::Exception& e) {
    ended_ = true;
    error_ = source_ + ": " + e.what();
    return {};
  }
  msgs::CameraFrame f;
  f.t = now - latency_;
  f.image.width_px = c.gray.cols;
  f.image.height_px = c.gray.rows;
  f.image.pixels.resize(static_cast<size_t>(c.gray.cols) * static_cast<size_t>(c.gray.rows));
  for (int v = 0; v < c.gray.rows; ++v)
    std::copy_n(c.gray.ptr<uint8_t>(v), c.gray.cols,
                f.image.pixels.begin() + static_cast<ptrdiff_t>(v) * c.gray.cols);
  ++frames_;
  return {std::move(f)};
}

Result<std::unique_ptr<CameraSource>> open_camera_source(const std::string& text,
                                                         const vision::CameraConfig& camera) {
  constexpr std::string_view kSitl = "sitl://";
  if (text.rfind(kSitl, 0) == 0) {
    auto a = mavlink::parse_link_address("udp://" + text.substr(kSitl.size()));
    if (!a) return Error{"--camera " + text + ": expected sitl://HOST:PORT"};
    return std::unique_ptr<CameraSource>(std::make_unique<SitlCameraSource>(a->host, a->port));
  }
  if (text.find("://") != std::string::npos)
    return Error{"--camera " + text +
                 ": expected sitl://HOST:PORT, /dev/videoN, a video file or an image sequence"};
  auto c = CaptureCameraSource::open(text, camera);
  if (!c) return c.error();
  return std::unique_ptr<CameraSource>(std::move(c).value());
}

}  // namespace aerie::runtime
