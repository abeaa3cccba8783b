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

TEST(StripSoil, WhereaboutsSplitTheStripsSoilAndGiveItsDisplacementByMass) {
  // Five equal 5 mm spheres in the worked strip (y in [0.1, 0.35), x in [0.1, 0.6)), each 20 %
  // of its mass. After the pass: one stays, one is thrown 0.15 m to +y beside the strip, one
  // 0.1 m to -y beside it, one 0.3 m back out of the open start (x < 0), one flagged lost.
  const Box worked{0.1, 0.6, 0.1, 0.35, -1.0, 10.0};
  const Box band{0.0, 0.8, 0.1, 0.35, -1.0, 10.0};
  Particles p;
  for (double x : {0.15, 0.25, 0.35, 0.20, 0.45}) p.add({x, 0.2, 0.1}, 0.005, kDensity, kTilled);
  const StripSoil s(p, {kTilled}, worked, band);
  p.y[1] = 0.35;  // 0.15 m to +y: beside the strip (the band's y1 is not in it)
  p.y[2] = 0.08;  // 0.12 m to -y
  p.x[3] = -0.1;  // 0.3 m back, out of the bin
  std::vector<uint8_t> lost(p.size(), 0);
  lost[4] = 1;
  const auto w = s.whereabouts(p, lost);
  ASSERT_TRUE(w.has_value());
  EXPECT_NEAR(w->kept, 20.0, 1e-9);
  EXPECT_NEAR(w->beside_plus_y, 20.0, 1e-9);
  EXPECT_NEAR(w->beside_minus_y, 20.0, 1e-9);
  EXPECT_NEAR(w->out_of_bin, 40.0, 1e-9);
  // The three still in the bin moved y by 0, +0.15 and -0.12 m: by mass, the 10th percentile
  // is the lowest (-0.12), the median 0 and the 90th the highest (+0.15); x and z did not move.
  EXPECT_NEAR(w->displacement[1][0], -0.12, 1e-12);
  EXPECT_NEAR(w->displacement[1][1], 0.0, 1e-12);
  EXPECT_NEAR(w->displacement[1][2], 0.15, 1e-12);
  for (int q = 0; q < 3; ++q) {
    EXPECT_NEAR(w->displacement[0][q], 0.0, 1e-12);
    EXPECT_NEAR(w->displacement[2][q], 0.0, 1e-12);
  }
  // The marks follow the ids when the engine reorders its arrays (the flags go with them).
  p.permute({4, 3, 2, 1, 0});
  std::vector<uint8_t> lost2(p.size(), 0);
  lost2[0] = 1;
  EXPECT_NEAR(s.whereabouts(p, lost2)->beside_plus_y, 20.0, 1e-9);
  EXPECT_FALSE(StripSoil().whereabouts(p).has_value());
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

TEST(StripSoil, ColumnPorosityOfASimpleCubicPackingIsOneLessPiOverSix) {
  // Spheres of r = 5 mm on a simple cubic lattice of 10 mm pitch, 4 x 4 cells of 10 mm, 3
  // layers from z = 0: each cell's column up to 30 mm holds three spheres, so the porosity is
  // 1 - pi / 6 = 0.4764 (the textbook value for simple cubic packing).
  const double r = 0.005, a = 0.01;
  Particles p;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i)
        p.add({(i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a}, r, kDensity, kTilled);
  Heightmap h;
  h.cell = a;
  h.nx = h.ny = 4;
  h.height.assign(16, 3 * a);
  h.valid.assign(16, true);
  const double sc = 1.0 - M_PI / 6.0;
  ASSERT_TRUE(columnPorosity(p, {kTilled}, h, 0, 0.04, 0, 0.04, 0.0).has_value());
  EXPECT_NEAR(*columnPorosity(p, {kTilled}, h, 0, 0.04, 0, 0.04, 0.0), sc, 1e-12);
  // Over one quarter of the cells (centres in [0, 0.02)^2) the same.
  EXPECT_NEAR(*columnPorosity(p, {kTilled}, h, 0, 0.02, 0, 0.02, 0.0), sc, 1e-12);
  // The same soil under a surface raised to 40 mm (loosened, an empty layer on top): 3 / 4
  // as dense, porosity 1 - (3/4) pi / 6.
  h.height.assign(16, 4 * a);
  EXPECT_NEAR(*columnPorosity(p, {kTilled}, h, 0, 0.04, 0, 0.04, 0.0), 1 - 0.75 * M_PI / 6, 1e-12);
  // From a floor at 10 mm: two of the three layers in 30 mm of column.
  EXPECT_NEAR(*columnPorosity(p, {kTilled}, h, 0, 0.04, 0, 0.04, 0.01), 1 - (2.0 / 3) * M_PI / 6,
              1e-12);
  // Lost particles and other species are not soil; invalid cells are not columns.
  std::vector<uint8_t> lost(p.size(), 0);
  for (size_t k = 0; k < 16; ++k) lost[k] = 1;  // the bottom layer
  EXPECT_NEAR(*columnPorosity(p, {kTilled}, h, 0, 0.04, 0, 0.04, 0.0, lost), 1 - 0.5 * M_PI / 6,
              1e-12);
  EXPECT_NEAR(*columnPorosity(p, {kPan}, h, 0, 0.04, 0, 0.04, 0.0), 1.0, 1e-12);
  h.valid.assign(16, false);
  EXPECT_FALSE(columnPorosity(p, {kTilled}, h, 0, 0.04, 0, 0.04, 0.0).has_value());
}

TEST(FurrowSlice, MeanDisplacementAndWhereTheTopLayerEndsUp) {
  // A slice of four particles over y in [0.3, 0.45), z from 0.02 up: heights 0.03 to 0.09, so
  // its top third (of 0.03-0.09: z >= 0.07) holds the two upper ones.
  Particles p;
  p.add({0.20, 0.35, 0.03}, 0.005, kDensity, kTilled);  // 0
  p.add({0.25, 0.40, 0.05}, 0.005, kDensity, kTilled);  // 1
  p.add({0.30, 0.36, 0.08}, 0.004, kDensity, kTilled);  // 2: top third
  p.add({0.35, 0.42, 0.09}, 0.006, kDensity, kTilled);  // 3: top third
  p.add({0.30, 0.20, 0.05}, 0.005, kDensity, kTilled);  // beside the slice
  p.add({0.30, 0.40, 0.08}, 0.005, kDensity, kPan);     // another species
  const FurrowSlice s(p, {kTilled}, {0.1, 0.6, 0.3, 0.45, 0.02, 10.0});
  EXPECT_EQ(s.countBefore(), 4u);
  // Turned over into the furrow at +y: the top particles go to the bottom, 0.2 m aside, and
  // the slice moves 0.05 m on.
  p.y[0] += 0.20, p.z[0] = 0.09;
  p.y[1] += 0.20, p.z[1] = 0.07;
  p.y[2] += 0.20, p.z[2] = 0.04;
  p.y[3] += 0.20, p.z[3] = 0.02;
  for (int i = 0; i < 4; ++i) p.x[i] += 0.05;
  p.y[4] = 0.0;  // not in the slice: never counted
  const auto m = s.moved(p);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->particles, 4u);
  EXPECT_NEAR(m->displacement.x(), 0.05, 1e-12);
  EXPECT_NEAR(m->displacement.y(), 0.20, 1e-12);
  const double m5 = massOf(0.005), m4 = massOf(0.004), m6 = massOf(0.006);
  const double dz =
      (m5 * (0.09 - 0.03) + m5 * (0.07 - 0.05) + m4 * (0.04 - 0.08) + m6 * (0.02 - 0.09)) /
      (2 * m5 + m4 + m6);
  EXPECT_NEAR(m->displacement.z(), dz, 1e-12);
  EXPECT_NEAR(m->top_z, (m4 * 0.04 + m6 * 0.02) / (m4 + m6), 1e-12);
  EXPECT_NEAR(m->middle_z, (m5 * 0.09 + m5 * 0.07 + m4 * 0.04 + m6 * 0.02) / (2 * m5 + m4 + m6),
              1e-12);
  EXPECT_LT(m->top_z, m->middle_z);  // turned: the top layer lies under the slice's middle
  // A particle thrown out of the domain is parked far away (LostParticles): it is not counted.
  p.x[1] = p.y[1] = -1000.0;
  const auto without = s.moved(p, {0, 1, 0, 0, 0, 0});
  ASSERT_TRUE(without.has_value());
  EXPECT_EQ(without->particles, 3u);
  EXPECT_NEAR(without->displacement.y(), 0.20, 1e-12);
  EXPECT_NEAR(without->middle_z, (m5 * 0.09 + m4 * 0.04 + m6 * 0.02) / (m5 + m4 + m6), 1e-12);
  // Nothing in the box: no answer.
  EXPECT_FALSE(FurrowSlice(p, {kTilled}, {2, 3, 2, 3, 0, 1}).moved(p).has_value());
}
