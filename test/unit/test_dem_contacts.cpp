// DEM validation against closed forms (issue: DEM engine): Hertz collision duration and
// restitution, Hertz static overlap, sliding friction, constant-torque rolling friction,
// energy conservation.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "agri_machine_stack/dem/energy.hpp"
#include "agri_machine_stack/dem/simulation.hpp"

using namespace agri_machine_stack::dem;

namespace {
// VRT tilled soil (Wei et al. 2024's EDEM parameters): G = 6e7 Pa, nu = 0.38, rho = 1280 kg/m^3; R
// = 5 mm.
MaterialTable soil(double e, double mu, double mu_r, double wall_e = 0.6) {
  MaterialTable m;
  const int s = m.addSpecies({"soil", 1280.0, 6e7, 0.38});
  const int t = m.addSpecies({"steel", 7860.0, 7.9e10, 0.3});
  m.setInteraction(s, s, {e, mu, mu_r});
  m.setInteraction(s, t, {wall_e, mu, mu_r});
  m.setInteraction(t, t, {0.5, 0.5, 0.0});
  return m;
}

struct Collision {
  double duration, ratio;
  long steps = 0;  ///< steps in contact
};

Collision headOn(double e, double v, double rayleigh_fraction = 0.02) {
  SimulationOptions o;
  o.gravity = Vec3::Zero();
  o.rayleigh_fraction = rayleigh_fraction;
  Simulation sim(soil(e, 0.0, 0.0), o);
  const double r = 0.005;
  sim.particles().add(Vec3(-r - 1e-6, 0, 0), r, 1280.0, 0, Vec3(v, 0, 0));
  sim.particles().add(Vec3(r + 1e-6, 0, 0), r, 1280.0, 0, Vec3(-v, 0, 0));
  sim.initialise();
  double t_in = -1, t_out = -1;
  long steps = 0;
  for (int k = 0; k < 200000 && t_out < 0; ++k) {
    const auto s = sim.step();
    if (s.contacts > 0 && t_in < 0) t_in = sim.time() - sim.dt();
    if (s.contacts == 0 && t_in >= 0) t_out = sim.time() - sim.dt();
    steps += s.contacts > 0 ? 1 : 0;
  }
  const double v_after = sim.particles().vx[1] - sim.particles().vx[0];
  return {t_out - t_in, v_after / (2 * v), steps};
}
}  // namespace

TEST(DemContacts, HeadOnCollisionDurationMatchesHertz) {
  // t_c = 2.87 (m*^2 / (R* E*^2 v_rel))^(1/5) for an elastic Hertz impact.
  const double r = 0.005, rho = 1280.0, v = 0.5;
  const double m = rho * 4.0 / 3.0 * M_PI * r * r * r;
  const double e_mod = 2 * 6e7 * 1.38;
  const double e_star = e_mod / (2 * (1 - 0.38 * 0.38));
  const double tc = 2.87 * std::pow(std::pow(m / 2, 2) / (r / 2 * e_star * e_star * 2 * v), 0.2);
  const Collision c = headOn(1.0, v);
  EXPECT_NEAR(c.duration, tc, 0.02 * tc);
  EXPECT_NEAR(c.ratio, 1.0, 0.002);
}

TEST(DemContacts, ReboundMatchesTheSetRestitution) {
  for (double e : {0.6, 0.3}) {
    const Collision c = headOn(e, 0.5);
    EXPECT_NEAR(c.ratio, e, 0.02 * e) << "e = " << e;
  }
}

// The scenarios' step, 0.2 of the Rayleigh time: a soil-soil impact at the speeds a blade
// strikes (1-5 m/s relative; the VRT blade tips reach 4 m/s) spans 12-17 steps, and the
// rebound misses the set restitution by a few per cent either way (the contact's start and
// end fall between steps). Measured, e = 0.5: 1 m/s 17 steps -0.6 %, 2 m/s 14 +2.5 %,
// 4 m/s 12 +3.2 %, 5 m/s 12 +0.2 %; at 0.05 of the Rayleigh time (50-70 steps) within
// 0.5 %, the model's own error at any step (ReboundMatchesTheSetRestitution allows 2 %).
// The bounds: 5 % at 0.2, 1 % at 0.05.
TEST(DemContacts, RestitutionAtTheScenariosTimeStep) {
  for (double v : {0.5, 1.0, 2.0, 2.5}) {  // each particle: relative speeds 1, 2, 4 and 5 m/s
    const Collision coarse = headOn(0.5, v, 0.2), fine = headOn(0.5, v, 0.05);
    EXPECT_NEAR(coarse.ratio, 0.5, 0.05 * 0.5) << "v = " << 2 * v;
    EXPECT_GE(coarse.steps, 10) << "v = " << 2 * v;
    EXPECT_NEAR(fine.ratio, 0.5, 0.01 * 0.5) << "v = " << 2 * v;
    EXPECT_GE(fine.steps, 4 * coarse.steps - 4) << "v = " << 2 * v;
  }
}

