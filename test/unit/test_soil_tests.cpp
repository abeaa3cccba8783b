// The virtual soil tests (soil_tests.hpp) on the VRT soil in small samples, and the bond
// strength fit on measures whose answer is known in closed form.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

#include "agri_machine_stack/dem/materials_yaml.hpp"
#include "agri_machine_stack/dem/soil_bin_run.hpp"
#include "agri_machine_stack/dem/soil_tests.hpp"
#include "test_dir.hpp"
#include "vrt_soil_spec.hpp"

using namespace agri_machine_stack::dem;
using agri_test::kVrt;
using agri_test::vrtSoil;

namespace {

std::string tempDir(const std::string& name) {
  std::string t = agri_test::tempDir() + "/soil_tests_" + name + "_XXXXXX";
  if (!mkdtemp(t.data())) throw std::runtime_error("mkdtemp");
  return t;
}

}  // namespace

TEST(MohrCoulomb, RecoversTheLineThroughExactPoints) {
  // tau = 20 kPa + sigma tan 30 deg at 10, 25, 50 kPa.
  const double t = std::tan(M_PI / 6);
  const auto [c, phi] =
      mohrCoulomb({10e3, 25e3, 50e3}, {20e3 + 10e3 * t, 20e3 + 25e3 * t, 20e3 + 50e3 * t});
  EXPECT_NEAR(c, 20e3, 1e-6);
  EXPECT_NEAR(phi, 30.0, 1e-9);
  // Least squares through scattered points: (0, 1), (1, 2), (2, 4) -> y = 5/6 + 1.5 x.
  const auto [c2, phi2] = mohrCoulomb({0, 1, 2}, {1, 2, 4});
  EXPECT_NEAR(c2, 5.0 / 6.0, 1e-12);
  EXPECT_NEAR(phi2, std::atan(1.5) * 180 / M_PI, 1e-9);
  EXPECT_THROW(mohrCoulomb({10e3}, {5e3}), DemError);
  EXPECT_THROW(mohrCoulomb({10e3, 10e3, 10e3}, {5e3, 6e3, 7e3}), DemError);
}

TEST(ShearPeak, TheLargestWindowMeanAndWhetherTheStressStillRises) {
  // Points every 0.1 mm, a window of 10 points (1 mm).
  const double mm = 1e-3;
  // A stress that rises all the way: the peak is the last window, 19.1..20.0 mm, whose mean
  // is 19.55 kPa at its middle point 19.6 mm, inside the last 10 % of the 20 mm travel.
  ShearPeak rise(10);
  for (int i = 1; i <= 200; ++i) {
    rise.add(i * 0.1 * mm, 1e3 * i * 0.1, 50e3);
    if (i < 10) {
      EXPECT_FALSE(rise.found());
    }
  }
  ASSERT_TRUE(rise.found());
  EXPECT_NEAR(rise.stress(), 19.55e3, 1e-6);
  EXPECT_NEAR(rise.at(), 19.6 * mm, 1e-12);
  EXPECT_NEAR(rise.normalStress(), 50e3, 1e-9);
  EXPECT_TRUE(rise.rising(20 * mm));
  // A triangle, 10 - |x - 10| kPa (x in mm), with the normal stress 40 + x kPa: the window
  // 9.5..10.4 mm sums 9.5 + 9.6 + 9.7 + 9.8 + 9.9 + 10 + 9.9 + 9.8 + 9.7 + 9.6 = 97.5, a mean
  // of 9.75 kPa (its neighbours give 9.73 and 9.65), at its middle point, 10.0 mm; the normal
  // stress there averages 40 + 9.95 kPa.
  ShearPeak tri(10);
  for (int i = 1; i <= 150; ++i) {
    const double x = i * 0.1;
    tri.add(x * mm, 1e3 * (10.0 - std::abs(x - 10.0)), 1e3 * (40.0 + x));
  }
  EXPECT_NEAR(tri.stress(), 9.75e3, 1e-6);
  EXPECT_NEAR(tri.at(), 10.0 * mm, 1e-12);
  EXPECT_NEAR(tri.normalStress(), 49.95e3, 1e-6);
  // The window ends at 10.4 mm: it still counts as rising until the travel is past
  // 10.4 / 0.9 = 11.56 mm.
  EXPECT_TRUE(tri.rising(11.5 * mm));
  EXPECT_FALSE(tri.rising(11.6 * mm));
  // A flat curve: the first window (0.1..1.0 mm) wins the tie, at 0.6 mm.
  ShearPeak flat(10);
  for (int i = 1; i <= 50; ++i) flat.add(i * 0.1 * mm, 7e3, 10e3);
  EXPECT_NEAR(flat.at(), 0.6 * mm, 1e-12);
  EXPECT_TRUE(flat.rising(1.1 * mm));
  EXPECT_FALSE(flat.rising(5 * mm));
  // A travel of one window that rises throughout: its only window is its peak, and it still
  // rises (its middle, 0.6 mm, lies before 90 % of the travel, its end does not).
  ShearPeak short_travel(10);
  for (int i = 1; i <= 10; ++i) short_travel.add(i * 0.1 * mm, 1e3 * i, 10e3);
  EXPECT_TRUE(short_travel.rising(1.0 * mm));
  // A window of 0 points counts as 1.
  ShearPeak one(0);
  one.add(1 * mm, 3e3, 1e3);
  one.add(2 * mm, 2e3, 1e3);
  EXPECT_NEAR(one.stress(), 3e3, 1e-9);
  EXPECT_NEAR(one.at(), 1 * mm, 1e-12);
}

