#pragma once
/// The autopilot fixture (commander and link) on UDP over the loopback,
/// with a companion-side transport aimed at it, stepped on a caller's
/// simulated clock: what the companion computer's tests fly against.

#include <memory>
#include <vector>

#include "aerie/autopilot/autopilot_link.hpp"
#include "aerie/mavlink/transport.hpp"

namespace aerie::autopilot {

class LoopbackFixture {
 public:
  explicit LoopbackFixture(CommanderParams p = {});

  /// One step of the autopilot's side at `now`: what arrived, its
  /// failsafes, what is due out.
  void step(Timestamp now, const Preflight& preflight, bool landed);
  /// What has come back to the companion's side, decoded with the sender.
  struct Heard {
    mavlink::Message message;
    mavlink::Endpoint from;
  };
  [[nodiscard]] std::vector<Heard> companion_receive(int timeout_ms = 1);
  /// Sends from the companion's side as `from`.
  void companion_send(const mavlink::Message& m, mavlink::Endpoint from);

  Commander commander;
  AutopilotTelemetry telemetry;
  [[nodiscard]] AutopilotLink& link() { return *link_; }

 private:
  std::unique_ptr<mavlink::UdpTransport> autopilot_side_, companion_side_;
  std::unique_ptr<AutopilotLink> link_;
  mavlink::Parser parser_;
  uint8_t sequence_ = 0;
};

}  // namespace aerie::autopilot