TEST(DemContacts, SphereRestingOnAFlatHasTheHertzOverlap) {
  SimulationOptions o;
  Simulation sim(soil(0.3, 0.5, 0.0, 0.3), o);
  const double r = 0.005;
  sim.particles().add(Vec3(0, 0, r), r, 1280.0, 0);
  sim.addWall({Vec3::Zero(), Vec3::UnitZ(), 1, Vec3::Zero()});
  sim.initialise();
  sim.run(static_cast<long>(0.05 / sim.dt()));
  // delta = (3 m g / (4 E* sqrt(R)))^(2/3), E* of soil on steel.
  const double m = sim.particles().mass[0];
  const double e1 = 2 * 6e7 * 1.38, e2 = 2 * 7.9e10 * 1.3;
  const double e_star = 1 / ((1 - 0.38 * 0.38) / e1 + (1 - 0.09) / e2);
  const double delta = std::pow(3 * m * 9.81 / (4 * e_star * std::sqrt(r)), 2.0 / 3.0);
  EXPECT_NEAR(r - sim.particles().z[0], delta, 0.01 * delta);
  EXPECT_NEAR(sim.particles().vz[0], 0.0, 1e-4);
}

TEST(DemContacts, SlidingSphereDeceleratesAtMuG) {
  SimulationOptions o;
  const double mu = 0.4;
  Simulation sim(soil(0.3, mu, 0.0, 0.3), o);
  const double r = 0.005;
  sim.particles().add(Vec3(0, 0, r - 1.2e-6), r, 1280.0, 0);
  sim.addWall({Vec3::Zero(), Vec3::UnitZ(), 1, Vec3::Zero()});
  sim.initialise();
  sim.run(static_cast<long>(0.02 / sim.dt()));  // settle
  sim.particles().setVelocity(0, Vec3(1.0, 0, sim.particles().vz[0]));
  sim.particles().setSpin(0, Vec3::Zero());
  const double t0 = sim.time();
  sim.run(static_cast<long>(0.05 / sim.dt()));
  // While it slides: v = 1 - mu g t (it rolls when v reaches 5/7 of 1 m/s, at t = 0.073 s).
  EXPECT_NEAR(sim.particles().vx[0], 1.0 - mu * 9.81 * (sim.time() - t0), 0.01);
  // Friction spins it up: w = (5 mu g / 2 r) t about +y.
  EXPECT_NEAR(sim.particles().wy[0], 5 * mu * 9.81 / (2 * r) * (sim.time() - t0),
              0.02 * 5 * mu * 9.81 / (2 * r) * (sim.time() - t0));
}

TEST(DemContacts, RollingFrictionStoppingDistance) {
  // A rolling sphere under a constant rolling torque mu_r R m g decelerates at 5/7 mu_r g:
  // it stops after d = 7 v0^2 / (10 mu_r g).
  SimulationOptions o;
  const double mu_r = 0.05, v0 = 0.2, r = 0.005;
  Simulation sim(soil(0.3, 0.9, mu_r, 0.3), o);
  sim.particles().add(Vec3(0, 0, r - 1.2e-6), r, 1280.0, 0);
  sim.addWall({Vec3::Zero(), Vec3::UnitZ(), 1, Vec3::Zero()});
  sim.initialise();
  sim.run(static_cast<long>(0.02 / sim.dt()));
  sim.particles().setVelocity(0, Vec3(v0, 0, sim.particles().vz[0]));
  sim.particles().setSpin(0, Vec3(0, v0 / r, 0));
  const double x0 = sim.particles().x[0];
  for (int k = 0; k < 2000000 && sim.particles().vx[0] > 1e-4; ++k) sim.step();
  const double d = 7 * v0 * v0 / (10 * mu_r * 9.81);
  EXPECT_NEAR(sim.particles().x[0] - x0, d, 0.03 * d);
}

