#include <gtest/gtest.h>

#include <fstream>

#include "agri_machine_stack/dem/checkpoint.hpp"

using namespace agri_machine_stack::dem;

namespace {
std::unique_ptr<Simulation> pile() {
  MaterialTable m;
  const int s = m.addSpecies({"soil", 1280.0, 6e7, 0.38});
  const int t = m.addSpecies({"steel", 7860.0, 7.9e10, 0.3});
  m.setInteraction(s, s, {0.6, 0.5, 0.6});
  m.setInteraction(s, t, {0.6, 0.6, 0.35});
  m.setInteraction(t, t, {0.5, 0.5, 0.0});
  auto sim = std::make_unique<Simulation>(m, SimulationOptions{});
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
  const std::string path = ::testing::TempDir() + "/pile.ckpt";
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
  const std::string path = ::testing::TempDir() + "/c.ckpt";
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
  std::ofstream(::testing::TempDir() + "/x.ckpt") << "hello";
  EXPECT_THROW(loadCheckpoint(*b, ::testing::TempDir() + "/x.ckpt"), DemError);
  EXPECT_THROW(loadCheckpoint(*b, "/nonexistent.ckpt"), DemError);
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
