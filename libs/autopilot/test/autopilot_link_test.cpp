// The autopilot fixture's link over real UDP on the loopback: a companion
// computer's side, written with the codec alone, streams setpoints, arms,
// switches to OFFBOARD and stops; the fixture answers every command, streams
// its state and, when the setpoints stop, lands.

#include "aerie/autopilot/autopilot_link.hpp"

#include <gtest/gtest.h>

#include <variant>

namespace ap = aerie::autopilot;
namespace ml = aerie::mavlink;
using aerie::Timestamp;

namespace {

struct Loopback {
  std::unique_ptr<ml::UdpTransport> autopilot, companion;
  Loopback() {
    ml::LinkAddress in;
    in.kind = ml::LinkAddress::Kind::kUdpIn;
    in.host = "127.0.0.1";
    in.port = 0;
    autopilot = ml::UdpTransport::open(in).value();
    ml::LinkAddress out = in;
    out.kind = ml::LinkAddress::Kind::kUdpOut;
    out.port = autopilot->local_port();
    companion = ml::UdpTransport::open(out).value();
  }
};

// The companion computer: sends with the codec, collects what comes back.
struct Companion {
  explicit Companion(ml::Transport& l) : link(l) {}
  ml::Transport& link;
  ml::Parser parser;
  uint8_t seq = 0;
  std::vector<ml::Message> heard;
  void send(const ml::Message& m) {
    ASSERT_TRUE(link.send(ml::encode(m, {1, 191}, seq++).value()).ok());
  }
  void drain() {
    std::vector<ml::Frame> frames;
    for (int i = 0; i < 5; ++i) (void)link.poll(parser, frames, 2);
    for (const auto& f : frames) heard.push_back(ml::decode(f).value());
  }
  template <class M>
  std::vector<M> all() const {
    std::vector<M> out;
    for (const auto& m : heard)
      if (const auto* x = std::get_if<M>(&m)) out.push_back(*x);
    return out;
  }
};

ml::CommandLong command(ml::MavCmd c, float p1, float p2 = 0, float p3 = 0) {
  ml::CommandLong m;
  m.target_system = 1;
  m.target_component = 1;
  m.command = static_cast<uint16_t>(c);
  m.param1 = p1, m.param2 = p2, m.param3 = p3;
  return m;
}

}  // namespace

