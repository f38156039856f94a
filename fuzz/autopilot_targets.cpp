// Fuzz targets of the autopilot fixture (libs/autopilot): what a companion
// computer, or anyone on the network, can send it.
#include <cmath>
#include <cstdlib>
#include <vector>

#include "aerie/autopilot/autopilot_link.hpp"
#include "aerie/autopilot/sitl_camera.hpp"
#include "fuzz_targets.hpp"

namespace aerie::fuzz {

namespace {

namespace ml = mavlink;
namespace ap = autopilot;

// Stops the fuzzer on a finding that is not a crash.
void require(bool ok) {
  if (!ok) std::abort();
}

// A transport that delivers the fuzzer's bytes as datagrams, and swallows
// what is sent.
class ScriptedTransport final : public ml::Transport {
 public:
  explicit ScriptedTransport(std::span<const uint8_t> bytes) : bytes_(bytes) {}
  Status send(std::span<const uint8_t> b) override {
    stats_.bytes_out += b.size();
    return {};
  }
  // A datagram per call: its length the next byte (+1), its bytes the ones after.
  Result<size_t> poll(ml::Parser& parser, std::vector<ml::Frame>& out, int) override {
    if (at_ >= bytes_.size()) return size_t{0};
    const size_t n = std::min<size_t>(bytes_[at_] + 1u, bytes_.size() - at_ - 1);
    parser.push_datagram(bytes_.subspan(at_ + 1, n), out);
    at_ += n + 1;
    return n;
  }
  [[nodiscard]] bool done() const { return at_ >= bytes_.size(); }

 private:
  std::span<const uint8_t> bytes_;
  size_t at_ = 0;
};

}  // namespace

void camera_channel(const uint8_t* data, size_t size) {
  // Pieces of (first byte % 31) + 1 bytes, as TCP may cut the stream.
  if (size == 0) return;
  const size_t piece = (data[0] % 31) + 1;
  ap::CameraFrameParser parser;
  std::vector<msgs::CameraFrame> frames;
  bool ok = true;
  for (size_t at = 1; at < size && ok; at += piece)
    ok = parser.push(data + at, std::min(piece, size - at), frames);
  require(ok == parser.error().empty());
  int64_t last = -1;
  for (const msgs::CameraFrame& f : frames) {
    require(f.image.width_px >= 1 && f.image.width_px <= ap::kCameraMaxSide_px);
    require(f.image.height_px >= 1 && f.image.height_px <= ap::kCameraMaxSide_px);
    require(f.image.pixels.size() ==
            static_cast<size_t>(f.image.width_px) * static_cast<size_t>(f.image.height_px));
    require(f.t.ns() > last);
    last = f.t.ns();
  }
}

// Datagrams to the fixture's link, 20 ms of its clock apart, with its
// telemetry sent between them: arming, modes, takeoffs and setpoints from
// hostile bytes must leave the commander in a state it can be in, with
// either autopilot's rules.
static void autopilot_link_as(ml::Autopilot firmware, const uint8_t* data, size_t size) {
  ScriptedTransport transport({data, size});
  ap::CommanderParams params;
  params.autopilot = firmware;
  ap::Commander commander(params);
  ap::AutopilotLink link(transport, commander, ap::AutopilotLinkParams{});
  ap::AutopilotTelemetry tm;
  tm.estimate.valid = true;
  Timestamp t;
  for (int step = 0; !transport.done() && step < 10000; ++step) {
    const bool ready = step % 3 != 0;
    link.receive(t, ap::Preflight{ready, ready ? "" : "not ready"}, 0.25, 0);
    commander.update(t, step % 5 == 0);
    (void)link.send_due(t, tm);
    if (link.setpoint()) {
      require(link.setpoint()->p_WB.allFinite() && link.setpoint()->v_WB.allFinite() &&
              link.setpoint()->a_WB.allFinite() && std::isfinite(link.setpoint()->yaw));
    }
    if (firmware == ml::Autopilot::kPx4)  // OFFBOARD only ever after a stream
      require(commander.mode() != ml::FlightMode::kOffboard || link.setpoint().has_value());
    const auto& takeoff = commander.takeoff();  // a takeoff only armed, in GUIDED
    require(!takeoff || (commander.armed() && commander.mode() == ml::FlightMode::kOffboard &&
                         std::isfinite(takeoff->altitude_m) && takeoff->altitude_m > 0.0));
    t += Duration::milliseconds(20);
  }
  const ap::AutopilotLinkStats& s = link.stats();
  require(s.setpoints_refused <= s.setpoints);
}

void autopilot_link(const uint8_t* data, size_t size) {
  autopilot_link_as(ml::Autopilot::kPx4, data, size);
  autopilot_link_as(ml::Autopilot::kArduPilot, data, size);
}

}  // namespace aerie::fuzz