TEST(BondStrengthFit, BracketsAndBisectsToTheTarget) {
  SoilSpec s = vrtSoil("");
  ASSERT_TRUE(s.materials.hasBonds());
  const double sigma0 = s.materials.bond(s.tilled, s.tilled)->params.critical_normal;
  // A measure that grows as the bond strength to the power 0.6: the target 3.21e5 from
  // 1e5 at factor 1 needs factor (3.21)^(1 / 0.6) = 6.99.
  auto measure = [&](const SoilSpec& x) {
    return 1e5 *
           std::pow(x.materials.bond(x.tilled, x.tilled)->params.critical_normal / sigma0, 0.6);
  };
  const FitResult f = fitBondStrength(s, 3.21e5, 0.05, measure);
  EXPECT_TRUE(f.converged);
  EXPECT_NEAR(f.measured, 3.21e5, 0.05 * 3.21e5);
  EXPECT_GT(f.factor, std::pow(3.21 * 0.95, 1 / 0.6));
  EXPECT_LT(f.factor, std::pow(3.21 * 1.05, 1 / 0.6));
  // Every pair scaled by the same factor, the stiffnesses untouched.
  const BondSpec* fitted = f.materials.bond(s.tilled, s.pan);
  EXPECT_DOUBLE_EQ(fitted->params.critical_shear,
                   f.factor * s.materials.bond(s.tilled, s.pan)->params.critical_shear);
  EXPECT_DOUBLE_EQ(fitted->params.normal_stiffness,
                   s.materials.bond(s.tilled, s.pan)->params.normal_stiffness);
  // Downwards too: a target below the first reading.
  const FitResult g = fitBondStrength(s, 2e4, 0.05, measure);
  EXPECT_NEAR(g.measured, 2e4, 0.05 * 2e4);
  EXPECT_LT(g.factor, 0.1);
  // A measure that saturates cannot reach the target: a clear error, not a wrong answer.
  auto capped = [&](const SoilSpec& x) { return std::min(2e5, measure(x)); };
  EXPECT_THROW(fitBondStrength(s, 1e6, 0.05, capped), DemError);
  SoilSpec loose = s;
  loose.materials.clearBonds();
  try {
    fitBondStrength(loose, 1e5, 0.05, measure);
    FAIL();
  } catch (const DemError& e) {
    EXPECT_NE(std::string(e.what()).find("materials_vrt.yaml: has no bonds"), std::string::npos)
        << e.what();
  }
}

