// bondCriticalStep: the bonded network's stable step, from hand-worked numbers, and checked
// against the integrator itself: a bonded pair rings steadily just below the step and blows
// up just above it.
#include <gtest/gtest.h>

#include <cmath>

#include "agri_machine_stack/dem/bond_step.hpp"
#include "agri_machine_stack/dem/simulation.hpp"

using namespace agri_machine_stack::dem;

namespace {
// Soil spheres of r = 5 mm, 2000 kg/m^3: m = 2000 x 4/3 pi (5 mm)^3 = 1.0472e-3 kg.
// Bonds k_n = 4e8 N/m^3, k_s = 2e8 N/m^3, radius ratio 1: A = pi (5 mm)^2 = 7.854e-5 m^2,
// k_s A = 1.5708e4 N/m. The shear mode of a pair moves both centres and turns both spheres:
// 1/m + 1/m + r^2/I + r^2/I = (2 + 2 x 2.5) / m = 7 / m, so
// omega^2 = 1.5708e4 x 7 / 1.0472e-3 = 1.0500e8 s^-2 (normal: 4e8 x 7.854e-5 x 2 / m = 6.0e7).
constexpr double kPairStep = 1.9518e-4;   // 2 / sqrt(1.0500e8)
constexpr double kChainStep = 1.3801e-4;  // the middle sphere of three: 2 / sqrt(2 x 1.0500e8)

MaterialTable soil() {
  MaterialTable m;
  const int s = m.addSpecies({"tilled", 2000.0, 1e6, 0.3});
  m.setInteraction(s, s, {0.5, 0.5, 0.0});
  m.finalise();
  BondSpec b;
  b.params.normal_stiffness = 4e8;
  b.params.shear_stiffness = 2e8;
  b.params.critical_normal = 1e12;  // never breaks here
  b.params.critical_shear = 1e12;
  b.params.radius_ratio = 1.0;
  b.gap = 2e-4;
  m.setBond(s, s, b);
  return m;
}

// A pair 0.1 mm apart (no contact force), bonded, the two spheres sliding past each other at
// +-1 mm/s: the shear mode rings. Returns the largest speed over 2000 steps of dt.
double ringPair(double dt) {
  SimulationOptions o;
  o.gravity = Vec3::Zero();
  o.dt = dt;
  Simulation sim(soil(), o);
  sim.particles().add(Vec3(0, 0, 0), 0.005, 2000.0, 0);
  sim.particles().add(Vec3(0.0101, 0, 0), 0.005, 2000.0, 0);
  EXPECT_EQ(sim.bondTouching(), 1u);
  sim.particles().vy[0] = 1e-3;
  sim.particles().vy[1] = -1e-3;
  sim.initialise();
  double fastest = 0.0;
  for (int k = 0; k < 2000; ++k) {
    sim.step();
    for (size_t i = 0; i < 2; ++i) {
      const auto& p = sim.particles();
      fastest = std::max(fastest, std::hypot(p.vx[i], p.vy[i], p.vz[i]));
    }
    if (!(fastest < 1.0)) break;  // blown up
  }
  return fastest;
}
}  // namespace

TEST(BondStep, PairAndChainFromTheFastestBondMode) {
  SimulationOptions o;
  o.gravity = Vec3::Zero();
  Simulation sim(soil(), o);
  EXPECT_TRUE(std::isinf(bondCriticalStep(sim)));  // no bonds yet
  sim.particles().add(Vec3(0, 0, 0), 0.005, 2000.0, 0);
  sim.particles().add(Vec3(0.0101, 0, 0), 0.005, 2000.0, 0);
  ASSERT_EQ(sim.bondTouching(), 1u);
  EXPECT_NEAR(bondCriticalStep(sim), kPairStep, 2e-4 * kPairStep);
  Simulation chain(soil(), o);
  for (int k = 0; k < 3; ++k) chain.particles().add(Vec3(0.0101 * k, 0, 0), 0.005, 2000.0, 0);
  ASSERT_EQ(chain.bondTouching(), 2u);
  EXPECT_NEAR(bondCriticalStep(chain), kChainStep, 2e-4 * kChainStep);
}

TEST(BondStep, TheIntegratorIsStableBelowTheStepAndBlowsUpAbove) {
  // The shear mode's amplitude: 1 mm/s each way. Below the step the speed stays near it (the
  // step's own error swells it a little); 10 % above it grows without bound.
  EXPECT_LT(ringPair(0.9 * kPairStep), 3e-3);
  EXPECT_GT(ringPair(1.1 * kPairStep), 1.0);
}
