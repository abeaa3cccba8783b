// NeighborList: the pairs within reach against a brute-force search, in a compact bed and with
// soil thrown far out of the bin (where the grid is capped to the bulk of the particles); the
// same list and carried history on any thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <memory>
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

TEST(NeighborList, TheSameListAndHistoryOnAnyThreadCount) {
  Particles p = bed(3000, 3);
  auto build = [&](int threads) {
    omp_set_num_threads(threads);
    auto nl = std::make_unique<NeighborList>(0.001);
    nl->build(p);
    // A history on every third pair (set by hand, as a contact would), then the bed moves a
    // little and the list is built again: each history goes to the same pair.
    for (size_t k = 0; k < nl->pairs().size(); k += 3) nl->shear(k) = Vec3(1e-6 * k, 0, 0);
    return nl;
  };
  auto one = build(1), two = build(2);
  ASSERT_EQ(one->pairs(), two->pairs());
  // The build's own arrays too: the cell order (the particle reordering follows it) and the
  // positions it keeps for the displacement check.
  EXPECT_EQ(one->cellOrder(), two->cellOrder());
  EXPECT_EQ(one->x0(), p.x);
  EXPECT_EQ(two->z0(), p.z);
  Particles before = p;
  for (size_t i = 0; i < p.size(); ++i) p.z[i] += 2e-4 * std::sin(static_cast<double>(i));
  omp_set_num_threads(1);
  one->build(p);
  omp_set_num_threads(2);
  two->build(p);
  ASSERT_EQ(one->pairs(), two->pairs());
  const std::set<std::pair<uint32_t, uint32_t>> want(one->pairs().begin(), one->pairs().end());
  EXPECT_EQ(want, bruteForce(p, 0.001));
  // Each remaining pair carries the value set on it: 1e-6 times its index in the first list.
  NeighborList first(0.001);
  first.build(before);
  size_t carried = 0;
  for (size_t k = 0; k < one->pairs().size(); ++k) {
    EXPECT_EQ(one->shears()[k], two->shears()[k]) << k;
    const long old = first.find(one->pairs()[k].first, one->pairs()[k].second);
    const bool had = old >= 0 && old % 3 == 0 && old > 0;
    if (had) {
      EXPECT_EQ(one->shears()[k].x(), 1e-6 * old) << k;
      ++carried;
    } else if (old != 0) {
      EXPECT_TRUE(one->shears()[k].isZero(0.0)) << k;
    }
  }
  EXPECT_GT(carried, 1000u) << "the test needs pairs that keep their history";
}
