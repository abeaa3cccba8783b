#include <gtest/gtest.h>

#include <cmath>

#include "agri_machine_stack/dem/strip_soil.hpp"

using namespace agri_machine_stack::dem;

namespace {
constexpr int kTilled = 0, kPan = 1;
constexpr double kDensity = 2000.0;  // kg/m^3
double massOf(double r) { return kDensity * 4.0 / 3.0 * M_PI * r * r * r; }
}  // namespace

TEST(StripSoil, KeepsWhatStaysInTheStripsBandAndLosesWhatLeavesIt) {
  // Strip y in [0.1, 0.35), worked x in [0.1, 0.6); the band is the strip over the bin's 0.8 m.
  const Box worked{0.1, 0.6, 0.1, 0.35, -1.0, 10.0};
  const Box band{0.0, 0.8, 0.1, 0.35, -1.0, 10.0};
  Particles p;
  p.add({0.20, 0.20, 0.10}, 0.004, kDensity, kTilled);  // 0: stays put
  p.add({0.30, 0.30, 0.12}, 0.005, kDensity, kTilled);  // 1: thrown sideways out of the strip
  p.add({0.50, 0.15, 0.08}, 0.006, kDensity, kTilled);  // 2: pushed on along the strip
  p.add({0.40, 0.25, 0.02}, 0.005, kDensity, kPan);     // pan: not the tilled soil
  p.add({0.05, 0.20, 0.10}, 0.005, kDensity, kTilled);  // entry zone: not worked
  p.add({0.30, 0.05, 0.10}, 0.005, kDensity, kTilled);  // beside the strip: not in it
  const StripSoil s(p, {kTilled}, worked, band);
  EXPECT_EQ(s.countBefore(), 3u);
  const double before = massOf(0.004) + massOf(0.005) + massOf(0.006);
  EXPECT_NEAR(s.massBefore(), before, 1e-12);
  ASSERT_TRUE(s.keptPercent(p).has_value());
  EXPECT_NEAR(*s.keptPercent(p), 100.0, 1e-9);

  p.y[1] = 0.40;   // out of the strip sideways
  p.x[2] = 0.75;   // past the worked length, still in the strip's band
  p.y[4] = 0.20;   // the entry-zone particle was never counted
  p.x[0] = -0.05;  // particle 0 is pushed out through the open entry: out of the bin
  const double kept = massOf(0.006);
  EXPECT_NEAR(*s.keptPercent(p), 100.0 * kept / before, 1e-9);

  // The engine reorders its arrays by cell: the marks follow the ids, not the indices.
  p.x[0] = 0.20;
  p.permute({5, 4, 3, 2, 1, 0});
  EXPECT_NEAR(*s.keptPercent(p), 100.0 * (massOf(0.004) + massOf(0.006)) / before, 1e-9);
}

TEST(StripSoil, NothingInTheStripGivesNoShare) {
  Particles p;
  p.add({0.05, 0.05, 0.05}, 0.005, kDensity, kTilled);
  const StripSoil s(p, {kTilled}, {0.1, 0.6, 0.1, 0.35, -1, 10}, {0, 0.8, 0.1, 0.35, -1, 10});
  EXPECT_EQ(s.countBefore(), 0u);
  EXPECT_FALSE(s.keptPercent(p).has_value());
  EXPECT_FALSE(StripSoil().keptPercent(p).has_value());
}

TEST(StripSoil, MeanLevelOverTheCellsWhoseCentresLieInTheRange) {
  Heightmap h;
  h.x0 = 0.0;
  h.y0 = 0.0;
  h.cell = 0.1;
  h.nx = 3;  // cell centres x = 0.05, 0.15, 0.25
  h.ny = 2;  // y = 0.05, 0.15
  h.height = {0.10, 0.20, 0.30, 0.40, 0.50, 0.60};
  h.valid = {true, true, true, true, false, true};
  // x in [0.1, 0.3) takes columns 1 and 2; y in [0, 0.2) both rows; cell (1, 1) is empty.
  const auto m = meanLevel(h, 0.1, 0.3, 0.0, 0.2);
  ASSERT_TRUE(m.has_value());
  EXPECT_NEAR(*m, (0.20 + 0.30 + 0.60) / 3.0, 1e-12);
  EXPECT_NEAR(*meanLevel(h, 0.0, 0.1, 0.1, 0.2), 0.40, 1e-12);
  EXPECT_FALSE(meanLevel(h, 0.1, 0.2, 0.1, 0.2).has_value());  // only the empty cell
  EXPECT_FALSE(meanLevel(h, 1.0, 2.0, 0.0, 0.2).has_value());  // outside the map
}