TEST(BondStrengthFit, FitsTheCohesionAndTheTensileStrengthApart) {
  SoilSpec s = vrtSoil("");
  const BondParameters p0 = s.materials.bond(s.tilled, s.tilled)->params;
  // Two linear measures of the bond strengths (sn, ss), as a tension test and a shear box
  // might read them: t = 0.8 sn, c = 0.3 sn + 0.5 ss. For t = 0.2 sigma0 and c = 0.7 sigma0
  // (sigma0 the critical normal stress the file starts from), by hand: sn = 0.2 / 0.8 =
  // 0.25 sigma0, ss = (0.7 - 0.3 x 0.25) / 0.5 = 1.25 sigma0. The factors are on the file's
  // own strengths: 0.25 on the normal, 1.25 sigma0 / tau0 on the shear.
  const double sigma0 = p0.critical_normal, tau0 = p0.critical_shear;
  auto sn = [&](const SoilSpec& x) { return x.materials.bond(x.tilled, x.tilled)->params; };
  auto tension = [&](const SoilSpec& x) { return 0.8 * sn(x).critical_normal; };
  auto cohesion = [&](const SoilSpec& x) {
    return 0.3 * sn(x).critical_normal + 0.5 * sn(x).critical_shear;
  };
  const StrengthFitResult f =
      fitCohesionAndTension(s, 0.7 * sigma0, 0.2 * sigma0, 0.02, cohesion, tension);
  ASSERT_TRUE(f.converged);
  EXPECT_NEAR(f.tensile, 0.2 * sigma0, 0.02 * 0.2 * sigma0);
  EXPECT_NEAR(f.cohesion, 0.7 * sigma0, 0.02 * 0.7 * sigma0);
  const BondParameters fitted = f.materials.bond(s.tilled, s.pan)->params;
  EXPECT_NEAR(fitted.critical_normal / sigma0, 0.25, 0.03 * 0.25);
  EXPECT_NEAR(fitted.critical_shear / sigma0, 1.25, 0.03 * 1.25);
  EXPECT_NEAR(f.normal_factor, 0.25, 0.03 * 0.25);
  EXPECT_NEAR(f.shear_factor, 1.25 * sigma0 / tau0, 0.03 * 1.25 * sigma0 / tau0);
  EXPECT_EQ(fitted.normal_stiffness, p0.normal_stiffness);
  // Rounds of two fits each, the last one moving neither knob.
  ASSERT_GE(f.fits.size(), 4u);
  EXPECT_EQ(f.fits.size() % 2, 0u);
  EXPECT_EQ(f.fits.back().factor, 1.0);
  EXPECT_EQ(f.fits[f.fits.size() - 2].factor, 1.0);
  // A shear box whose bonds break in tension first: above ss = 0.6 sigma0 the cohesion no
  // longer follows the shear strength, so at sn = 0.25 sigma0 it stays at or below
  // 0.3 x 0.25 + 0.5 x 0.6 = 0.375 sigma0, short of 0.7: refused, naming the tensile side.
  auto capped = [&](const SoilSpec& x) {
    return 0.3 * sn(x).critical_normal + 0.5 * std::min(sn(x).critical_shear, 0.6 * sigma0);
  };
  try {
    fitCohesionAndTension(s, 0.7 * sigma0, 0.2 * sigma0, 0.02, capped, tension);
    FAIL();
  } catch (const DemError& e) {
    EXPECT_NE(std::string(e.what()).find("the bonds break in tension first"), std::string::npos)
        << e.what();
  }
  // A tension that the normal strength cannot move (it follows the shear side only) is
  // refused by the tension fit, not answered wrongly.
  auto deaf = [&](const SoilSpec& x) { return 0.8 * sn(x).critical_shear; };
  EXPECT_THROW(fitCohesionAndTension(s, 0.7 * sigma0, 0.2 * sigma0, 0.02, cohesion, deaf),
               DemError);
  // The fit stays put where it starts on its targets: t = 0.8 sigma0, c = 0.3 sigma0 +
  // 0.5 tau0 at factor 1.
  const StrengthFitResult at_start =
      fitCohesionAndTension(s, 0.3 * sigma0 + 0.5 * tau0, 0.8 * sigma0, 0.02, cohesion, tension);
  EXPECT_TRUE(at_start.converged);
  EXPECT_EQ(at_start.fits.size(), 2u);
  EXPECT_EQ(at_start.normal_factor, 1.0);
  EXPECT_EQ(at_start.shear_factor, 1.0);
  // One round allowed: it moves both knobs, so it cannot show that it has converged.
  const StrengthFitResult one =
      fitCohesionAndTension(s, 0.7 * sigma0, 0.2 * sigma0, 0.02, cohesion, tension, {}, 1);
  EXPECT_FALSE(one.converged);
  EXPECT_THROW(fitCohesionAndTension(s, 0.7 * sigma0, 0.0, 0.02, cohesion, tension), DemError);
  EXPECT_THROW(fitCohesionAndTension(s, 0.7 * sigma0, 0.2 * sigma0, 0.02, cohesion, tension, {}, 0),
               DemError);
}

