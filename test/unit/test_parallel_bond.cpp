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

TEST(ParallelBond, ABondOfAGivenRadiusHasItsCylinder) {
  // R_b = 3 mm: A = pi 9e-6 = 2.827e-5 m^2, J = pi (3e-3)^4 / 2 = 1.272e-10 m^4.
  const ParallelBond b = ParallelBond::ofRadius(params(), 0.003);
  EXPECT_DOUBLE_EQ(b.radius(), 0.003);
  EXPECT_NEAR(b.area(), 2.8274e-5, 1e-9);
  EXPECT_NEAR(b.polarMoment(), 1.2723e-10, 1e-14);
  // k_n A = 2e9 x 2.827e-5 = 5.655e4 N/m; R_b / I = 3e-3 / 6.362e-11 = 4.716e7 m^-3.
  EXPECT_NEAR(b.constants().kn_area, 5.6549e4, 1.0);
  EXPECT_NEAR(b.constants().rb_over_inertia, 4.7157e7, 1e3);
  // The same bond as the one made from its particles: R_b = 0.8 x min(3.75, 5) mm = 3 mm.
  const ParallelBond c(params(), 0.00375, 0.005);
  EXPECT_NEAR(c.radius(), 0.003, 1e-15);
  EXPECT_NEAR(c.constants().kn_area, b.constants().kn_area, 1e-9);
  EXPECT_THROW(ParallelBond::ofRadius(params(), 0.0), DemError);
  BondParameters bad = params();
  bad.critical_shear = -1.0;
  EXPECT_THROW(ParallelBond::ofRadius(bad, 0.003), DemError);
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

TEST(ParallelBond, TheMomentContributionFactorScalesTheMomentsInTheStresses) {
  // Bent at w = 0.1 rad/s: M_t = k_n I w t, so sigma = beta k_n R_b w t, and the bond breaks
  // when that reaches sigma_c: t = sigma_c / (beta k_n R_b w) = 2e5 / (beta 2e9 x 0.004 x 0.1)
  // = 0.25 s / beta. Twisted at the same rate: tau = beta k_s R_b w t (M_n = k_s J w t),
  // t = 3e5 / (beta 1e9 x 0.004 x 0.1) = 0.75 s / beta.
  const double dt = 1e-4;
  auto timeToBreak = [&](double beta, const Vec3& w) {
    BondParameters p = params();
    p.moment_contribution = beta;
    const ParallelBond b(p, 0.005, 0.005);
    BondState s;
    const BondKinematics k{Vec3::UnitX(), Vec3::Zero(), w};
    double t = 0.0;
    while (b.update(s, k, dt) && t < 10.0) t += dt;
    return std::make_pair(t + dt, s.broke_in_tension);
  };
  const Vec3 bend(0, 0.1, 0), twist(0.1, 0, 0);
  EXPECT_NEAR(timeToBreak(1.0, bend).first, 0.25, 1.5 * dt);
  EXPECT_NEAR(timeToBreak(0.5, bend).first, 0.5, 1.5 * dt);
  EXPECT_TRUE(timeToBreak(0.5, bend).second);
  EXPECT_NEAR(timeToBreak(1.0, twist).first, 0.75, 1.5 * dt);
  EXPECT_NEAR(timeToBreak(0.25, twist).first, 3.0, 1.5 * dt);
  EXPECT_FALSE(timeToBreak(0.25, twist).second);
  // beta = 0: the moments are carried (the bond still resists the rotation) but never break it.
  EXPECT_GT(timeToBreak(0.0, bend).first, 10.0);
  BondParameters none = params();
  none.moment_contribution = 0.0;
  const ParallelBond b(none, 0.005, 0.005);
  BondState s;
  b.update(s, BondKinematics{Vec3::UnitX(), Vec3::Zero(), bend}, 1e-3);
  EXPECT_GT(s.bend_moment.norm(), 0.0);
  EXPECT_EQ(b.normalStress(s), 0.0);
  // Outside [0, 1] it is refused, here and by the material table, naming the key.
  for (double bad : {-0.1, 1.5, std::nan("")}) {
    BondParameters q = params();
    q.moment_contribution = bad;
    EXPECT_THROW(ParallelBond(q, 0.005, 0.005), DemError);
    MaterialTable m;
    const int a = m.addSpecies({"soil", 1280.0, 6e7, 0.38});
    m.setInteraction(a, a, {0.6, 0.5, 0.0});
    m.finalise();
    BondSpec spec{q, 1e-6};
    try {
      m.setBond(a, a, spec);
      ADD_FAILURE() << bad;
    } catch (const DemError& e) {
      EXPECT_NE(std::string(e.what()).find("moment_contribution"), std::string::npos);
    }
  }
}

#include <memory>

#include "agri_machine_stack/dem/simulation.hpp"

namespace {
/// A simulation of one soil species (index 0) without gravity.
std::unique_ptr<Simulation> weightlessSoil() {
  MaterialTable m;
  const int s = m.addSpecies({"soil", 1280.0, 6e7, 0.38});
  m.setInteraction(s, s, {0.6, 0.5, 0.0});
  SimulationOptions o;
  o.gravity = Vec3::Zero();
  return std::make_unique<Simulation>(m, o);
}
}  // namespace

TEST(ParallelBond, BondedClodsInASimulationAndTheirClusters) {
  const auto owner = weightlessSoil();
  Simulation& sim = *owner;
  const int s = 0;
  // Two clods of 3 touching particles, 5 cm apart, flying apart at 0.2 m/s each.
  for (int c = 0; c < 2; ++c) {
    for (int k = 0; k < 3; ++k) {
      sim.particles().add(Vec3(0.05 * c + 0.01 * k, 0, 0), 0.005, 1280.0, s,
                          Vec3(c ? 0.2 : -0.2, 0, 0));
    }
  }
  EXPECT_EQ(sim.bondTouching(s, params(), 1e-6), 4u);
  sim.initialise();
  sim.run(2000);
  EXPECT_EQ(sim.topology().brokenBonds(), 0u);  // rigid translation loads no bond
  const auto cl = sim.topology().clusters(sim.particles().size());
  EXPECT_EQ(cl[0], cl[2]);
  EXPECT_EQ(cl[3], cl[5]);
  EXPECT_NE(cl[0], cl[3]);
  // Pull the end particle of clod 1 away fast: its bond breaks in tension, the clod splits.
  sim.particles().setVelocity(5, Vec3(3.0, 0, 0));
  sim.run(4000);
  EXPECT_GE(sim.topology().brokenBonds(), 1u);
  const auto after = sim.topology().clusters(sim.particles().size());
  EXPECT_NE(after[5], after[3]);
  EXPECT_EQ(after[0], after[2]);
}

TEST(ParallelBond, EachParticleListsItsIntactBondsInBondOrder) {
  // The bond pass runs over this list and adds each particle's bond loads from it. A chain
  // 0-1-2 and a bond 3-0 added last, whose i end is 0 (a bond's i is its lower index):
  // particle 0 is the i end of bonds 0 and 2, particle 1 the j end of bond 0 and the i end of
  // bond 1.
  MaterialTable m;
  const int s = m.addSpecies({"soil", 1280.0, 6e7, 0.38});
  m.setInteraction(s, s, {0.6, 0.5, 0.0});
  Simulation sim(m, SimulationOptions{});
  for (int k = 0; k < 4; ++k) sim.particles().add(Vec3(0.01 * k, 0, 0), 0.005, 1280.0, s);
  sim.addBond(0, 1, params());
  sim.addBond(1, 2, params());
  sim.addBond(3, 0, params());
  const auto& of = sim.topology().intactBonds(4);
  EXPECT_EQ(of.bonds, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(of.start, (std::vector<uint32_t>{0, 2, 4, 5, 6}));
  // Entries 2 r + side: 0 = bond 0's i, 5 = bond 2's j, ...
  EXPECT_EQ(of.list, (std::vector<uint32_t>{0, 4, 1, 2, 3, 5}));
  // A bond added afterwards is listed too.
  sim.addBond(2, 3, params());
  const auto& again = sim.topology().intactBonds(4);
  EXPECT_EQ(again.bonds, (std::vector<uint32_t>{0, 1, 2, 3}));
  EXPECT_EQ(again.start, (std::vector<uint32_t>{0, 2, 4, 6, 8}));
  EXPECT_EQ(again.list, (std::vector<uint32_t>{0, 4, 1, 2, 3, 6, 5, 7}));
}

TEST(ParallelBond, ABrokenBondLeavesTheListAtTheNextNeighbourBuild) {
  // Two particles 1 mm apart on bond 0 (0-1), a third 0.1 m away on bond 1 (1-2, strong).
  // Particle 0 flies off at 2 m/s: bond 0 breaks in tension within a few steps. It stays
  // listed (its state says broken, and it adds nothing) until the neighbour list is built
  // again; from then on the list holds bond 1 alone, r = 0 for both its ends.
  const auto owner = weightlessSoil();
  Simulation& sim = *owner;
  const int s = 0;
  sim.particles().add(Vec3(0.0, 0, 0), 0.005, 1280.0, s);
  sim.particles().add(Vec3(0.011, 0, 0), 0.005, 1280.0, s);
  sim.particles().add(Vec3(0.021, 0, 0), 0.005, 1280.0, s);
  BondParameters weak = params(), strong = params();
  weak.critical_normal = weak.critical_shear = 1e3;
  strong.critical_normal = strong.critical_shear = 1e12;
  sim.addBond(0, 1, weak);
  sim.addBond(1, 2, strong);
  sim.initialise();
  sim.particles().setVelocity(0, Vec3(-2.0, 0, 0));
  long steps = 0;
  while (sim.topology().brokenBonds() == 0 && steps < 1000) {
    sim.run(1);
    ++steps;
  }
  ASSERT_EQ(sim.topology().brokenBonds(), 1u) << "after " << steps << " steps";
  EXPECT_TRUE(sim.topology().bondStates()[0].broken);
  const long builds = sim.neighbors().builds();
  sim.run(1);
  if (sim.neighbors().builds() == builds) {
    EXPECT_EQ(sim.topology().intactBonds(3).bonds, (std::vector<uint32_t>{0, 1}));
  }
  while (sim.neighbors().builds() == builds && steps < 100000) {
    sim.run(1);
    ++steps;
  }
  sim.run(1);  // the step after the build lists the bonds anew
  const auto& of = sim.topology().intactBonds(3);
  EXPECT_EQ(of.bonds, (std::vector<uint32_t>{1}));
  EXPECT_EQ(of.start, (std::vector<uint32_t>{0, 0, 1, 2}));
  EXPECT_EQ(of.list, (std::vector<uint32_t>{0, 1}));
}

TEST(ParallelBond, MaterialTableBondsSpeciesPairsWithTheirOwnParameters) {
  MaterialTable m;
  const int a = m.addSpecies({"tilled", 1280.0, 6e7, 0.38});
  const int b = m.addSpecies({"pan", 1500.0, 1e8, 0.3});
  const int c = m.addSpecies({"straw", 241.0, 1e6, 0.4});
  for (int i : {a, b, c}) {
    for (int j : {a, b, c}) m.setInteraction(i, j, {0.6, 0.5, 0.0});
  }
  m.finalise();
  EXPECT_FALSE(m.hasBonds());
  BondSpec weak{params(), 1e-6}, strong{params(), 1e-6};
  strong.params.critical_normal = 9e5;
  m.setBond(a, a, weak);
  m.setBond(a, b, strong);
  ASSERT_TRUE(m.hasBonds());
  EXPECT_EQ(m.bond(b, a)->params.critical_normal, 9e5);  // symmetric
  EXPECT_EQ(m.bond(b, b), nullptr);
  EXPECT_EQ(m.bond(a, c), nullptr);
  // Bad values are refused naming the pair and the field, NaN included.
  BondSpec bad = weak;
  bad.params.critical_shear = -1.0;
  try {
    m.setBond(a, c, bad);
    FAIL();
  } catch (const DemError& e) {
    EXPECT_NE(std::string(e.what()).find("bond tilled-straw: critical_shear must be > 0"),
              std::string::npos)
        << e.what();
  }
  bad = weak;
  bad.params.normal_stiffness = std::nan("");
  EXPECT_THROW(m.setBond(a, a, bad), DemError);
  bad = weak;
  bad.gap = -1e-3;
  EXPECT_THROW(m.setBond(a, a, bad), DemError);
  EXPECT_THROW(m.scaleBondStrengths(0.0), DemError);
  // A row of tilled, tilled, pan, pan, straw touching: bonds t-t and t-p only (p-p and any
  // straw pair are not bonded), each with its pair's parameters.
  SimulationOptions o;
  o.gravity = Vec3::Zero();
  Simulation sim(m, o);
  const int row[] = {a, a, b, b, c};
  for (int k = 0; k < 5; ++k) sim.particles().add(Vec3(0.01 * k, 0, 0), 0.005, 1000.0, row[k]);
  EXPECT_EQ(sim.bondTouching(), 2u);
  ASSERT_EQ(sim.topology().bondCount(), 2u);
  double strengths = 0;
  for (size_t q = 0; q < 2; ++q) strengths += sim.topology().bond(q).parameters().critical_normal;
  EXPECT_EQ(strengths, params().critical_normal + 9e5);
  // The bond's period 2 pi sqrt(m / (k_n A)): m = 1000 x 4/3 pi (5 mm)^3 = 5.236e-4 kg,
  // A = pi (0.8 x 5 mm)^2 = 5.027e-5 m^2, k_n A = 2e9 x A = 1.005e5 N/m -> 4.535e-4 s.
  EXPECT_NEAR(sim.topology().shortestBondPeriod(sim.particles()), 4.535e-4, 1e-6);
  m.scaleBondStrengths(2.0);
  EXPECT_EQ(m.bond(a, a)->params.critical_normal, 2 * params().critical_normal);
  EXPECT_EQ(m.bond(a, a)->params.normal_stiffness, params().normal_stiffness);
  // The tensile side apart: normal x 0.25, shear x 3, from the x 2 above.
  const double shear2 = m.bond(a, a)->params.critical_shear;
  m.scaleBondStrengths(0.25, 3.0);
  EXPECT_EQ(m.bond(a, a)->params.critical_normal, 0.5 * params().critical_normal);
  EXPECT_EQ(m.bond(a, a)->params.critical_shear, 3 * shear2);
  EXPECT_THROW(m.scaleBondStrengths(1.0, -1.0), DemError);
  EXPECT_THROW(m.scaleBondStrengths(std::nan(""), 1.0), DemError);
  m.clearBonds();
  EXPECT_FALSE(m.hasBonds());
}
