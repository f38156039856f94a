#pragma once
/// The `sitl://HOST:PORT` camera channel: how `aerie sim --autopilot` hands
/// its rendered navigation-camera frames to a companion computer
/// (`aerie vehicle --camera sitl://HOST:PORT`), over TCP on the same port
/// number as the autopilot's UDP link (docs/companion.md, "The sitl://
/// camera channel"). A real vehicle's camera is a V4L2 device instead.
///
/// The stream is a sequence of frames, each a 24-byte header and then the
/// pixels, all integers little-endian:
///   offset 0   4 bytes  magic "AEF1"
///          4   u16      width [px], 1..kMaxSide
///          6   u16      height [px], 1..kMaxSide
///          8   i64      t_ns: the middle of the exposure, on the
///                       autopilot's clock (the ns of its time_boot_ms)
///         16   f32      exposure [s]
///         20   f32      analog gain
///         24   width * height bytes: 8-bit gray, row-major, no padding
/// A reader that meets anything else (another magic, a side out of range,
/// a time going backwards) drops the connection and counts it: the stream
/// is hostile until checked.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aerie/core/result.hpp"
#include "aerie/msgs/camera_frame.hpp"

namespace aerie::autopilot {

inline constexpr int kCameraFrameHeaderBytes = 24;
inline constexpr int kCameraMaxSide_px = 4096;

/// The bytes of one frame on the channel (its image must be within the
/// side limit and hold width * height pixels).
[[nodiscard]] std::vector<uint8_t> encode_camera_frame(const msgs::CameraFrame& f);

/// Reads frames from a byte stream, however it is cut.
class CameraFrameParser {
 public:
  /// Appends the bytes; completed frames are appended to `out`. False: the
  /// stream is malformed (`error()` says how); it must be dropped.
  bool push(const uint8_t* data, size_t n, std::vector<msgs::CameraFrame>& out);
  [[nodiscard]] const std::string& error() const { return error_; }

 private:
  std::vector<uint8_t> buffer_;
  std::optional<int64_t> last_t_ns_;
  std::string error_;
};

struct CameraChannelStats {
  uint64_t frames = 0;          ///< sent, or read
  uint64_t frames_dropped = 0;  ///< not sent: the reader had not taken the previous one
  uint64_t connections = 0;
  uint64_t malformed = 0;  ///< connections dropped for a malformed stream (reader)
};

/// The simulator's side: listens on HOST:PORT (TCP) and sends each frame
/// to the one reader connected (a newer connection replaces it). It never
/// blocks the simulation: a frame that finds the previous one still unsent
/// is dropped, as a camera's driver drops frames nobody reads.
class CameraChannelServer {
 public:
  [[nodiscard]] static Result<std::unique_ptr<CameraChannelServer>> listen(const std::string& host,
                                                                           uint16_t port);
  ~CameraChannelServer();
  CameraChannelServer(const CameraChannelServer&) = delete;
  CameraChannelServer& operator=(const CameraChannelServer&) = delete;

  /// Accepts a waiting reader and sends what is pending.
  void service();
  void send(const msgs::CameraFrame& f);
  [[nodiscard]] bool connected() const { return client_ >= 0; }
  [[nodiscard]] const CameraChannelStats& stats() const { return stats_; }
  /// The port it listens on (the system's choice when asked for 0).
  [[nodiscard]] uint16_t port() const;

 private:
  explicit CameraChannelServer(int fd) : listen_fd_(fd) {}
  void close_client();
  int listen_fd_ = -1, client_ = -1;
  std::vector<uint8_t> pending_;
  size_t sent_ = 0;
  CameraChannelStats stats_;
};

/// The companion's side: connects to HOST:PORT and reads frames; a lost or
/// malformed connection is reconnected on the next call.
class CameraChannelReader {
 public:
  CameraChannelReader(std::string host, uint16_t port);
  ~CameraChannelReader();
  CameraChannelReader(const CameraChannelReader&) = delete;
  CameraChannelReader& operator=(const CameraChannelReader&) = delete;

  /// The frames that have arrived, waiting at most `timeout_ms` for some.
  [[nodiscard]] std::vector<msgs::CameraFrame> take(int timeout_ms = 0);
  [[nodiscard]] bool connected() const { return fd_ >= 0; }
  [[nodiscard]] const CameraChannelStats& stats() const { return stats_; }
  /// Why the last connection was dropped ("" if none was).
  [[nodiscard]] const std::string& last_error() const { return last_error_; }

 private:
  void connect_once();
  void drop(std::string why);
  std::string host_;
  uint16_t port_;
  int fd_ = -1;
  CameraFrameParser parser_;
  CameraChannelStats stats_;
  std::string last_error_;
};

}  // namespace aerie::autopilot