TEST(SoilTests, DensityIsThePouredBedsAtTheAskedPorosity) {
  const std::string dir = tempDir("density");
  SoilSpec s = vrtSoil(dir);
  s.bed.tilled_depth = 0.05;  // thick enough to measure the interiors (a diameter thick,
  s.bed.pan_depth = 0.05;     // 2 diameters off the floor, 1 off the layer below and the top)
  const DensityResult r = densityTest(s);
  EXPECT_NEAR(r.porosity, 0.47, 0.015);
  EXPECT_NEAR(r.pan_porosity, 0.45, 0.015);
  // Bulk density = solid fraction x particle density: 1280 x (1 - 0.47) = 678.4 kg/m^3 within
  // the porosity tolerance (1280 x 0.015 = 19 kg/m^3).
  EXPECT_NEAR(r.bulk_density, 678.4, 19.3);
  EXPECT_NEAR(r.pan_bulk_density, 1500 * 0.55, 1500 * 0.015);
  ASSERT_FALSE(r.slice_porosity.empty());
  for (double n : r.slice_porosity) EXPECT_TRUE(n > 0.2 && n < 1.0) << n;
  std::filesystem::remove_all(dir);
}

TEST(SoilTests, DirectShearGivesCohesionOnlyWithBonds) {
  const std::string dir = tempDir("shear");
  SoilSpec bonded = vrtSoil(dir), loose = vrtSoil(dir);
  loose.materials.clearBonds();
  ShearOptions o;
  o.normal_stress = {10e3, 25e3, 50e3};
  o.length = 0.1;
  o.speed = 0.02;  // the default: at 0.05 m/s the unbonded intercept rises from 3.4 to 5.8 kPa
  o.displacement = 0.02;  // the default 20 %: the unbonded peaks come at 16 mm
  o.consolidate_max = 0.4;
  const ShearResult u = shearTest(loose, o), b = shearTest(bonded, o);
  ASSERT_EQ(u.curves.size(), 3u);
  EXPECT_EQ(u.bonds, 0u);
  // A travel asked for is run as asked (not extended), with the broken bonds per point: none
  // without bonds; with them, a count that only grows (a bond never mends) and ends above 0.
  for (const ShearResult* r : {&u, &b}) {
    for (const auto& c : r->curves) {
      EXPECT_NEAR(c.displacement.back(), 0.02, 1.5e-4);
      ASSERT_EQ(c.broken_bonds.size(), c.displacement.size());
      EXPECT_TRUE(std::is_sorted(c.broken_bonds.begin(), c.broken_bonds.end()));
      if (r == &u) {
        EXPECT_EQ(c.broken_bonds.back(), 0u);
      } else {
        EXPECT_GT(c.broken_bonds.back(), 0u);
      }
    }
  }
  EXPECT_GT(b.bonds, 100u);
  // Unbonded: a frictional material. Its envelope is curved (peak over normal stress 0.65,
  // 0.57, 0.42 at 10, 25, 50 kPa: the loose sample's interlocking counts for more at the
  // lowest stress), so the line's intercept is a few kPa, not 0 (measured 4.0 kPa, 19 % of
  // the largest peak): the bound is 30 % of it. Friction angle: sliding friction 0.5 alone
  // is 26.6 deg; the loose sample contracts, measured 19 deg: the band is 15-45 deg.
  const double peak_max = u.curves.back().peak_shear_stress;
  EXPECT_LT(std::abs(u.cohesion), 0.3 * peak_max) << u.cohesion;
  EXPECT_GT(u.friction_angle_deg, 15.0);
  EXPECT_LT(u.friction_angle_deg, 45.0);
  // The peaks rise with the normal stress.
  EXPECT_LT(u.curves[0].peak_shear_stress, u.curves[1].peak_shear_stress);
  EXPECT_LT(u.curves[1].peak_shear_stress, u.curves[2].peak_shear_stress);
  // Bonded: cohesion clearly above the unbonded one (measured 12.1 against 4.0 kPa: over
  // twice its intercept, and above the unbonded sample's whole peak at the lowest stress).
  EXPECT_GT(b.cohesion, 2.0 * std::abs(u.cohesion)) << b.cohesion << " vs " << u.cohesion;
  EXPECT_GT(b.cohesion, u.curves[0].peak_shear_stress) << b.cohesion;
  // The lid held each normal stress: the mean measured over the curve within 15 %.
  for (const auto& c : b.curves) {
    double m = 0;
    for (double x : c.measured_normal_stress) m += x;
    m /= c.measured_normal_stress.size();
    EXPECT_NEAR(m, c.normal_stress, 0.15 * c.normal_stress);
  }
  ShearOptions two = o;
  two.normal_stress = {5e3, 10e3};
  EXPECT_THROW(shearTest(loose, two), DemError);
  std::filesystem::remove_all(dir);
}

