// Particles: the arrays add() fills, and permute(), which the engine's cell reorder and the
// bed builders' digging use.
#include <gtest/gtest.h>

#include <cmath>

#include "agri_machine_stack/dem/particles.hpp"

using agri_machine_stack::dem::Particles;
using agri_machine_stack::dem::Vec3;

namespace {

// Four spheres of 1 cm radius at x = 0, 1, 2, 3 m, the k-th of density 1000 (k + 1).
Particles fourSpheres() {
  Particles p;
  for (int k = 0; k < 4; ++k) {
    p.add({double(k), 0.0, 0.0}, 0.01, 1000.0 * (k + 1), k, {0.0, double(k), 0.0});
    p.setSpin(static_cast<size_t>(k), {0.0, 0.0, 10.0 * k});
  }
  return p;
}

}  // namespace

TEST(Particles, AddGivesASolidSpheresMassAndInertia) {
  const Particles p = fourSpheres();
  // m = rho 4/3 pi r^3 = 1000 * 4.18879e-6 = 4.18879e-3 kg; I = 2/5 m r^2 = 1.67552e-7 kg m^2.
  EXPECT_NEAR(p.mass[0], 4.18879e-3, 1e-8);
  EXPECT_NEAR(1.0 / p.inv_inertia[0], 1.67552e-7, 1e-11);
  EXPECT_NEAR(p.mass[3], 4 * 4.18879e-3, 4e-8);
  EXPECT_EQ(p.id[2], 2u);
}

TEST(Particles, PermuteReordersEveryArrayAndTheIdsFollow) {
  Particles p = fourSpheres();
  p.permute({3, 1, 0, 2});
  ASSERT_EQ(p.size(), 4u);
  const double x[] = {3, 1, 0, 2};
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(p.x[k], x[k]);
    EXPECT_EQ(p.vy[k], x[k]);
    EXPECT_EQ(p.wz[k], 10.0 * x[k]);
    EXPECT_EQ(p.species[k], static_cast<int>(x[k]));
    EXPECT_EQ(p.id[k], static_cast<uint32_t>(x[k]));
    EXPECT_NEAR(p.mass[k], 4.18879e-3 * (x[k] + 1), 1e-7);
  }
}

TEST(Particles, PermuteWithASubsetDropsTheOthers) {
  Particles p = fourSpheres();
  p.permute({1, 3});
  ASSERT_EQ(p.size(), 2u);
  for (const auto* a : {&p.y, &p.z, &p.fx, &p.tz, &p.radius, &p.inv_mass}) EXPECT_EQ(a->size(), 2u);
  EXPECT_EQ(p.x[0], 1.0);
  EXPECT_EQ(p.x[1], 3.0);
  EXPECT_EQ(p.id[0], 1u);
  EXPECT_EQ(p.id[1], 3u);
  EXPECT_EQ(p.species[1], 3);
}

TEST(Particles, PermuteNumbersArraysFilledWithoutIds) {
  Particles p = fourSpheres();
  p.id.clear();  // as a reader that fills the arrays itself would leave them
  p.permute({2, 0});
  ASSERT_EQ(p.id.size(), 2u);
  EXPECT_EQ(p.id[0], 2u);
  EXPECT_EQ(p.id[1], 0u);
}
