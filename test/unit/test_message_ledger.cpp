// MessageLedger: the bag's index against the monitors' counts. Every expected figure is
// counted by hand from the messages written out in the test.
#include <gtest/gtest.h>

#include "agri_machine_stack/quality/message_ledger.hpp"

using agri_machine_stack::quality::MessageLedger;

namespace {
constexpr int64_t kS = 1000000000;  // ns per s

// Ten seed drops at 100.0, 100.1, ..., 100.9 s and four speeds at 100, 100.25, 100.5, 100.75 s.
MessageLedger tenDropsFourSpeeds() {
  MessageLedger l;
  for (int i = 0; i < 10; ++i) {
    l.addBagMessage("/seed_drops", 100 * kS + i * kS / 10);
    if (i < 4) l.addBagMessage("/implement/odom", 100 * kS + i * kS / 4);
  }
  return l;
}
}  // namespace

TEST(MessageLedger, NothingLostWhileTheMessagesArriveInOrder) {
  MessageLedger l = tenDropsFourSpeeds();
  // The monitor has the first 6 drops (the newest at 100.5 s); the other 4 are on their way.
  l.setReceived("seeding_monitor", "/seed_drops", 6, 100 * kS + 5 * kS / 10);
  EXPECT_EQ(l.lostSoFar("/seed_drops"), 0u);
  EXPECT_FALSE(l.complete());
  const auto c = l.counts();
  ASSERT_EQ(c.count("/seed_drops"), 1u);
  EXPECT_EQ(c.at("/seed_drops").in_bag, 10u);
  EXPECT_EQ(c.at("/seed_drops").received, 6u);
  // No monitor has said anything of the speeds yet: they are not in the counts.
  EXPECT_EQ(c.count("/implement/odom"), 0u);
}

TEST(MessageLedger, AGapBeforeTheNewestMessageIsALoss) {
  MessageLedger l = tenDropsFourSpeeds();
  // 5 received, the newest the 8th drop (100.7 s): drops 1..8 were due, 3 of them are lost.
  l.setReceived("seeding_monitor", "/seed_drops", 5, 100 * kS + 7 * kS / 10);
  EXPECT_EQ(l.lostSoFar("/seed_drops"), 3u);
  // At the end: all 10 due, 7 received.
  l.setReceived("seeding_monitor", "/seed_drops", 7, 100 * kS + 9 * kS / 10);
  EXPECT_EQ(l.lostSoFar("/seed_drops"), 3u);
  EXPECT_EQ(l.counts().at("/seed_drops").received, 7u);
  EXPECT_FALSE(l.complete());
}

TEST(MessageLedger, TheMonitorThatMissedMostCounts) {
  MessageLedger l = tenDropsFourSpeeds();
  l.setReceived("seeding_monitor", "/implement/odom", 4, 100 * kS + 3 * kS / 4);
  l.setReceived("field_trial_report", "/implement/odom", 2, 100 * kS + 3 * kS / 4);
  EXPECT_EQ(l.lostSoFar("/implement/odom"), 2u);
  EXPECT_EQ(l.counts().at("/implement/odom").received, 2u);
  l.setReceived("field_trial_report", "/implement/odom", 4, 100 * kS + 3 * kS / 4);
  l.setReceived("seeding_monitor", "/seed_drops", 10, 100 * kS + 9 * kS / 10);
  EXPECT_EQ(l.lostSoFar("/implement/odom"), 0u);
  EXPECT_TRUE(l.complete());
  const auto m = l.monitors();
  EXPECT_EQ(m.size(), 2u);
}

TEST(MessageLedger, RepeatedStampsNeverOverstateTheLoss) {
  MessageLedger l;
  // Three rows drop at the same instant, then one more drop.
  for (int i = 0; i < 3; ++i) l.addBagMessage("/seed_drops", 5 * kS);
  l.addBagMessage("/seed_drops", 6 * kS);
  // The first of the three has arrived: with the stamp 5 s nothing is yet known lost.
  l.setReceived("m", "/seed_drops", 1, 5 * kS);
  EXPECT_EQ(l.lostSoFar("/seed_drops"), 0u);
  // Only 2 messages received and the newest is the 4th: at least 2 were lost.
  l.setReceived("m", "/seed_drops", 2, 6 * kS);
  EXPECT_EQ(l.lostSoFar("/seed_drops"), 2u);
}

TEST(MessageLedger, ForeignAndMissingInputIsNotALoss) {
  MessageLedger l = tenDropsFourSpeeds();
  // A stamp the bag does not hold (something else publishes on the topic).
  l.setReceived("m", "/seed_drops", 1, 42 * kS);
  EXPECT_EQ(l.lostSoFar("/seed_drops"), 0u);
  // A topic the monitor subscribes to that the bag does not have.
  l.setReceived("m", "/ground_speed", 0, 0);
  EXPECT_EQ(l.lostSoFar("/ground_speed"), 0u);
  EXPECT_EQ(l.counts().count("/ground_speed"), 0u);
  EXPECT_EQ(l.inBag("/ground_speed"), 0u);
  EXPECT_EQ(l.inBag("/seed_drops"), 10u);
  // A monitor that has received nothing of a topic the bag has: every message is lost at the
  // end, but while nothing has come, nothing is known lost.
  l.setReceived("m", "/implement/odom", 0, 0);
  EXPECT_EQ(l.lostSoFar("/implement/odom"), 0u);
  EXPECT_EQ(l.counts().at("/implement/odom").received, 0u);
  EXPECT_EQ(l.counts().at("/implement/odom").in_bag, 4u);
}
