#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>

#include "agri_machine_stack/dem/checkpoint.hpp"
#include "agri_machine_stack/dem/soil_sample.hpp"
#include "test_dir.hpp"

using namespace agri_machine_stack::dem;

namespace {
// VRT tilled soil (species 0) and steel (1), Wei et al. 2024's EDEM parameters.
MaterialTable soilAndSteel() {
  MaterialTable m;
  const int s = m.addSpecies({"soil", 1280.0, 6e7, 0.38});
  const int t = m.addSpecies({"steel", 7860.0, 7.9e10, 0.3});
  m.setInteraction(s, s, {0.6, 0.5, 0.6});
  m.setInteraction(s, t, {0.6, 0.6, 0.35});
  m.setInteraction(t, t, {0.5, 0.5, 0.0});
  return m;
}

std::unique_ptr<Simulation> pile() {
  auto sim = std::make_unique<Simulation>(soilAndSteel(), SimulationOptions{});
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      for (int k = 0; k < 4; ++k) {
        sim->particles().add(Vec3(0.0105 * i, 0.0105 * j + 0.002 * k, 0.006 + 0.0105 * k), 0.005,
                             1280.0, 0);
      }
    }
  }
  sim->addWall({Vec3::Zero(), Vec3::UnitZ(), 1, Vec3::Zero()});
  return sim;
}
}  // namespace

TEST(DemCheckpoint, RestartIsIdenticalToAnUninterruptedRun) {
  auto a = pile();
  a->initialise();
  a->run(1500);
  const std::string path = agri_test::tempDir() + "/pile.ckpt";
  saveCheckpoint(*a, path);
  a->run(1500);

  auto b = pile();
  loadCheckpoint(*b, path);
  EXPECT_EQ(b->stepCount(), 1500);
  b->run(1500);
  ASSERT_EQ(a->particles().size(), b->particles().size());
  for (size_t i = 0; i < a->particles().size(); ++i) {
    EXPECT_EQ(a->particles().x[i], b->particles().x[i]) << i;
    EXPECT_EQ(a->particles().z[i], b->particles().z[i]) << i;
    EXPECT_EQ(a->particles().wy[i], b->particles().wy[i]) << i;
  }
  EXPECT_EQ(a->time(), b->time());
}

TEST(DemCheckpoint, CorruptAndForeignFilesAreRefused) {
  auto a = pile();
  a->initialise();
  a->run(10);
  const std::string path = agri_test::tempDir() + "/c.ckpt";
  saveCheckpoint(*a, path);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(100);
    f.put('\x7f');
  }
  auto b = pile();
  try {
    loadCheckpoint(*b, path);
    FAIL();
  } catch (const DemError& e) {
    EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos) << e.what();
  }
  std::ofstream(agri_test::tempDir() + "/x.ckpt") << "hello";
  EXPECT_THROW(loadCheckpoint(*b, agri_test::tempDir() + "/x.ckpt"), DemError);
  EXPECT_THROW(loadCheckpoint(*b, "/nonexistent.ckpt"), DemError);
}

