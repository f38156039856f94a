// The command protocol's sender, as scripted time-stepped scenarios: an
// answer ends the resending; silence is resent with the confirmation
// counted and then times out; IN_PROGRESS waits for the final answer;
// answers from others, or to others, are not ours.

#include "aerie/mavlink/command_client.hpp"

#include <gtest/gtest.h>

namespace ml = aerie::mavlink;
using aerie::Timestamp;

namespace {

constexpr ml::Endpoint kUs{1, 191}, kAutopilot{1, 1};

ml::CommandLong arm() {
  ml::CommandLong c;
  c.target_system = kAutopilot.system_id;
  c.target_component = kAutopilot.component_id;
  c.command = static_cast<uint16_t>(ml::MavCmd::kComponentArmDisarm);
  c.param1 = 1;
  return c;
}

ml::CommandAck ack(ml::MavResult r, uint16_t command = arm().command) {
  ml::CommandAck a;
  a.command = command;
  a.result = static_cast<uint8_t>(r);
  a.target_system = kUs.system_id;
  a.target_component = kUs.component_id;
  return a;
}

Timestamp at(double s) {
  return Timestamp::from_seconds(s);
}

// Steps the client at 50 Hz from `from` to `to`, counting the sends.
int sends(ml::CommandClient& c, double from, double to, std::vector<uint8_t>* confirmations) {
  int n = 0;
  for (double t = from; t < to - 1e-9; t += 0.02) {
    for (const auto& m : c.due(at(t))) {
      ++n;
      if (confirmations) confirmations->push_back(m.confirmation);
    }
  }
  return n;
}

}  // namespace

TEST(CommandClient, AnAnswerEndsTheResending) {
  ml::CommandClient c({}, kUs);
  ASSERT_TRUE(c.submit(at(0), arm()));
  EXPECT_EQ(sends(c, 0, 0.5, nullptr), 1);
  c.on_ack(at(0.5), ack(ml::MavResult::kAccepted), kAutopilot);
  EXPECT_EQ(sends(c, 0.5, 5, nullptr), 0);
  EXPECT_EQ(c.status(arm().command)->state, ml::CommandState::kAccepted);
  EXPECT_EQ(c.status(arm().command)->attempts, 1);
}

TEST(CommandClient, SilenceIsResentWithTheConfirmationCountedAndThenTimesOut) {
  ml::CommandClient c({1.0, 3, 10.0}, kUs);
  ASSERT_TRUE(c.submit(at(0), arm()));
  std::vector<uint8_t> confirmations;
  EXPECT_EQ(sends(c, 0, 2.99, &confirmations), 3) << "at 0, 1 and 2 s";
  EXPECT_EQ(confirmations, (std::vector<uint8_t>{0, 1, 2}));
  EXPECT_TRUE(c.in_flight(arm().command));
  EXPECT_FALSE(c.submit(at(2.5), arm())) << "one of each id in flight";
  EXPECT_EQ(sends(c, 3.0, 6, nullptr), 0);
  EXPECT_EQ(c.status(arm().command)->state, ml::CommandState::kTimedOut);
  EXPECT_TRUE(c.submit(at(6), arm())) << "tried again after its time-out";
  EXPECT_EQ(c.status(arm().command)->state, ml::CommandState::kPending);
}

TEST(CommandClient, InProgressWaitsForTheFinalAnswer) {
  ml::CommandClient c({1.0, 3, 10.0}, kUs);
  ASSERT_TRUE(c.submit(at(0), arm()));
  (void)sends(c, 0, 0.1, nullptr);
  c.on_ack(at(0.1), ack(ml::MavResult::kInProgress), kAutopilot);
  EXPECT_EQ(sends(c, 0.1, 8, nullptr), 0) << "no resend while in progress";
  EXPECT_EQ(c.status(arm().command)->state, ml::CommandState::kInProgress);
  c.on_ack(at(8), ack(ml::MavResult::kFailed), kAutopilot);
  EXPECT_EQ(c.status(arm().command)->state, ml::CommandState::kRefused);
  EXPECT_EQ(c.status(arm().command)->result, ml::MavResult::kFailed);

  ASSERT_TRUE(c.submit(at(9), arm()));
  (void)sends(c, 9, 9.1, nullptr);
  c.on_ack(at(9.1), ack(ml::MavResult::kInProgress), kAutopilot);
  (void)sends(c, 9.1, 19.2, nullptr);
  EXPECT_EQ(c.status(arm().command)->state, ml::CommandState::kTimedOut)
      << "no final answer within in_progress_timeout_s";
}

TEST(CommandClient, ARefusalIsKeptWithItsResult) {
  ml::CommandClient c({}, kUs);
  ASSERT_TRUE(c.submit(at(0), arm()));
  (void)sends(c, 0, 0.1, nullptr);
  c.on_ack(at(0.1), ack(ml::MavResult::kDenied), kAutopilot);
  EXPECT_EQ(c.status(arm().command)->state, ml::CommandState::kRefused);
  EXPECT_EQ(c.status(arm().command)->result, ml::MavResult::kDenied);
  c.on_ack(at(0.2), ack(ml::MavResult::kAccepted), kAutopilot);
  EXPECT_EQ(c.status(arm().command)->state, ml::CommandState::kRefused)
      << "a late second answer changes nothing";
}

TEST(CommandClient, AnswersFromOthersOrToOthersAreNotOurs) {
  ml::CommandClient c({}, kUs);
  ASSERT_TRUE(c.submit(at(0), arm()));
  (void)sends(c, 0, 0.1, nullptr);
  c.on_ack(at(0.1), ack(ml::MavResult::kAccepted), ml::Endpoint{2, 1});  // another vehicle
  auto to_gcs = ack(ml::MavResult::kAccepted);
  to_gcs.target_system = 255;  // a ground station's
  c.on_ack(at(0.1), to_gcs, kAutopilot);
  c.on_ack(at(0.1), ack(ml::MavResult::kAccepted, 176), kAutopilot);  // another command
  EXPECT_EQ(c.status(arm().command)->state, ml::CommandState::kPending);
  EXPECT_FALSE(c.status(176).has_value());
  auto broadcast = ack(ml::MavResult::kAccepted);
  broadcast.target_system = broadcast.target_component = 0;  // MAVLink 1: to everyone
  c.on_ack(at(0.2), broadcast, kAutopilot);
  EXPECT_EQ(c.status(arm().command)->state, ml::CommandState::kAccepted);
}