TEST(AutopilotLink, ACompanionComputerEntersOffboardAndItsSilenceLands) {
  Loopback net;
  ap::Commander commander(ap::CommanderParams{});
  ap::AutopilotLink link(*net.autopilot, commander, ap::AutopilotLinkParams{});
  Companion companion(*net.companion);
  const ap::Preflight ready{true, ""};
  ap::AutopilotTelemetry tm;
  tm.estimate.valid = true;
  tm.estimate.p_WB = Eigen::Vector3d(0, 0, 0.1);
  tm.battery_v = 12.3;
  tm.battery_remaining = 0.87;

  aerie::msgs::TrajectoryPoint hover;
  hover.p_WB = Eigen::Vector3d(1.0, 2.0, 3.0);
  companion.send(ml::Heartbeat{});
  // 2 s of setpoints at 20 Hz; the link stepped at 50 Hz of a simulated clock.
  double t = 0.0;
  const auto step = [&](double until_s, bool stream_setpoints) {
    for (; t < until_s - 1e-9; t += 0.02) {
      const Timestamp now = Timestamp::from_seconds(t);
      if (stream_setpoints && std::fmod(t + 1e-9, 0.05) < 0.02) {
        companion.send(ml::setpoint_of(hover, static_cast<uint32_t>(t * 1000), {1, 1}));
      }
      link.receive(now, ready, 0.0, 1);
      commander.update(now, false);
      link.send_due(now, tm);
      companion.drain();
    }
  };
  step(1.5, true);
  companion.send(command(ml::MavCmd::kComponentArmDisarm, 1));
  const uint32_t offboard = ml::custom_mode(ml::Autopilot::kPx4, ml::FlightMode::kOffboard);
  companion.send(command(ml::MavCmd::kDoSetMode, ml::kModeFlagCustomModeEnabled,
                         static_cast<float>((offboard >> 16) & 0xFF), 0));
  step(3.0, true);
  EXPECT_TRUE(commander.armed());
  EXPECT_EQ(commander.mode(), ml::FlightMode::kOffboard);
  ASSERT_TRUE(link.setpoint().has_value());
  EXPECT_LT((link.setpoint()->p_WB - hover.p_WB).norm(), 1e-5) << "the setpoint, back in ENU";

  const auto acks = companion.all<ml::CommandAck>();
  ASSERT_EQ(acks.size(), 2u);
  EXPECT_EQ(acks[0].command, static_cast<uint16_t>(ml::MavCmd::kComponentArmDisarm));
  EXPECT_EQ(acks[0].result, static_cast<uint8_t>(ml::MavResult::kAccepted));
  EXPECT_EQ(acks[1].result, static_cast<uint8_t>(ml::MavResult::kAccepted));
  EXPECT_EQ(acks[1].target_component, 191) << "answered to the component that asked";

  // The companion computer goes silent: the offboard-loss failsafe after 1 s.
  step(4.5, false);
  EXPECT_EQ(commander.mode(), ml::FlightMode::kLand);
  const auto beats = companion.all<ml::Heartbeat>();
  ASSERT_GE(beats.size(), 4u) << "1 Hz over 4.5 s";
  EXPECT_EQ(ml::flight_mode_of(ml::Autopilot::kPx4, beats.back().custom_mode),
            ml::FlightMode::kLand);
  EXPECT_NE(beats.back().base_mode & ml::kModeFlagSafetyArmed, 0);
  const auto texts = companion.all<ml::StatusText>();
  bool told = false;
  for (const auto& s : texts) told = told || std::string(s.text.data()).find("offboard lost") == 0;
  EXPECT_TRUE(told) << "the failsafe is announced in a STATUSTEXT";
  // 50 Hz state: about 225 of each over 4.5 s (a datagram may be late, none lost on the loopback).
  EXPECT_GE(companion.all<ml::LocalPositionNed>().size(), 200u);
  EXPECT_GE(companion.all<ml::AttitudeQuaternion>().size(), 200u);
  const auto battery = companion.all<ml::BatteryStatus>();
  ASSERT_FALSE(battery.empty());
  EXPECT_EQ(battery.back().voltages[0], 12300);
  EXPECT_EQ(battery.back().battery_remaining, 87);
  EXPECT_EQ(link.stats().setpoints_refused, 0u);
}

TEST(AutopilotLink, SetpointsItCannotFollowAreCountedAndIgnored) {
  Loopback net;
  ap::Commander commander(ap::CommanderParams{});
  ap::AutopilotLink link(*net.autopilot, commander, ap::AutopilotLinkParams{});
  Companion companion(*net.companion);
  auto body_frame = ml::setpoint_of(aerie::msgs::TrajectoryPoint{}, 0, {1, 1});
  body_frame.coordinate_frame = 8;  // MAV_FRAME_BODY_NED
  companion.send(body_frame);
  auto other_vehicle = ml::setpoint_of(aerie::msgs::TrajectoryPoint{}, 0, {7, 1});
  companion.send(other_vehicle);
  for (int i = 0; i < 20 && link.stats().setpoints < 1; ++i)
    link.receive(Timestamp::from_seconds(0.1), ap::Preflight{true, ""}, 0.0, 5);
  EXPECT_EQ(link.stats().setpoints, 1u) << "the one for system 7 is not ours";
  EXPECT_EQ(link.stats().setpoints_refused, 1u);
  EXPECT_FALSE(link.setpoint().has_value());
  EXPECT_FALSE(commander.stream_alive(Timestamp::from_seconds(0.1)));
}