TEST(DemCheckpoint, CraftedLengthsAndIndicesAreRefused) {
  // File layout: magic (8), version (4), payload length (8), payload, FNV-1a sum (8). The
  // payload starts with n, then 19 double arrays (size + n values), then the species
  // (size + n int32).
  auto a = pile();
  a->initialise();
  const std::string path = agri_test::tempDir() + "/crafted.ckpt";
  saveCheckpoint(*a, path);
  std::ifstream in(path, std::ios::binary);
  std::vector<char> all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto write = [&](const std::vector<char>& bytes) {
    std::ofstream(path, std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  };
  auto refusedWith = [&](const std::string& needle) {
    auto b = pile();
    try {
      loadCheckpoint(*b, path);
      ADD_FAILURE() << "loaded a crafted checkpoint";
    } catch (const DemError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  // A length of 2^64 - 10 would wrap 20 + len + 8 to the file's size.
  std::vector<char> wrap = all;
  const uint64_t huge = ~uint64_t{0} - 9;
  std::memcpy(wrap.data() + 12, &huge, 8);
  write(wrap);
  refusedWith("truncated");
  // Species 99 for the first particle, with a checksum that matches: the table has 2.
  std::vector<char> bad = all;
  const size_t n = a->particles().size();
  const size_t species_at = 20 + 8 + 19 * (8 + 8 * n) + 8;
  const int32_t s99 = 99;
  std::memcpy(bad.data() + species_at, &s99, 4);
  uint64_t len = 0;
  std::memcpy(&len, bad.data() + 12, 8);
  const uint64_t sum = fnv1a64(bad.data() + 20, len);
  std::memcpy(bad.data() + 20 + len, &sum, 8);
  write(bad);
  refusedWith("has species 99, the run has 2");
}

#include <omp.h>

TEST(DemCheckpoint, ResultsDoNotDependOnTheThreadCount) {
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    auto s = pile();
    s->initialise();
    s->run(1500);
    return s;
  };
  auto a = run(1), b = run(2);
  omp_set_num_threads(2);
  for (size_t i = 0; i < a->particles().size(); ++i) {
    EXPECT_EQ(a->particles().x[i], b->particles().x[i]) << i;
    EXPECT_EQ(a->particles().wz[i], b->particles().wz[i]) << i;
  }
}

namespace {
// The pile with a straw clump dropped on it and a bonded column beside it, sorting by cell
// every `reorder` steps.
std::unique_ptr<Simulation> mixed(long reorder) {
  SimulationOptions o;
  o.reorder_every = reorder;
  auto sim = std::make_unique<Simulation>(soilAndSteel(), o);
  // Added high to low so that sorting by cell really moves them.
  for (int k = 3; k >= 0; --k) {
    for (int i = 4; i >= 0; --i) {
      for (int j = 0; j < 5; ++j) {
        sim->particles().add(Vec3(0.0105 * i, 0.0105 * j + 0.002 * k, 0.006 + 0.0105 * k), 0.005,
                             1280.0, 0);
      }
    }
  }
  std::vector<Vec3> c;
  for (int q = 0; q < 5; ++q) c.push_back(Vec3(0.005 + 0.006 * q, 0.02, 0.06));
  sim->addClump(c, std::vector<double>(5, 0.004), 241.0, 0, Vec3::Zero(), Vec3(0, 0, 3));
  const size_t b0 = sim->particles().size();
  for (int q = 0; q < 4; ++q)
    sim->particles().add(Vec3(0.07, 0.02, 0.0055 + 0.0099 * q), 0.005, 1280.0, 0);
  BondParameters bp;
  for (int q = 0; q < 3; ++q)
    sim->addBond(static_cast<uint32_t>(b0 + q), static_cast<uint32_t>(b0 + q + 1), bp);
  sim->addWall({Vec3::Zero(), Vec3::UnitZ(), 1, Vec3::Zero()});
  return sim;
}

std::vector<Vec3> byId(const Simulation& s) {
  std::vector<Vec3> out(s.particles().size());
  for (size_t i = 0; i < out.size(); ++i) out[s.particles().id[i]] = s.particles().position(i);
  return out;
}
}  // namespace

TEST(DemCheckpoint, BondsWallsAndClumpsDoNotDependOnTheThreadCount) {
  // The pair loop's thread ranges, the bonds updated in parallel and the walls' own pass: the
  // same sums in the same order on 1 and 2 threads, bit for bit.
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    auto s = mixed(50);
    s->initialise();
    s->run(400);
    return s;
  };
  auto a = run(1), b = run(2);
  omp_set_num_threads(2);
  ASSERT_EQ(a->particles().size(), b->particles().size());
  for (size_t i = 0; i < a->particles().size(); ++i) {
    EXPECT_EQ(a->particles().id[i], b->particles().id[i]) << i;
    EXPECT_EQ(a->particles().z[i], b->particles().z[i]) << i;
    EXPECT_EQ(a->particles().wx[i], b->particles().wx[i]) << i;
  }
  for (size_t q = 0; q < a->topology().bondCount(); ++q)
    EXPECT_EQ(a->topology().bondStates()[q].normal_force,
              b->topology().bondStates()[q].normal_force)
        << q;
}

TEST(DemCheckpoint, ToolForcesDoNotDependOnTheThreadCount) {
  // 6,000 spheres apart from each other (more than two of the tool pass's 2,048-particle
  // chunks), no gravity, and a two-part plate sweeping 20 mm into them at 1 m/s, turning:
  // the particles' forces and the tool's sums, per part too, are the same on 1 and 2 threads.
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    SimulationOptions o;
    o.gravity = Vec3::Zero();
    auto sim = std::make_unique<Simulation>(soilAndSteel(), o);
    for (int k = 0; k < 10; ++k) {  // x innermost: the plate meets every chunk
      for (int j = 0; j < 20; ++j) {
        for (int i = 0; i < 30; ++i)
          sim->particles().add(Vec3(0.012 * i, 0.012 * j, 0.012 * k), 0.005, 1280.0, 0);
      }
    }
    std::vector<Triangle> t = quad({0, 0, 0}, {0, 0.24, 0}, {0, 0.24, 0.06}, {0, 0, 0.06}, 0);
    for (const auto& q : quad({0, 0, 0.06}, {0, 0.24, 0.06}, {0, 0.24, 0.12}, {0, 0, 0.12}, 1))
      t.push_back(q);
    auto tool = std::make_shared<ToolMesh>("plate", t, 1);
    sim->addTool(tool);
    sim->initialise();
    double torque = 0.0;
    const long steps = static_cast<long>(std::ceil(0.02 / sim->dt()));  // 20 mm of travel
    for (long step = 0; step < steps; ++step) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      const double x = -0.01 + 1.0 * sim->time();
      pose.translation() = Vec3(x, 0, 0);
      pose.rotate(Eigen::AngleAxisd(0.2 * sim->time(), Vec3::UnitZ()));
      tool->setMotion(pose, Vec3(1, 0, 0), Vec3(0, 0, 0.2));
      sim->step();
      torque += tool->torque.z() + tool->part_force[1].x();
    }
    return std::make_pair(std::move(sim), std::make_pair(torque, tool));
  };
  auto a = run(1), b = run(2);
  omp_set_num_threads(2);
  const auto& ta = *a.second.second;
  const auto& tb = *b.second.second;
  EXPECT_GT(std::abs(ta.force.x()), 0.0);  // the plate is in contact
  EXPECT_EQ(a.second.first, b.second.first);
  for (int q = 0; q < 3; ++q) {
    EXPECT_EQ(ta.force[q], tb.force[q]);
    EXPECT_EQ(ta.torque[q], tb.torque[q]);
    EXPECT_EQ(ta.part_force[0][q], tb.part_force[0][q]);
    EXPECT_EQ(ta.part_torque[1][q], tb.part_torque[1][q]);
  }
  const Particles &pa = a.first->particles(), &pb = b.first->particles();
  ASSERT_EQ(pa.size(), pb.size());
  for (size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa.x[i], pb.x[i]) << i;
    EXPECT_EQ(pa.wy[i], pb.wy[i]) << i;
  }
}