TEST(DemContacts, EnergyIsConservedWithoutDissipation) {
  SimulationOptions o;
  o.rayleigh_fraction = 0.05;
  Simulation sim(soil(1.0, 0.0, 0.0, 1.0), o);
  const double r = 0.005;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      sim.particles().add(Vec3(0.012 * i, 0.012 * j, 0.02 + 0.011 * ((i + j) % 3)), r, 1280.0, 0,
                          Vec3(0.1 * (i - 1.5), 0.05 * (j - 1.5), 0.0));
    }
  }
  sim.addWall({Vec3::Zero(), Vec3::UnitZ(), 1, Vec3::Zero()});
  sim.initialise();
  const double e0 = EnergyAccount::of(sim).total();
  long contacts = 0;
  for (int k = 0; k < static_cast<int>(0.3 / sim.dt()); ++k) contacts += sim.step().contacts;
  EXPECT_GT(contacts, 1000);  // it really bounced (wall and pair contacts, counted per step)
  EXPECT_NEAR(EnergyAccount::of(sim).total(), e0, 0.001 * e0);
}

TEST(DemContacts, BlowUpStopsWithAClearMessage) {
  SimulationOptions o;
  o.dt = 1e-4;  // far above the Rayleigh step
  Simulation sim(soil(0.6, 0.5, 0.0), o);
  sim.particles().add(Vec3(0, 0, 0), 0.005, 1280.0, 0);
  sim.particles().add(Vec3(0.002, 0, 0), 0.005, 1280.0, 0);  // deep overlap, huge dt
  sim.initialise();
  try {
    sim.run(1000);
    FAIL() << "no blow-up detected";
  } catch (const DemError& e) {
    EXPECT_NE(std::string(e.what()).find("blow-up"), std::string::npos) << e.what();
  }
}

TEST(DemContacts, MaterialErrors) {
  MaterialTable m;
  EXPECT_THROW(m.addSpecies({"bad", -1.0, 1e6, 0.3}), DemError);
  const int a = m.addSpecies({"a", 1000, 1e6, 0.3});
  EXPECT_THROW(m.setInteraction(a, a, {1.5, 0.5, 0.0}), DemError);
  m.addSpecies({"b", 1000, 1e6, 0.3});
  m.setInteraction(a, a, {0.5, 0.5, 0.0});
  EXPECT_THROW(m.finalise(), DemError);  // a-b and b-b missing
  // e = 0.6: ln 0.6 = -0.510826, ln^2 0.6 + pi^2 = 0.260943 + 9.869604 = 10.130547,
  // beta = -0.510826 / 3.182852 = -0.160493.
  EXPECT_NEAR(dampingRatio(0.6), -0.160493, 1e-6);
  // Rayleigh time of VRT soil at 5 mm: pi x 0.005 x sqrt(1280 / 6e7) = 0.015708 x 4.6188e-3
  // = 7.2552e-5 s, over 0.1631 x 0.38 + 0.8766 = 0.938578: 7.7300e-5 s.
  EXPECT_NEAR(rayleighTime({"s", 1280, 6e7, 0.38}, 0.005), 7.7300e-5, 0.0001e-5);
}

TEST(DemContacts, TheProfileTimesThePhasesOnlyWhenAsked) {
  auto pile = [](bool profile) {
    SimulationOptions o;
    o.profile = profile;
    auto sim = std::make_unique<Simulation>(soil(0.5, 0.5, 0.0), o);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        sim->particles().add(Vec3(0.0101 * i, 0.0101 * j, 0.006), 0.005, 1280.0, 0);
    sim->addWall({Vec3::Zero(), Vec3::UnitZ(), 1, Vec3::Zero()});
    sim->initialise();
    sim->run(50);
    return sim;
  };
  const auto off = pile(false), on = pile(true);
  EXPECT_EQ(off->profile().steps, 0);
  EXPECT_EQ(off->profile().total(), 0.0);
  EXPECT_EQ(on->profile().steps, 50);
  EXPECT_GT(on->profile().pairs, 0.0);
  EXPECT_GT(on->profile().walls, 0.0);
  EXPECT_GT(on->profile().integration, 0.0);
  EXPECT_EQ(on->profile().tools, on->profile().tools);  // not NaN
  // The phases are parts of the steps: their sum is no more than the wall time of the run.
  EXPECT_LT(on->profile().total(), 60.0);
  // Profiling changes no result.
  for (size_t i = 0; i < on->particles().size(); ++i)
    EXPECT_EQ(on->particles().z[i], off->particles().z[i]) << i;
  on->resetProfile();
  EXPECT_EQ(on->profile().steps, 0);
}