TEST(SoilTests, ConeIndexRisesWithBondStrength) {
  const std::string dir = tempDir("cone");
  SoilSpec weak = vrtSoil(dir), strong = vrtSoil(dir);
  strong.materials.scaleBondStrengths(4.0);
  ConeOptions o;
  o.speed = 0.5;  // faster than ASABE's 30 mm/s, the default: only the ordering is tested
  const ConeResult b = coneTest(weak, o), c = coneTest(strong, o);
  // 3 mean diameters (30 mm) against ASABE's 20.27 mm base.
  EXPECT_NEAR(b.base_diameter, 0.03, 1e-12);
  EXPECT_NEAR(b.scale, 0.03 / 0.02027, 1e-12);
  EXPECT_GT(b.cone_index, 0.0);
  EXPECT_GT(c.cone_index, 1.2 * b.cone_index) << b.cone_index << " " << c.cone_index;
  EXPECT_EQ(b.particles, c.particles);  // the same sample (from the cache), only the bonds differ
  // Readings every millimetre over the whole push (a diameter above the surface, the cone's
  // 56 mm length and the 30 mm tilled layer: 96 mm); the index averages the tilled layer's.
  EXPECT_NEAR(static_cast<double>(b.depth.size()), 96.0, 2.0);
  EXPECT_DOUBLE_EQ(b.depth_from, 0.01);
  EXPECT_DOUBLE_EQ(b.depth_to, 0.03);
  std::filesystem::remove_all(dir);
}