TEST(DemCheckpoint, SortingByCellKeepsTheRunAndItsTopology) {
  auto plain = mixed(0), sorted = mixed(7);
  plain->initialise();
  sorted->initialise();
  plain->run(700);
  sorted->run(700);
  // Only the order of the sums changed: the same motion to round-off.
  const auto a = byId(*plain), b = byId(*sorted);
  double worst = 0.0;
  for (size_t k = 0; k < a.size(); ++k) worst = std::max(worst, (a[k] - b[k]).norm());
  EXPECT_LT(worst, 1e-9);
  bool moved = false;
  for (size_t i = 0; i < sorted->particles().size(); ++i) moved |= sorted->particles().id[i] != i;
  EXPECT_TRUE(moved) << "the test needs particles that sorting moves";
  // The arrays are in cell order right after a sort.
  sorted->reorderByCell();
  const auto& order = sorted->neighbors().cellOrder();
  for (size_t k = 0; k < order.size(); ++k) ASSERT_EQ(order[k], k);
  // Clump members and bond ends follow their particles.
  const auto& cl = sorted->clumps()[0];
  for (size_t q = 0; q < cl.members.size(); ++q)
    EXPECT_EQ(sorted->particles().id[cl.members[q]], 100 + q);
  EXPECT_EQ(sorted->particles().id[sorted->topology().bondEnds()[0].i], 105u);
  EXPECT_EQ(sorted->particles().id[sorted->topology().bondEnds()[2].j], 108u);
}

TEST(DemCheckpoint, RestartAcrossSortsIsIdentical) {
  auto a = mixed(50);
  a->initialise();
  a->run(175);
  const std::string path = agri_test::tempDir() + "/mixed.ckpt";
  saveCheckpoint(*a, path);
  a->run(175);
  auto b = mixed(50);  // built in the original order; the checkpoint holds the sorted one
  loadCheckpoint(*b, path);
  b->run(175);
  for (size_t i = 0; i < a->particles().size(); ++i) {
    ASSERT_EQ(a->particles().id[i], b->particles().id[i]);
    EXPECT_EQ(a->particles().x[i], b->particles().x[i]) << i;
    EXPECT_EQ(a->particles().wz[i], b->particles().wz[i]) << i;
  }
  EXPECT_EQ(a->topology().bondStates()[1].normal_force, b->topology().bondStates()[1].normal_force);
  EXPECT_EQ(a->clumps()[0].q.coeffs(), b->clumps()[0].q.coeffs());
}

