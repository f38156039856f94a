#pragma once
/// Where a companion computer's navigation camera comes from (`aerie vehicle
/// --camera`, docs/companion.md):
///   sitl://HOST:PORT  the simulator's camera channel (autopilot/sitl_camera.hpp),
///                     frames stamped by the simulator on the autopilot's clock;
///   /dev/videoN       a V4L2 device, through OpenCV's VideoCapture;
///   FILE              a video file, or an image sequence (a printf pattern such
///                     as frames/%04d.png), through VideoCapture.
/// A device, file or sequence is read at the camera file's `rate_hz`, each
/// frame stamped with the companion's clock at its arrival less the camera's
/// `latency_s`, converted to 8-bit gray and checked against the camera
/// file's resolution (another size is refused, not scaled).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aerie/autopilot/sitl_camera.hpp"
#include "aerie/core/result.hpp"
#include "aerie/msgs/camera_frame.hpp"
#include "aerie/vision/camera_file.hpp"

namespace aerie::runtime {

class CameraSource {
 public:
  virtual ~CameraSource() = default;
  /// The frames that have come by `now` (the companion's clock), oldest first.
  [[nodiscard]] virtual std::vector<msgs::CameraFrame> take(Timestamp now) = 0;
  /// Frames delivered so far.
  [[nodiscard]] virtual uint64_t frames() const = 0;
  /// Why the source gave up or dropped a frame, if it did ("" if not).
  [[nodiscard]] virtual const std::string& last_error() const = 0;
  /// True once it will deliver no more (a file at its end, a refused frame).
  [[nodiscard]] virtual bool ended() const = 0;
};

/// The sitl:// channel.
class SitlCameraSource final : public CameraSource {
 public:
  SitlCameraSource(std::string host, uint16_t port) : reader_(std::move(host), port) {}
  [[nodiscard]] std::vector<msgs::CameraFrame> take(Timestamp) override { return reader_.take(0); }
  [[nodiscard]] uint64_t frames() const override { return reader_.stats().frames; }
  [[nodiscard]] const std::string& last_error() const override { return reader_.last_error(); }
  [[nodiscard]] bool ended() const override { return false; }  // it reconnects

 private:
  autopilot::CameraChannelReader reader_;
};

/// A V4L2 device, a video file or an image sequence.
class CaptureCameraSource final : public CameraSource {
 public:
  /// Opens `source`; an error names it.
  [[nodiscard]] static Result<std::unique_ptr<CaptureCameraSource>> open(
      const std::string& source, const vision::CameraConfig& camera);
  ~CaptureCameraSource() override;
  [[nodiscard]] std::vector<msgs::CameraFrame> take(Timestamp now) override;
  [[nodiscard]] uint64_t frames() const override { return frames_; }
  [[nodiscard]] const std::string& last_error() const override { return error_; }
  [[nodiscard]] bool ended() const override { return ended_; }

 private:
  struct Capture;
  CaptureCameraSource(std::string source, const vision::CameraConfig& camera,
                      std::unique_ptr<Capture> capture);
  std::string source_;
  int width_px_, height_px_;
  Duration period_, latency_;
  std::unique_ptr<Capture> capture_;
  std::optional<Timestamp> next_;
  uint64_t frames_ = 0;
  bool ended_ = false;
  std::string error_;
};

/// The source for `--camera`'s text (sitl://HOST:PORT, /dev/videoN, or a
/// file or pattern); an error is one sentence naming it.
[[nodiscard]] Result<std::unique_ptr<CameraSource>> open_camera_source(
    const std::string& text, const vision::CameraConfig& camera);

}  // namespace aerie::runtime
