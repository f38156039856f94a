#pragma once
/// `aerie sim --live` (docs/recording.md, "Live"): the run paced against the
/// wall clock and served over the Foxglove WebSocket protocol
/// (github.com/foxglove/ws-protocol, docs/spec.md, protocol v1), on the same
/// channels as a recording, for Foxglove or Lichtblick to connect to.
///
/// The server (websocketpp on standalone Asio, from Debian) runs on a thread
/// of its own and listens on loopback unless told otherwise. It accepts the
/// subprotocols `foxglove.websocket.v1` and `foxglove.sdk.v1`, sends the
/// server's info and the channels on connection, and the messages of the
/// channels a client subscribed to. The run's clock goes out as the
/// protocol's Time message, so the client's timeline is simulated time.
/// Client input is hostile: at most 64 kB a message, anything but a
/// well-formed subscribe or unsubscribe is answered with a status message
/// and otherwise ignored. A client that reads too slowly misses messages
/// rather than slowing the run.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "aerie/core/result.hpp"
#include "aerie/recording/channel_publisher.hpp"
#include "aerie/runtime/run_observer.hpp"

namespace aerie::recording {

struct LiveOptions {
  std::string host = "127.0.0.1";
  uint16_t port = 8765;  ///< 0: any free port (LiveView::port says which)
  /// Simulated seconds per wall second (0: as fast as it goes).
  double realtime = 1.0;
  double image_rate_hz = 1.0;  ///< camera frames outside the landings
  int jpeg_quality = 75;
};

/// The subprotocols a client may offer, in order of preference.
inline constexpr const char* kLiveSubprotocols[] = {"foxglove.websocket.v1", "foxglove.sdk.v1"};

class LiveView final : public runtime::RunObserver {
 public:
  /// Listens on host:port; an address that cannot be bound is an error.
  [[nodiscard]] static Result<std::unique_ptr<LiveView>> start(const LiveOptions& options);
  ~LiveView() override;
  LiveView(const LiveView&) = delete;
  LiveView& operator=(const LiveView&) = delete;

  [[nodiscard]] uint16_t port() const;
  /// Clients connected now.
  [[nodiscard]] int clients() const;
  /// Messages not sent to a client that was too far behind.
  [[nodiscard]] uint64_t dropped() const;

  void setup(const runtime::RunSetup& s) override;
  /// Waits until the wall clock has caught up with `t`, then publishes.
  void tick(const runtime::RunTick& t) override;
  void frame(const runtime::RunFrame& f) override;
  void event(const autonomy::EventRecord& e) override;

  class Server;  // the WebSocket side (live_view.cpp)

 private:
  LiveView(std::unique_ptr<Server> server, const LiveOptions& options);
  void pace(Timestamp t);

  std::unique_ptr<Server> server_;
  LiveOptions o_;
  ChannelPublisher publisher_;
  std::optional<std::pair<Timestamp, std::chrono::steady_clock::time_point>> start_;
  std::optional<Timestamp> last_image_;
};

}  // namespace aerie::recording