namespace {
// A bonded slab on the floor, hit by a fast steel ball: some bonds break while the run goes.
std::unique_ptr<Simulation> bondedSlab() {
  MaterialTable m = soilAndSteel();
  m.finalise();
  BondSpec b;
  b.params.normal_stiffness = 1e9;
  b.params.shear_stiffness = 5e8;
  b.params.critical_normal = 3e4;
  b.params.critical_shear = 3e4;
  b.gap = 5e-4;
  m.setBond(0, 0, b);
  auto sim = std::make_unique<Simulation>(m, SimulationOptions{});
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      for (int k = 0; k < 2; ++k)
        sim->particles().add(Vec3(0.0101 * i, 0.0101 * j, 0.0051 + 0.0101 * k), 0.005, 1280.0, 0);
    }
  }
  // A heavy ball of the soil species (a steel one would set a step ten times shorter),
  // too far above the slab to be bonded to it.
  sim->particles().add(Vec3(0.025, 0.025, 0.045), 0.008, 7860.0, 0, Vec3(0, 0, -8.0));
  sim->addWall({Vec3::Zero(), Vec3::UnitZ(), 1, Vec3::Zero()});
  sim->bondTouching();
  return sim;
}
}  // namespace

TEST(DemCheckpoint, BondsSurviveARestartBitForBit) {
  auto a = bondedSlab();
  a->initialise();
  a->run(60);  // the ball strikes at about step 100 (12 mm at 8 m/s, dt 15.5 us)
  const std::string path = agri_test::tempDir() + "/bonded.ckpt";
  saveCheckpoint(*a, path);
  const size_t broken_at_save = a->topology().brokenBonds();
  a->run(1200);
  auto b = bondedSlab();
  loadCheckpoint(*b, path);
  EXPECT_EQ(b->topology().brokenBonds(), broken_at_save);
  b->run(1200);
  ASSERT_EQ(a->topology().bondCount(), b->topology().bondCount());
  EXPECT_GT(a->topology().brokenBonds(), broken_at_save)
      << "the test needs bonds that break after the restart: " << a->topology().brokenBonds()
      << " of " << a->topology().bondCount();
  EXPECT_LT(a->topology().brokenBonds(), a->topology().bondCount());
  for (size_t k = 0; k < a->topology().bondCount(); ++k) {
    const BondState &x = a->topology().bondStates()[k], &y = b->topology().bondStates()[k];
    EXPECT_EQ(x.broken, y.broken) << k;
    EXPECT_EQ(x.broke_in_tension, y.broke_in_tension) << k;
    EXPECT_EQ(x.normal_force, y.normal_force) << k;
    EXPECT_EQ(x.twist_moment, y.twist_moment) << k;
    EXPECT_EQ(x.shear_force, y.shear_force) << k;
    EXPECT_EQ(x.bend_moment, y.bend_moment) << k;
  }
  for (size_t i = 0; i < a->particles().size(); ++i)
    EXPECT_EQ(a->particles().z[i], b->particles().z[i]) << i;
  // Broken bonds stay broken: what stays bonded moves as clods (clusters of more than one).
  const auto cl = a->topology().clusters(a->particles().size());
  std::map<uint32_t, int> size;
  for (size_t i = 0; i + 1 < cl.size(); ++i) ++size[cl[i]];
  int clods = 0;
  for (const auto& kv : size) clods += kv.second > 1;
  EXPECT_GE(clods, 1);
}

TEST(DemCheckpoint, BrokenBondsLeaveTheStepWithoutChangingABit) {
  // The step runs over the intact bonds, listed anew at the first neighbour build after bonds
  // broke. Saved just after bonds broke, the run goes on with them still listed (broken),
  // while the restored run lists the intact ones at once: the two must stay the same bits.
  auto a = bondedSlab();
  a->initialise();
  long steps = 0;
  while (a->topology().brokenBonds() == 0 && steps < 600) {
    a->run(1);
    ++steps;
  }
  ASSERT_GT(a->topology().brokenBonds(), 0u) << "the ball must break bonds";
  const size_t n = a->particles().size();
  EXPECT_GT(a->topology().intactBonds(n).bonds.size(),
            a->topology().bondCount() - a->topology().brokenBonds())
      << "the run still lists a bond that broke";
  const std::string path = agri_test::tempDir() + "/bonds_breaking.ckpt";
  saveCheckpoint(*a, path);
  a->run(600);
  auto b = bondedSlab();
  loadCheckpoint(*b, path);
  b->run(600);
  ASSERT_EQ(a->topology().brokenBonds(), b->topology().brokenBonds());
  for (size_t k = 0; k < a->topology().bondCount(); ++k) {
    const BondState &x = a->topology().bondStates()[k], &y = b->topology().bondStates()[k];
    EXPECT_EQ(x.normal_force, y.normal_force) << k;
    EXPECT_EQ(x.shear_force, y.shear_force) << k;
  }
  for (size_t i = 0; i < n; ++i) {
    EXPECT_EQ(a->particles().x[i], b->particles().x[i]) << i;
    EXPECT_EQ(a->particles().z[i], b->particles().z[i]) << i;
    EXPECT_EQ(a->particles().vz[i], b->particles().vz[i]) << i;
  }
}
