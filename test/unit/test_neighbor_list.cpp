// NeighborList: the pairs within reach against a brute-force search, in a compact bed and with
// soil thrown far out of the bin (where the grid is capped to the bulk of the particles).
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "agri_machine_stack/dem/neighbor_list.hpp"
#include "agri_machine_stack/dem/species.hpp"

using namespace agri_machine_stack::dem;

namespace {
std::set<std::pair<uint32_t, uint32_t>> bruteForce(const Particles& p, double skin) {
  std::set<std::pair<uint32_t, uint32_t>> s;
  for (uint32_t i = 0; i < p.size(); ++i) {
    for (uint32_t j = i + 1; j < p.size(); ++j) {
      const double d = (p.position(i) - p.position(j)).norm();
      if (d < p.radius[i] + p.radius[j] + skin) s.insert({i, j});
    }
  }
  return s;
}

Particles bed(int n, unsigned seed) {
  Particles p;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(0.0, 0.3), y(0.0, 0.2), z(0.0, 0.1), r(0.0045, 0.0055);
  for (int k = 0; k < n; ++k) p.add(Vec3(x(rng), y(rng), z(rng)), r(rng), 1500.0, 0);
  return p;
}
}  // namespace

TEST(NeighborList, PairsOfACompactBed) {
  Particles p = bed(3000, 1);
  NeighborList nl(0.001);
  nl.build(p);
  const std::set<std::pair<uint32_t, uint32_t>> got(nl.pairs().begin(), nl.pairs().end());
  EXPECT_EQ(got, bruteForce(p, 0.001));
  EXPECT_EQ(nl.cappedBuilds(), 0);
}

TEST(NeighborList, SoilThrownFarOutOfTheBin) {
  Particles p = bed(3000, 2);
  // Thrown soil: a cluster 12 m behind the bin and 10 m up (pairs among themselves), and a
  // few grains just beyond the bed's edge but in reach of it.
  for (int k = 0; k < 10; ++k) p.add(Vec3(-11.7 + 0.009 * k, 0.1, 10.2), 0.005, 1500.0, 0);
  for (int k = 0; k < 5; ++k) p.add(Vec3(0.305 + 0.001 * k, 0.02 * k, 0.05), 0.005, 1500.0, 0);
  NeighborList nl(0.001);
  nl.build(p);
  EXPECT_EQ(nl.cappedBuilds(), 1);
  // The grid covers the bed, not the 12 x 10 m box: 3,015 particles, not millions of cells.
  EXPECT_LT(nl.cells(), 200000u);
  const std::set<std::pair<uint32_t, uint32_t>> got(nl.pairs().begin(), nl.pairs().end());
  const auto want = bruteForce(p, 0.001);
  EXPECT_EQ(got, want);
  // The far cluster's own pairs are found: neighbours 9 mm apart with radii 5 mm.
  EXPECT_TRUE(want.count({3000, 3001}));
}
