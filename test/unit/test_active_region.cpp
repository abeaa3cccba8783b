// The moving active region (issue: DEM engine): a window around the tools integrates only
// the particles in it. Checked: a window covering everything changes nothing (bit for bit),
// particles outside the window do not move at all, the window wakes particles as the tool
// reaches them, and a restart with the window continues exactly. The domain (lost particles,
// the other way of freezing): a particle or clump thrown out of it is parked at its spot at
// rest and frozen, the mass counted, and it costs no further neighbour rebuilds.
#include <gtest/gtest.h>

#include "agri_machine_stack/dem/checkpoint.hpp"
#include "agri_machine_stack/dem/simulation.hpp"
#include "test_dir.hpp"

using namespace agri_machine_stack::dem;

namespace {
const double kR = 0.005, kPitch = 0.0105;
const int kNx = 30, kNy = 3;

std::unique_ptr<Simulation> strip(bool window, double margin, std::shared_ptr<ToolMesh>& tool) {
  MaterialTable m;
  const int s = m.addSpecies({"soil", 1280.0, 6e7, 0.38});
  const int t = m.addSpecies({"steel", 7860.0, 7.9e10, 0.3});
  m.setInteraction(s, s, {0.6, 0.5, 0.1});
  m.setInteraction(s, t, {0.6, 0.6, 0.1});
  m.setInteraction(t, t, {0.5, 0.5, 0.0});
  SimulationOptions o;
  o.active_region.enabled = window;
  o.active_region.margin = margin;
  auto sim = std::make_unique<Simulation>(m, o);
  for (int i = 0; i < kNx; ++i) {
    for (int j = 0; j < kNy; ++j)
      sim->particles().add(Vec3(kPitch * i, kPitch * j, kR), kR, 1280.0, s);
  }
  sim->addWall({Vec3::Zero(), Vec3::UnitZ(), t, Vec3::Zero()});
  tool = std::make_shared<ToolMesh>("plate", boxMesh(Vec3(0.02, 0.06, 0.02)), t);
  sim->addTool(tool);
  return sim;
}

// The plate ploughs along x at 1 m/s through the strip, from x = -0.03 m.
void drive(Simulation& sim, ToolMesh& tool, long steps) {
  for (long k = 0; k < steps; ++k) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Vec3(-0.03 + (sim.time() + sim.dt()), kPitch, kR);
    tool.setMotion(pose, Vec3(1.0, 0, 0), Vec3::Zero());
    sim.step();
  }
}

void start(Simulation& sim, ToolMesh& tool) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Vec3(-0.03, kPitch, kR);
  tool.setMotion(pose, Vec3(1.0, 0, 0), Vec3::Zero());
  sim.initialise();
}
}  // namespace

TEST(ActiveRegion, AWindowOverEverythingChangesNothing) {
  std::shared_ptr<ToolMesh> ta, tb;
  auto full = strip(false, 0.0, ta), wide = strip(true, 1.0, tb);
  start(*full, *ta);
  start(*wide, *tb);
  drive(*full, *ta, 3000);
  drive(*wide, *tb, 3000);
  EXPECT_EQ(wide->activeCount(), wide->particles().size());
  for (size_t i = 0; i < full->particles().size(); ++i) {
    EXPECT_EQ(full->particles().x[i], wide->particles().x[i]) << i;
    EXPECT_EQ(full->particles().vz[i], wide->particles().vz[i]) << i;
  }
  EXPECT_EQ(ta->force.x(), tb->force.x());
}

TEST(ActiveRegion, ParticlesOutsideTheWindowStayPutAndTheToolWakesThem) {
  std::shared_ptr<ToolMesh> tool;
  auto sim = strip(true, 0.03, tool);
  start(*sim, *tool);
  const Particles p0 = sim->particles();
  EXPECT_LT(sim->activeCount(), sim->particles().size() / 4);  // only the strip's first few columns
  const long steps = static_cast<long>(0.08 / sim->dt());      // the plate reaches x = 0.05 m
  drive(*sim, *tool, steps);
  const Particles& p = sim->particles();  // sorted by cell meanwhile: compare by id
  // Window at the end: plate x in [0.04, 0.06] m, plus 0.03 m. Beyond x = 0.1 m nothing moved.
  size_t far = 0, woken = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const size_t k = p.id[i];
    if (p0.x[k] > 0.1) {
      ++far;
      EXPECT_EQ(p.x[i], p0.x[k]) << k;
      EXPECT_EQ(p.z[i], p0.z[k]) << k;
    }
    // Columns at x = 0.04-0.06 m were frozen at the start and are in front of the plate now.
    if (p0.x[k] > 0.035 && p0.x[k] < 0.065 && std::abs(p.x[i] - p0.x[k]) > 1e-4) ++woken;
  }
  EXPECT_GT(far, 30u);
  EXPECT_GT(woken, 0u);
  EXPECT_GT(std::abs(tool->force.x()), 0.0);
}

