#include <gtest/gtest.h>

#include <cmath>

#include "agri_machine_stack/quality/seeding_monitor.hpp"

using namespace agri_machine_stack::quality;

namespace {
MonitorConfig cfg() {
  MonitorConfig c;
  c.rows = {{1, "soybean", 0.08}, {2, "corn", 0.10}};
  c.window_spacings = 4;
  return c;
}
}  // namespace

TEST(SeedingMonitor, SpacingsFromDropsAndSpeedInTimeOrder) {
  SeedingMonitor m(cfg());
  std::string why;
  ASSERT_TRUE(m.addSpeed(0.0, 2.0, why));
  ASSERT_TRUE(m.addSpeed(10.0, 2.0, why));
  // Row 2 at 2 m/s: drops 0.05 s apart are 0.1 m apart; one arrives out of order.
  for (double t : {0.10, 0.15, 0.25, 0.20, 0.30}) ASSERT_TRUE(m.addDrop(2, t, why));
  std::vector<std::string> rejected;
  const auto s = m.process(1.0, false, rejected);
  EXPECT_TRUE(rejected.empty());
  ASSERT_EQ(s.size(), 4u);
  for (const auto& x : s) EXPECT_NEAR(x.spacing, 0.1, 1e-12);
  const auto st = m.status(0.30);
  EXPECT_EQ(st[1].cumulative.count, 4u);
  EXPECT_NEAR(st[1].cumulative.qualified_index, 100.0, 1e-12);
}

TEST(SeedingMonitor, RejectsDuplicatesLateDropsAndUnknownRows) {
  SeedingMonitor m(cfg());
  std::string why;
  m.addSpeed(0.0, 2.0, why);
  m.addSpeed(100.0, 2.0, why);
  m.addDrop(1, 1.000, why);
  m.addDrop(1, 1.001, why);  // bounce: within 3 ms
  m.addDrop(1, 1.040, why);
  EXPECT_FALSE(m.addDrop(7, 1.0, why));
  EXPECT_NE(why.find("unknown row 7"), std::string::npos);
  std::vector<std::string> rej;
  m.process(5.0, false, rej);
  ASSERT_EQ(rej.size(), 1u);
  EXPECT_NE(rej[0].find("debounce"), std::string::npos);
  m.addDrop(1, 1.02, why);  // older than the row's last processed drop
  m.process(5.0, false, rej);
  ASSERT_EQ(rej.size(), 2u);
  EXPECT_NE(rej[1].find("out of order"), std::string::npos);
  EXPECT_EQ(m.rejectedCount(), 3u);
  EXPECT_FALSE(m.addSpeed(50.0, std::nan(""), why));
  EXPECT_NE(why.find("not finite"), std::string::npos);
}

TEST(SeedingMonitor, DropsWaitForGroundSpeedAndBlockedRowsAreFlagged) {
  SeedingMonitor m(cfg());
  std::string why;
  m.addDrop(1, 0.5, why);
  m.addDrop(1, 0.54, why);
  std::vector<std::string> rej;
  EXPECT_TRUE(m.process(10.0, false, rej).empty());
  EXPECT_EQ(m.pendingCount(), 2u);  // nothing lost
  m.addSpeed(0.0, 2.0, why);
  m.addSpeed(10.0, 2.0, why);
  const auto s = m.process(10.0, false, rej);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0].spacing, 0.08, 1e-12);
  const auto st = m.status(10.0);
  // Row 1's last seed fell at 0.54 s: 2 m/s x 9.46 s = 18.92 m since, over the 2 m limit.
  EXPECT_NEAR(st[0].distance_since_seed, 18.92, 1e-9);
  EXPECT_TRUE(st[0].blocked);
  EXPECT_TRUE(st[1].blocked);  // row 2 never seeded while moving 20 m
  // Window keeps the last 4 spacings; pooled indices in units of each row's Xr.
  for (int i = 1; i <= 6; ++i) m.addDrop(1, 0.54 + 0.04 * i, why);
  m.process(10.0, true, rej);
  EXPECT_EQ(m.status(10.0)[0].window.count, 4u);
  EXPECT_EQ(m.cumulativeAll().count, 7u);
}

