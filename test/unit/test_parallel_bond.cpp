// A bonded pair breaks at the critical normal stress and at the critical shear stress, and
// no sooner (Potyondy & Cundall 2004).
#include <gtest/gtest.h>

#include <cmath>

#include "agri_machine_stack/dem/parallel_bond.hpp"
#include "agri_machine_stack/dem/species.hpp"

using namespace agri_machine_stack::dem;

namespace {
BondParameters params() {
  BondParameters p;
  p.normal_stiffness = 2e9;
  p.shear_stiffness = 1e9;
  p.critical_normal = 2e5;
  p.critical_shear = 3e5;
  p.radius_ratio = 0.8;
  return p;
}
}  // namespace

TEST(ParallelBond, BreaksInTensionAtTheCriticalNormalStress) {
  const ParallelBond b(params(), 0.005, 0.005);
  EXPECT_NEAR(b.area(), M_PI * 0.004 * 0.004, 1e-15);
  BondState s;
  // Pulled apart at 1 mm/s: sigma = k_n * extension, so it breaks at sigma_c / k_n = 0.1 mm.
  const double v = 1e-3, dt = 1e-4;
  BondKinematics k{Vec3::UnitX(), Vec3(v, 0, 0), Vec3::Zero()};
  double extension = 0.0;
  while (b.update(s, k, dt)) {
    extension += v * dt;
    EXPECT_LE(b.normalStress(s), 2e5 * (1 + 1e-12));  // never above the strength while intact
    ASSERT_LT(extension, 1e-3);
  }
  extension += v * dt;
  EXPECT_NEAR(extension, 2e5 / 2e9, 1.5 * v * dt);  // within one step
  EXPECT_TRUE(s.broken);
  EXPECT_TRUE(s.broke_in_tension);
  EXPECT_FALSE(b.update(s, k, dt));  // irreversible
}

TEST(ParallelBond, BreaksInShearAtTheCriticalShearStress) {
  const ParallelBond b(params(), 0.005, 0.006);
  BondState s;
  const double v = 1e-3, dt = 1e-4;
  BondKinematics k{Vec3::UnitX(), Vec3(0, v, 0), Vec3::Zero()};
  double slide = 0.0;
  while (b.update(s, k, dt)) {
    slide += v * dt;
    EXPECT_LE(b.shearStress(s), 3e5 * (1 + 1e-12));  // no sooner
  }
  slide += v * dt;
  EXPECT_NEAR(slide, 3e5 / 1e9, 1.5 * v * dt);  // tau = k_s * slide, within one step
  EXPECT_FALSE(s.broke_in_tension);
}

TEST(ParallelBond, CompressionDoesNotBreakInTensionAndBendingAddsStress) {
  const ParallelBond b(params(), 0.005, 0.005);
  BondState s;
  BondKinematics push{Vec3::UnitX(), Vec3(-1e-3, 0, 0), Vec3::Zero()};
  for (int i = 0; i < 5000; ++i) ASSERT_TRUE(b.update(s, push, 1e-4));  // 0.5 mm of compression
  EXPECT_GT(s.normal_force, 0.0);
  BondState bend;
  BondKinematics rot{Vec3::UnitX(), Vec3::Zero(), Vec3(0, 0.1, 0)};
  b.update(bend, rot, 1e-3);
  // sigma = |M_t| R_b / I with M_t = k_n I w dt: = k_n R_b w dt.
  EXPECT_NEAR(b.normalStress(bend), 2e9 * 0.004 * 0.1 * 1e-3, 1e-6);
  EXPECT_THROW(ParallelBond(BondParameters{0, 1, 1, 1, 1}, 0.005, 0.005), DemError);
}

#include "agri_machine_stack/dem/simulation.hpp"

TEST(ParallelBond, BondedClodsInASimulationAndTheirClusters) {
  MaterialTable m;
  const int s = m.addSpecies({"soil", 1280.0, 6e7, 0.38});
  m.setInteraction(s, s, {0.6, 0.5, 0.0});
  SimulationOptions o;
  o.gravity = Vec3::Zero();
  Simulation sim(m, o);
  // Two clods of 3 touching particles, 5 cm apart, flying apart at 0.2 m/s each.
  for (int c = 0; c < 2; ++c) {
    for (int k = 0; k < 3; ++k) {
      sim.particles().add(Vec3(0.05 * c + 0.01 * k, 0, 0), 0.005, 1280.0, s, Vec3(c ? 0.2 : -0.2, 0, 0));
    }
  }
  EXPECT_EQ(sim.bondTouching(s, params(), 1e-6), 4u);
  sim.initialise();
  sim.run(2000);
  EXPECT_EQ(sim.brokenBonds(), 0u);  // rigid translation loads no bond
  const auto cl = sim.clusters();
  EXPECT_EQ(cl[0], cl[2]);
  EXPECT_EQ(cl[3], cl[5]);
  EXPECT_NE(cl[0], cl[3]);
  // Pull the end particle of clod 1 away fast: its bond breaks in tension, the clod splits.
  sim.particles().setVelocity(5, Vec3(3.0, 0, 0));
  sim.run(4000);
  EXPECT_GE(sim.brokenBonds(), 1u);
  const auto after = sim.clusters();
  EXPECT_NE(after[5], after[3]);
  EXPECT_EQ(after[0], after[2]);
}
