// The companion's telemetry-rate requests against the autopilot fixture over
// UDP on the loopback: one SET_MESSAGE_INTERVAL at a time, each answered;
// the fixture streams at the rate asked, and a message it does not stream is
// refused and reported, not asked again.

#include "aerie/companion/stream_requests.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <variant>

#include "aerie/autopilot/loopback_fixture.hpp"

namespace ap = aerie::autopilot;
namespace co = aerie::companion;
namespace ml = aerie::mavlink;
using aerie::Timestamp;

namespace {
constexpr ml::Endpoint kCompanion{1, 191}, kAutopilot{1, 1};
}  // namespace

TEST(StreamRequests, AsksOneAtATimeAndTheAutopilotStreamsAtTheRateAsked) {
  ap::LoopbackFixture fixture;
  co::StreamRequests requests(
      {{ml::AttitudeQuaternion::kId, 10.0}, {999, 1.0}, {ml::BatteryStatus::kId, 5.0}},
      ml::CommandClientParams{}, kCompanion, kAutopilot);
  int commands_in_flight_max = 0, attitudes_after = 0, batteries_after = 0;
  for (double t = 0.0; t < 4.0; t += 0.02) {
    const Timestamp now = Timestamp::from_seconds(t);
    const auto out = requests.step(now);
    commands_in_flight_max = std::max(commands_in_flight_max, static_cast<int>(out.size()));
    for (const ml::CommandLong& c : out) fixture.companion_send(c, kCompanion);
    fixture.step(now, ap::Preflight{true, ""}, true);
    for (const auto& [m, from] : fixture.companion_receive()) {
      if (const auto* a = std::get_if<ml::CommandAck>(&m)) requests.on_ack(now, *a, from);
      // Counted over the last two seconds, once every answer is in.
      if (t >= 2.0 && std::holds_alternative<ml::AttitudeQuaternion>(m)) ++attitudes_after;
      if (t >= 2.0 && std::holds_alternative<ml::BatteryStatus>(m)) ++batteries_after;
    }
  }
  EXPECT_TRUE(requests.done());
  EXPECT_EQ(commands_in_flight_max, 1) << "one request at a time";
  ASSERT_EQ(requests.answers().size(), 3u);
  EXPECT_EQ(requests.answers()[0].state, ml::CommandState::kAccepted);
  EXPECT_EQ(requests.answers()[1].state, ml::CommandState::kRefused);
  EXPECT_EQ(requests.answers()[1].result, ml::MavResult::kUnsupported);
  EXPECT_EQ(requests.answers()[2].state, ml::CommandState::kAccepted);
  EXPECT_EQ(requests.refusals(), "message (999) at 1 Hz: UNSUPPORTED");
  EXPECT_NEAR(attitudes_after, 20, 2) << "10 Hz, not the fixture's 50 Hz";
  EXPECT_NEAR(batteries_after, 10, 2) << "5 Hz, not the fixture's 1 Hz";
}

TEST(StreamRequests, HostileIntervalsAreRefusedByTheFixture) {
  ap::LoopbackFixture fixture;
  for (float us : {0.0f, -1.0f, 500.0f, 1e9f, std::numeric_limits<float>::quiet_NaN()}) {
    ml::CommandLong c;
    c.target_system = 1;
    c.command = static_cast<uint16_t>(ml::MavCmd::kSetMessageInterval);
    c.param1 = static_cast<float>(ml::LocalPositionNed::kId);
    c.param2 = us;
    fixture.companion_send(c, kCompanion);
  }
  fixture.step(Timestamp::from_seconds(0.0), ap::Preflight{true, ""}, true);
  std::vector<uint8_t> results;
  for (const auto& [m, from] : fixture.companion_receive(5))
    if (const auto* a = std::get_if<ml::CommandAck>(&m)) results.push_back(a->result);
  const auto ok = static_cast<uint8_t>(ml::MavResult::kAccepted);
  const auto denied = static_cast<uint8_t>(ml::MavResult::kDenied);
  EXPECT_EQ(results, (std::vector<uint8_t>{ok, ok, denied, denied, denied}))
      << "0: its default; -1: off; 0.5 ms, 1000 s and NaN: no";
}