TEST(SoilTests, LiftedCylinderHeapOfUnbondedSoilAndABondedColumn) {
  SoilSpec loose = vrtSoil(""), bonded = vrtSoil("");
  loose.materials.clearBonds();
  bonded.materials.scaleBondStrengths(10.0);
  ReposeOptions o;
  o.diameter = 0.08;
  o.fill_height = 0.08;
  o.lift_speed = 0.1;
  o.settle_max = 0.6;
  const ReposeResult u = reposeTest(loose, o), b = reposeTest(bonded, o);
  // Unbonded VRT soil (mu 0.5, rolling friction 0.6): test_angle_of_repose's dam-break heap
  // lies at 56 deg, and its band of 40-65 deg holds here too (measured 55 deg).
  EXPECT_GT(u.angle_deg, 40.0);
  EXPECT_LT(u.angle_deg, 65.0);
  EXPECT_LT(u.heap_height, 0.07);  // it slumped from the 80 mm column
  ASSERT_GE(u.r.size(), 2u);
  for (size_t k = 1; k < u.h.size(); ++k)
    EXPECT_LE(u.h[k], u.h[k - 1] + 0.005);  // a flank falls outwards
  // Bonded ten times stronger, the column stands: no flank, 90 deg, its height kept.
  EXPECT_DOUBLE_EQ(b.angle_deg, 90.0);
  EXPECT_GT(b.heap_height, 0.07);
}

TEST(SoilTests, BondsTooStiffForTheTimeStepLowerItOrAreRefusedNamingTheMaterials) {
  SoilSpec s = vrtSoil("");
  Simulation sim(s.materials, s.sim);
  sim.particles().add(Vec3(0, 0, 0.01), 0.005, 1280.0, s.tilled);
  sim.particles().add(Vec3(0.0101, 0, 0.01), 0.005, 1280.0, s.tilled);
  sim.bondTouching();
  sim.initialise();
  // The VRT bonds: period 2 pi sqrt(6.70e-4 kg / (1.2e9 x 7.85e-5 N/m)) = 5.3e-4 s; the step
  // from the Rayleigh time is well under half their stable step and stays.
  const double step = sim.dt();
  EXPECT_NO_THROW(requireStableBonds(sim, kVrt));
  EXPECT_EQ(sim.dt(), step);
  EXPECT_NEAR(sim.topology().shortestBondPeriod(sim.particles()), 5.30e-4, 0.02e-4);
  BondSpec stiff = *s.materials.bond(s.tilled, s.tilled);
  stiff.params.normal_stiffness = 1e12;
  s.materials.setBond(s.tilled, s.tilled, stiff);
  // The pair's normal mode now rings fastest: omega^2 = k_n A (1/m + 1/m)
  // = 1e12 x 7.854e-5 x 2 / 6.702e-4 = 2.344e11 s^-2, stable step 2 / omega = 4.131e-6 s.
  auto pair = [&](const SimulationOptions& o) {
    auto sim = std::make_unique<Simulation>(s.materials, o);
    sim->particles().add(Vec3(0, 0, 0.01), 0.005, 1280.0, s.tilled);
    sim->particles().add(Vec3(0.0101, 0, 0.01), 0.005, 1280.0, s.tilled);
    sim->bondTouching();
    sim->initialise();
    return sim;
  };
  // The step from rayleigh_fraction is lowered to half of it.
  auto lowered = pair(s.sim);
  EXPECT_GT(lowered->dt(), 1e-5);
  requireStableBonds(*lowered, kVrt);
  EXPECT_NEAR(lowered->dt(), 0.5 * 4.131e-6, 0.002e-6);
  // A fixed timestep.dt above it is refused, naming the file, the step and the limit.
  SimulationOptions fixed = s.sim;
  fixed.dt = 1e-5;
  auto hard = pair(fixed);
  try {
    requireStableBonds(*hard, kVrt);
    FAIL();
  } catch (const DemError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("materials_vrt.yaml: bonds: the bonded soil's stable step is 4.13"),
              std::string::npos)
        << w;
    EXPECT_NE(w.find("timestep.dt = 1e-05 s is above half of it: give at most 2.06"),
              std::string::npos)
        << w;
  }
}
