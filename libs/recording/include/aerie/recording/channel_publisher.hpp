#pragma once
/// What a run's moments become on the recording's channels: which messages a
/// tick, a frame or an event gives, formatted as JSON and handed to `emit`.
/// The recorder (a file) and the live view (a WebSocket) both publish
/// through one of these, so that a channel carries the same messages in both.

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aerie/recording/channels.hpp"
#include "aerie/runtime/run_observer.hpp"

namespace aerie::recording {

/// True when `period_s` has passed since `last` (or nothing was kept yet):
/// the rate limit of the ground ticks, the static frames and the images.
[[nodiscard]] inline bool due(const std::optional<Timestamp>& last, Timestamp t, double period_s) {
  return !last || (t - *last).seconds() >= period_s;
}

/// Whether a camera frame's image is kept: every frame while landing, else
/// at most `rate_hz` (0: none); `last` is moved on when it is.
[[nodiscard]] inline bool keep_image(bool landing, Timestamp t, double rate_hz,
                                     std::optional<Timestamp>& last) {
  const bool keep = landing || (rate_hz > 0.0 && due(last, t, 1.0 / rate_hz));
  if (keep) last = t;
  return keep;
}

class ChannelPublisher {
 public:
  using Emit = std::function<void(Channel, Timestamp, const std::string& json)>;
  /// `wanted`: whether a channel's message is to be made at all (a live
  /// view's channels nobody subscribed to are not); none: every channel.
  ChannelPublisher(Emit emit, int jpeg_quality, std::function<bool(Channel)> wanted = {});

  void setup(const runtime::RunSetup& s);
  void tick(const runtime::RunTick& k);
  /// A frame; `image` null: the tags only.
  void frame(Timestamp t, const msgs::GrayImage* image, const std::vector<runtime::FrameTag>& tags);
  void event(const autonomy::EventRecord& e);

  /// Why an image could not be encoded, if one could not (nothing more is
  /// published then).
  [[nodiscard]] const std::optional<std::string>& error() const { return error_; }

 private:
  void publish(Channel c, Timestamp t, const std::string& json) {
    if (!error_) emit_(c, t, json);
  }
  [[nodiscard]] bool wants(Channel c) const { return !wanted_ || wanted_(c); }

  Emit emit_;
  int jpeg_quality_;
  std::function<bool(Channel)> wanted_;
  std::optional<runtime::RunSetup> setup_;
  std::string_view last_state_;
  std::optional<Timestamp> last_static_tf_, last_scene_;
  int last_pad_measurements_ = -1;
  std::optional<std::string> error_;
};

}  // namespace aerie::recording