TEST(ActiveRegion, RestartWithTheWindowIsIdentical) {
  std::shared_ptr<ToolMesh> ta, tb;
  auto a = strip(true, 0.03, ta), b = strip(true, 0.03, tb);
  start(*a, *ta);
  drive(*a, *ta, 1525);  // not on an update step (every 50)
  const std::string path = agri_test::tempDir() + "/window.ckpt";
  saveCheckpoint(*a, path);
  drive(*a, *ta, 1500);
  loadCheckpoint(*b, path);
  drive(*b, *tb, 1500);
  EXPECT_EQ(a->activeCount(), b->activeCount());
  for (size_t i = 0; i < a->particles().size(); ++i) {
    EXPECT_EQ(a->particles().x[i], b->particles().x[i]) << i;
    EXPECT_EQ(a->particles().wy[i], b->particles().wy[i]) << i;
  }
}

namespace {
std::unique_ptr<Simulation> thrown(int& soil) {
  MaterialTable m;
  soil = m.addSpecies({"soil", 1280.0, 6e7, 0.38});
  m.setInteraction(soil, soil, {0.6, 0.5, 0.1});
  SimulationOptions o;
  o.reorder_every = 0;  // a reorder starts a new list, whose build count starts again
  auto sim = std::make_unique<Simulation>(m, o);
  sim->particles().add(Vec3(0.0, 0.0, kR), kR, 1280.0, soil);  // at rest on the floor
  sim->particles().add(Vec3(0.1, 0.0, 0.05), kR, 1280.0, soil,
                       Vec3(0, 0, 30.0));  // thrown up at 30 m/s
  sim->addWall({Vec3::Zero(), Vec3::UnitZ(), soil, Vec3::Zero()});
  return sim;
}
}  // namespace

TEST(Domain, AParticleThrownOutIsParkedAtRestAndCostsNoMoreRebuilds) {
  int soil = -1;
  auto sim = thrown(soil);
  sim->setDomain(Vec3(-1, -1, -0.05), Vec3(1, 1, 0.2));
  sim->initialise();
  const double m = sim->particles().mass[1];
  // 30 m/s up from z = 0.05 m: past z = 0.2 m after about 5 ms.
  sim->run(static_cast<long>(0.01 / sim->dt()));
  ASSERT_EQ(sim->lostParticles().count(), 1u);
  EXPECT_DOUBLE_EQ(sim->lostParticles().mass(), m);
  const Particles& p = sim->particles();
  size_t k = p.id[0] == 1 ? 0 : 1;
  EXPECT_EQ(p.x[k], -1000.0 - 0.25 * 1);  // its spot by id (1): x = -1000 - 0.25 (id % 1000)
  EXPECT_EQ(p.y[k], -1000.0);
  EXPECT_EQ(p.z[k], 1.0);
  EXPECT_EQ(p.velocity(k).norm(), 0.0);
  EXPECT_EQ(sim->lostParticles().flags()[k], 1);
  const long builds = sim->neighbors().builds();
  sim->run(2000);
  EXPECT_EQ(sim->neighbors().builds(), builds);  // parked: nothing moves any more
  EXPECT_EQ(p.z[k], 1.0);                        // no gravity on a lost particle
  EXPECT_NEAR(p.z[1 - k], kR, 0.01 * kR);        // the other one still rests on the floor
}

TEST(Domain, AClumpLeavesAsOneAndABadDomainIsRefused) {
  int soil = -1;
  auto sim = thrown(soil);
  const size_t c = sim->addClump({Vec3(0.3, 0, 0.05), Vec3(0.31, 0, 0.05)}, {kR, kR}, 241.0, soil,
                                 Vec3(5.0, 0, 0));
  sim->setDomain(Vec3(-1, -1, -0.05),
                 Vec3(0.32, 1, 10.0));  // the clump's front crosses x = 0.32 m at once
  sim->initialise();
  sim->run(200);
  EXPECT_EQ(sim->lostParticles().count(),
            2u);  // both members; the thrown sphere is still inside (z < 10 m)
  EXPECT_NEAR(sim->lostParticles().mass(), sim->clumps()[c].mass, 1e-15);
  for (uint32_t i : sim->clumps()[c].members) {
    EXPECT_EQ(sim->lostParticles().flags()[i], 1);
    EXPECT_LT(sim->particles().x[i], -999.0);
  }
  EXPECT_THROW(sim->setDomain(Vec3(0, 0, 0), Vec3(1, 0, 1)), DemError);
  EXPECT_THROW(sim->setDomain(Vec3(0, 0, 0), Vec3(1, std::nan(""), 1)), DemError);
}
