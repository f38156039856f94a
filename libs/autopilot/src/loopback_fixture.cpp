#include "aerie/autopilot/loopback_fixture.hpp"

namespace aerie::autopilot {

namespace ml = mavlink;

LoopbackFixture::LoopbackFixture(CommanderParams p) : commander(p) {
  ml::LinkAddress in;
  in.kind = ml::LinkAddress::Kind::kUdpIn;
  in.host = "127.0.0.1";
  in.port = 0;
  autopilot_side_ = ml::UdpTransport::open(in).value();
  ml::LinkAddress out = in;
  out.kind = ml::LinkAddress::Kind::kUdpOut;
  out.port = autopilot_side_->local_port();
  companion_side_ = ml::UdpTransport::open(out).value();
  link_ = std::make_unique<AutopilotLink>(*autopilot_side_, commander, AutopilotLinkParams{});
  telemetry.estimate.valid = true;
}

void LoopbackFixture::step(Timestamp now, const Preflight& preflight, bool landed) {
  link_->receive(now, preflight, 0.0, 1);
  commander.update(now, landed);
  (void)link_->send_due(now, telemetry);
}

std::vector<LoopbackFixture::Heard> LoopbackFixture::companion_receive(int timeout_ms) {
  std::vector<ml::Frame> frames;
  (void)companion_side_->poll(parser_, frames, timeout_ms);
  std::vector<Heard> out;
  for (const ml::Frame& f : frames)
    if (auto m = ml::decode(f)) out.push_back({std::move(*m), f.from});
  return out;
}

void LoopbackFixture::companion_send(const ml::Message& m, ml::Endpoint from) {
  if (auto bytes = ml::encode(m, from, sequence_++)) (void)companion_side_->send(*bytes);
}

}  // namespace aerie::autopilot
