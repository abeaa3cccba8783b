#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <vector>

#include "agri_machine_stack/dem/materials_yaml.hpp"
#include "agri_machine_stack/dem/soil_bin.hpp"
#include "test_dir.hpp"

using namespace agri_machine_stack::dem;

namespace {
MaterialTable vrt() {
  return loadMaterials(std::string(AMS_SOURCE_DIR) + "/config/dem/materials_vrt.yaml");
}
}  // namespace

TEST(SoilBin, MaterialSetsOfSpec5Load) {
  const auto m = vrt();
  EXPECT_EQ(m.count(), 4u);
  const int t = m.index("tilled"), s = m.index("straw"), tool = m.index("tool");
  EXPECT_DOUBLE_EQ(m.species(t).shear_modulus, 6e7);
  EXPECT_DOUBLE_EQ(m.interaction(t, t).rolling_friction, 0.6);
  EXPECT_DOUBLE_EQ(m.interaction(s, tool).restitution, 0.3);
  for (const char* f : {"materials_plow.yaml", "materials_plant.yaml"}) {
    EXPECT_NO_THROW(loadMaterials(std::string(AMS_SOURCE_DIR) + "/config/dem/" + f));
  }
  // moment_contribution is optional: 1 (the moments count in full) where a file leaves it out,
  // and the VRT, CULT and PLANT soils set 0, their tension below their shear strength.
  const std::string no_beta = agri_test::tempDir() + "/no_beta.yaml";
  std::ofstream(no_beta) << "species:\n  soil: {density: 1000, shear_modulus: 1e6, poisson: 0.3}\n"
                            "interactions:\n  - {a: soil, b: soil, restitution: 0.5, friction: 0.5,"
                            " rolling_friction: 0.1}\n"
                            "bonds:\n  - {a: soil, b: soil, normal_stiffness: 1e9, shear_stiffness:"
                            " 5e8, critical_normal: 1e5, critical_shear: 1e5, radius_ratio: 1, gap:"
                            " 0.0005}\n";
  const MaterialTable plain = loadMaterials(no_beta);
  EXPECT_EQ(plain.bond(0, 0)->params.moment_contribution, 1.0);
  EXPECT_EQ(m.bond(t, t)->params.moment_contribution, 0.0);
  EXPECT_LT(m.bond(t, t)->params.critical_normal, m.bond(t, t)->params.critical_shear);
  for (const char* f : {"materials_cult.yaml", "materials_plant.yaml"}) {
    const MaterialTable clay = loadMaterials(std::string(AMS_SOURCE_DIR) + "/config/dem/" + f);
    const int ct = clay.index("tilled");
    EXPECT_EQ(clay.bond(ct, ct)->params.moment_contribution, 0.0) << f;
    EXPECT_LT(clay.bond(ct, ct)->params.critical_normal, clay.bond(ct, ct)->params.critical_shear)
        << f;
  }
  const std::string bad = agri_test::tempDir() + "/bad_materials.yaml";
  std::ofstream(bad) << "species:\n  soil: {density: 1000, poisson: 0.3}\ninteractions: []\n";
  try {
    loadMaterials(bad);
    FAIL();
  } catch (const DemError& e) {
    EXPECT_NE(std::string(e.what()).find("shear_modulus"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos);
  }
}

TEST(SoilBin, BedGenerationAndStrawMassPerArea) {
  Simulation sim(vrt(), SimulationOptions{});
  BedSpec b;
  b.length = 0.1;
  b.width = 0.1;
  b.tilled_depth = 0.03;
  b.pan_depth = 0.02;
  const auto info = generateBed(sim, b, 1, 2, 0);
  EXPECT_EQ(sim.walls().size(), 5u);
  EXPECT_GT(info.count, 50u);
  for (size_t i = 0; i < sim.particles().size(); ++i) {
    EXPECT_GE(sim.particles().radius[i], 0.0045);
    EXPECT_LE(sim.particles().radius[i], 0.0055);
  }
  // No two particles overlap at generation.
  for (size_t i = 0; i < sim.particles().size(); ++i) {
    for (size_t j = i + 1; j < sim.particles().size(); ++j) {
      const double d = (sim.particles().position(i) - sim.particles().position(j)).norm();
      ASSERT_GT(d, sim.particles().radius[i] + sim.particles().radius[j]);
    }
  }
  StrawSpec s;
  s.x1 = 0.1;
  s.y1 = 0.1;
  s.lengths = {0.05};
  const size_t n = layStraw(sim, s, 3);
  double mass = 0.0;
  for (const auto& c : sim.clumps()) mass += c.mass;
  EXPECT_GE(mass, 0.74962 * 0.01);
  EXPECT_LT(mass - sim.clumps().back().mass, 0.74962 * 0.01);  // stops as soon as it is reached
  EXPECT_EQ(n, sim.clumps().size());
  // Every straw member lies inside the bin.
  for (const auto& c : sim.clumps()) {
    for (uint32_t i : c.members) {
      EXPECT_GE(sim.particles().x[i], 0.004 - 1e-12);
      EXPECT_LE(sim.particles().y[i], 0.1 - 0.004 + 1e-12);
    }
  }
  sim.initialise();
  sim.run(200);  // starts without a blow-up
}

TEST(SoilBin, HeightmapBoxesAndClodsByHand) {
  MaterialTable m = vrt();
  Simulation sim(m, SimulationOptions{});
  sim.particles().add(Vec3(0.004, 0.005, 0.02), 0.005, 1280, 1);
  sim.particles().add(Vec3(0.006, 0.004, 0.05), 0.004, 1280, 1);  // over the same probe, higher
  sim.particles().add(Vec3(0.015, 0.005, 0.01), 0.005, 1280, 1);
  const auto h = surfaceHeightmap(sim, 0, 0.03, 0, 0.01, 0.01, {1});
  ASSERT_EQ(h.nx, 3);
  // Probe through (0.005, 0.005): the second sphere, 1.414 mm off its centre, is met at
  // 0.05 + sqrt(0.004^2 - 2e-6) = 0.05 + sqrt(1.4e-5) (the first at 0.02 + sqrt(2.4e-5)).
  EXPECT_NEAR(h.height[0], 0.05 + std::sqrt(1.4e-5), 1e-12);
  EXPECT_NEAR(h.height[1], 0.015, 1e-12);  // straight over the third's centre
  EXPECT_TRUE(h.valid[2]);  // no sphere under (0.025, 0.005): the probe meets the floor
  EXPECT_DOUBLE_EQ(h.height[2], 0.0);
  // A probe ball of radius 2 mm touches the second sphere where their centres are 6 mm apart:
  // its centre sqrt(0.006^2 - 2e-6) above the sphere's, its lowest point 2 mm lower.
  const auto hp = surfaceHeightmap(sim, 0, 0.03, 0, 0.01, 0.01, {1}, 1e300, 0.002);
  EXPECT_NEAR(hp.height[0], 0.05 + std::sqrt(3.4e-5) - 0.002, 1e-12);
  // The third sphere reaches the probe through (0.025, 0.005) at 10 mm: 0.01 + sqrt(0.007^2 -
  // 0.01^2) has no real root, so that probe still meets the floor; the first reaches cell 1's probe
  // (11 mm away) neither.
  EXPECT_DOUBLE_EQ(hp.height[2], 0.0);
  EXPECT_NEAR(hp.height[1], 0.01 + 0.005, 1e-12);
  EXPECT_THROW(surfaceHeightmap(sim, 0, 0.03, 0, 0.01, 0.0, {1}), DemError);
  EXPECT_THROW(surfaceHeightmap(sim, 0, 0.03, 0, 0.01, 0.01, {1}, 1e300, -0.001), DemError);
  sim.addBond(0, 2, BondParameters{});
  std::vector<double> d, mass;
  clodSizes(sim, {1}, d, mass);
  ASSERT_EQ(d.size(), 2u);  // particles 0 and 2 bonded, 1 alone
  const double v = 4.0 / 3.0 * M_PI * (2 * std::pow(0.005, 3));
  EXPECT_NEAR(std::max(d[0], d[1]), std::cbrt(6 * v / M_PI), 1e-12);
  sim.addClump(strawChain(0.048, 0.008, 9), std::vector<double>(9, 0.004), 241, 3);
  const auto in = strawInBox(sim, {-0.1, 0.1, -0.1, 0.1, -1, 1});
  EXPECT_EQ(in.first, 1u);
  const std::string vtk = agri_test::tempDir() + "/f.vtk";
  writeVtk(sim, vtk);
  std::ifstream f(vtk);
  std::string first;
  std::getline(f, first);
  EXPECT_EQ(first, "# vtk DataFile Version 3.0");
}

namespace {
/// A 0.2 x 0.1 m bin with its five steel walls (floor, x = 0, x = 0.2, y = 0, y = 0.1), no
/// gravity, and two 5 mm soil spheres at x = `x` heading along x at `vx`: one at half a 20 mm
/// sill's height (z = 10 mm), one 30 mm up, above it.
struct SillBin {
  MaterialTable m = vrt();
  std::unique_ptr<Simulation> sim;
  int steel = 0;
  SillBin(double x, double vx) {
    SimulationOptions o;
    o.gravity = Vec3::Zero();
    sim = std::make_unique<Simulation>(m, o);
    const int soil = m.index("tilled");
    steel = m.index("tool");
    sim->addWall({Vec3::Zero(), Vec3::UnitZ(), steel, Vec3::Zero()});
    sim->addWall({Vec3::Zero(), Vec3::UnitX(), steel, Vec3::Zero()});
    sim->addWall({Vec3(0.2, 0, 0), -Vec3::UnitX(), steel, Vec3::Zero()});
    sim->addWall({Vec3::Zero(), Vec3::UnitY(), steel, Vec3::Zero()});
    sim->addWall({Vec3(0, 0.1, 0), -Vec3::UnitY(), steel, Vec3::Zero()});
    for (double z : {0.01, 0.03})
      sim->particles().add(Vec3(x, 0.05, z), 0.005, 1280.0, soil, Vec3(vx, 0, 0));
  }
};
}  // namespace

TEST(SoilBin, TheOpenEntryKeepsASillThatHoldsTheSoilBelowIt) {
  // The two spheres head out through the start (x = 0) at 1 m/s.
  SillBin bin(0.02, -1.0);
  Simulation& sim = *bin.sim;
  const MaterialTable& m = bin.m;
  const int steel = bin.steel;
  const double r = 0.005;
  const auto sill = openEntry(sim, 0.1, 0.02, steel);
  ASSERT_NE(sill, nullptr);
  ASSERT_EQ(sim.walls().size(), 5u);  // the walls keep their indices
  EXPECT_DOUBLE_EQ(sim.walls()[1].point.x(), -1e3);
  EXPECT_DOUBLE_EQ(sim.walls()[2].point.x(), 0.2);  // the far end stays
  ASSERT_EQ(sim.tools().size(), 1u);
  Vec3 lo, hi;
  sill->worldBounds(lo, hi);
  EXPECT_NEAR(lo.x(), 0.0, 1e-12);
  EXPECT_NEAR(hi.x(), 0.0, 1e-12);
  EXPECT_NEAR(hi.y(), 0.1, 1e-12);
  EXPECT_NEAR(hi.z(), 0.02, 1e-12);
  sim.initialise();
  // 40 mm of travel at 1 m/s: the first reaches the sill after 15 mm and bounces back in;
  // the second passes over it and leaves the bin.
  sim.run(static_cast<long>(std::ceil(0.04 / sim.dt())));
  const Particles& p = sim.particles();
  const size_t low = p.z[0] < p.z[1] ? 0 : 1, high = 1 - low;  // sorted by cell: find them
  EXPECT_NEAR(p.z[low], 0.01, 1e-9);
  EXPECT_GT(p.x[low], r);
  EXPECT_GT(p.vx[low], 0.0);
  EXPECT_LT(p.x[high], -r);
  EXPECT_DOUBLE_EQ(p.vx[high], -1.0);  // it met nothing on its way
  // No sill where the tool reaches the floor: only the end wall goes.
  Simulation open(m, SimulationOptions());
  open.addWall({Vec3::Zero(), Vec3::UnitX(), steel, Vec3::Zero()});
  EXPECT_EQ(openEntry(open, 0.1, 0.0, steel), nullptr);
  EXPECT_TRUE(open.tools().empty());
  EXPECT_DOUBLE_EQ(open.walls()[0].point.x(), -1e3);
}

TEST(SoilBin, TheOpenExitKeepsASillAtTheFarEnd) {
  // The two spheres head out through the far end (x = 0.2) at 1 m/s.
  SillBin bin(0.18, 1.0);
  Simulation& sim = *bin.sim;
  const double r = 0.005;
  const auto sill = openExit(sim, 0.2, 0.1, 0.02, bin.steel);
  ASSERT_NE(sill, nullptr);
  EXPECT_DOUBLE_EQ(sim.walls()[1].point.x(), 0.0);  // the start stays
  EXPECT_DOUBLE_EQ(sim.walls()[2].point.x(), 0.2 + 1e3);
  Vec3 lo, hi;
  sill->worldBounds(lo, hi);
  EXPECT_NEAR(lo.x(), 0.2, 1e-12);
  EXPECT_NEAR(hi.x(), 0.2, 1e-12);
  EXPECT_NEAR(hi.z(), 0.02, 1e-12);
  sim.initialise();
  sim.run(static_cast<long>(std::ceil(0.04 / sim.dt())));
  const Particles& p = sim.particles();
  const size_t low = p.z[0] < p.z[1] ? 0 : 1, high = 1 - low;
  EXPECT_LT(p.x[low], 0.2 - r);  // bounced back in off the sill
  EXPECT_LT(p.vx[low], 0.0);
  EXPECT_GT(p.x[high], 0.2 + r);  // over it and out
  EXPECT_DOUBLE_EQ(p.vx[high], 1.0);
}

TEST(SoilBin, DigOutRemovesWhatLiesInTheRegionAndKeepsTheRest) {
  // A row of ten 5 mm spheres 12 mm apart along x (x = 0.006 .. 0.114), two of them heavier:
  // the box x in [0.035, 0.07) holds the three at x = 0.042, 0.054 and 0.066.
  const MaterialTable m = vrt();
  SimulationOptions o;
  o.gravity = Vec3::Zero();
  Simulation sim(m, o);
  const int soil = m.index("tilled");
  for (int k = 0; k < 10; ++k)
    sim.particles().add(Vec3(0.006 + 0.012 * k, 0.05, 0.01), 0.005, k < 2 ? 2600.0 : 1300.0, soil,
                        Vec3(0.1 * k, 0, 0));
  sim.initialise();
  EXPECT_EQ(digOut(sim, {0.035, 0.07, 0.0, 0.1, 0.0, 0.1}), 3u);
  const Particles& p = sim.particles();
  ASSERT_EQ(p.size(), 7u);
  // Numbered anew, 0 to 6 (in the order they were held in, which the engine sorts by cell);
  // each kept its velocity (the seventh, at x = 0.078, 0.6 m/s), the first two their double
  // mass.
  auto at = [&](double x) {
    for (size_t i = 0; i < p.size(); ++i)
      if (std::abs(p.x[i] - x) < 1e-9) return i;
    ADD_FAILURE() << "no sphere at x = " << x;
    return size_t{0};
  };
  for (size_t i = 0; i < p.size(); ++i) EXPECT_TRUE(p.x[i] < 0.035 || p.x[i] >= 0.07) << p.x[i];
  std::vector<uint32_t> ids(p.id.begin(), p.id.end());
  std::sort(ids.begin(), ids.end());
  for (uint32_t k = 0; k < 7; ++k) EXPECT_EQ(ids[k], k);
  EXPECT_NEAR(p.vx[at(0.078)], 0.6, 1e-12);
  EXPECT_NEAR(p.mass[at(0.006)] / p.mass[at(0.078)], 2.0, 1e-12);
  EXPECT_EQ(digOut(sim, {0.035, 0.07, 0.0, 0.1, 0.0, 0.1}), 0u);  // nothing left there
  // Bonds index particles: a bonded bed cannot be dug.
  sim.bondTouching(soil, BondParameters(), 0.005);
  ASSERT_GT(sim.topology().bondCount(), 0u);
  EXPECT_THROW(digOut(sim, {0.0, 0.02, 0.0, 0.1, 0.0, 0.1}), DemError);
}

TEST(SoilBin, TheMeanHeightLeavesInvalidCellsOut) {
  Heightmap h;
  h.height = {0.10, 0.50, 0.14};
  h.valid = {true, false, true};
  EXPECT_NEAR(meanHeight(h).value(), 0.12, 1e-15);  // (0.10 + 0.14) / 2
  h.valid = {false, false, false};
  EXPECT_FALSE(meanHeight(h).has_value());
}