TEST(SeedingMonitor, BadConfiguration) {
  MonitorConfig c;
  EXPECT_THROW(SeedingMonitor{c}, QualityError);
  c.rows = {{1, "soybean", 0.0}};
  EXPECT_THROW(SeedingMonitor{c}, QualityError);
  c.rows = {{1, "soybean", 0.08}, {1, "corn", 0.1}};
  EXPECT_THROW(SeedingMonitor{c}, QualityError);
}

TEST(SeedingMonitor, ARowSwitchedOffMakesNoMissAndIsNeverBlocked) {
  // Row 1 (Xr 0.08 m) at 2 m/s drops every 0.04 s (0.08 m). Its section is off from 1.0 s
  // to 3.0 s (a headland): no seed falls, and the 2.04 s gap (4.08 m, 51 Xr) spans the off
  // time, so it is excluded, not a miss; while off the row is not blocked (over 2 m).
  SeedingMonitor m(cfg());
  std::string why;
  m.addSpeed(0.0, 2.0, why);
  m.addSpeed(100.0, 2.0, why);
  for (double t = 0.04; t < 0.97; t += 0.04) ASSERT_TRUE(m.addDrop(1, t, why));  // 0.04 .. 0.96
  ASSERT_TRUE(m.setRowActive(1, 1.0, false, why));
  std::vector<std::string> rej;
  m.process(2.9, false, rej);
  auto st = m.status(2.9);
  EXPECT_FALSE(st[0].active);
  EXPECT_FALSE(st[0].blocked);  // 3.9 m travelled since the last seed, but the row is off
  EXPECT_TRUE(st[1].blocked);   // row 2 is on and has had no seed for 5.8 m
  ASSERT_TRUE(m.setRowActive(1, 3.0, true, why));
  for (double t = 3.0; t < 3.5; t += 0.04) ASSERT_TRUE(m.addDrop(1, t, why));
  m.process(10.0, true, rej);
  st = m.status(3.5);
  EXPECT_TRUE(st[0].active);
  EXPECT_EQ(st[0].cumulative.excluded, 1u);
  EXPECT_NEAR(st[0].cumulative.miss_index, 0.0, 1e-12);
  EXPECT_EQ(st[0].cumulative.count, 23u + 12u);  // 24 drops -> 23 spacings, 13 drops -> 12
  // Switched on at 3.0 s: the distance since then, not since the last seed before the gap.
  EXPECT_LT(st[0].distance_since_seed, 0.2);
  EXPECT_FALSE(m.setRowActive(9, 4.0, false, why));
  EXPECT_NE(why.find("row 9"), std::string::npos);
  EXPECT_FALSE(m.setRowActive(1, 2.0, false, why));  // before its last switch
}

TEST(SeedingMonitor, ARowsFirstDropArrivingLateGetsTheSpeedAtItsOwnTime) {
  SeedingMonitor m(cfg());
  std::string why;
  // 1 m/s until 2 s, then 2 m/s; samples every 0.1 s up to 4 s.
  for (int k = 0; k <= 40; ++k) ASSERT_TRUE(m.addSpeed(0.1 * k, k < 20 ? 1.0 : 2.0, why));
  for (int k = 0; k < 20; ++k) ASSERT_TRUE(m.addDrop(1, 1.0 + 0.1 * k, why));  // row 1, 1-2.9 s
  std::vector<std::string> rej;
  EXPECT_EQ(m.process(3.5, false, rej).size(), 19u);
  // Row 2's first two drops, at 1.50 and 1.55 s, arrive only now (a replay's lag): 1 m/s x
  // 0.05 s = 0.05 m, not the 2 m/s of the samples after row 1's last drop.
  ASSERT_TRUE(m.addDrop(2, 1.50, why));
  ASSERT_TRUE(m.addDrop(2, 1.55, why));
  const auto s = m.process(3.5, false, rej);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].row, 2);
  EXPECT_NEAR(s[0].spacing, 0.05, 1e-12);
  EXPECT_TRUE(rej.empty());
}
