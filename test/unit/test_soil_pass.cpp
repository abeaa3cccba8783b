// dem::SoilPass on the tiny bin of test/data/dem_tiny.yaml, its pass shortened to 8 cm: when
// the rotor is lifted, how long the soil lands, the rows and frames it writes, the means
// against the power balance, and a pass saved half-way and resumed in a new engine.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "agri_machine_stack/dem/bond_step.hpp"
#include "agri_machine_stack/dem/checkpoint.hpp"
#include "agri_machine_stack/dem/soil_pass.hpp"
#include "test_dir.hpp"

using namespace agri_machine_stack::dem;

namespace {

constexpr double kSpeed = 1.09, kRpm = 281.5, kDistance = 0.08, kLand = 0.02;

/// The tiny scenario with its output in `name` and the test's own bed cache.
std::string scenario(const std::string& name, const std::string& run_extra = "",
                     double distance = kDistance) {
  const std::string dir = agri_test::tempDir() + "/" + name;
  std::filesystem::create_directories(dir);
  const std::string file = dir + ".yaml";
  std::ofstream(file)
      << "materials: " << AMS_SOURCE_DIR << "/config/dem/materials_vrt.yaml\n"
      << "seed: 3\n"
      << "bed: {length: 0.16, width: 0.12, tilled_depth: 0.03, pan_depth: 0.01}\n"
      << "settle: {ke_per_particle: 1.0e-8, max_time: 0.2, straw_time: 0.03}\n"
      << "straw: {mass_per_area: 0.74962, lengths: [0.05], diameter: 0.008}\n"
      << "tool: {radius: 0.05, blades: 2, blade_height: 0.1, blade_width: 0.03, rpm: " << kRpm
      << ", speed: " << kSpeed << ", depth: 0.02, start_x: -0.06, y: 0.06}\n"
      << "run: {distance: " << distance
      << ", strip_width: 0.12, box_length: 0.05, land_s: " << kLand << run_extra << "}\n"
      << "output: {dir: " << dir
      << ", heightmap_cell: 0.01, vtk_frames: 2, bed_cache: " << agri_test::tempDir() << "/beds}\n";
  return file;
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

SoilPass::Options options(const SoilBinRun& run) {
  SoilPass::Options o;
  o.dir = run.config().dir;
  o.vtk_frames = run.config().vtk_frames;
  o.checkpoint_every_s = 0.0;
  return o;
}

SoilPass::PoseSource byScenario(SoilBinRun& run) {
  const BinRotor* r = &run.rotor();
  return [r](double t) { r->place(t); };
}

/// Summary less what depends on the wall clock, on where the pass was resumed from and on
/// whether this run poured the bed or found it in the cache; as text (a layer too thin to
/// measure has a NaN porosity, written null, and NaN never equals itself).
std::string figures(nlohmann::json j) {
  for (const char* k : {"pass_particle_steps_per_s", "resumed_from", "scenario", "bed_from_cache"})
    j.erase(k);
  return j.dump();
}

}  // namespace

TEST(SoilPass, LiftsAfterTheDistanceLandsAndBalancesThePower) {
  SoilBinRun run(loadSoilBinConfig(scenario("whole")));
  run.prepare();
  SoilPass pass(run, byScenario(run), options(run));
  pass.begin();
  const double dt = run.sim().dt(), t0 = run.passStart();
  // In chunks of 10 ms, as dem_soil_node steps it: the chunks' means weighted by their steps
  // add up to the whole pass's.
  double power_steps = 0.0;
  long steps = 0;
  for (double t = t0 + 0.01; pass.phase() != SoilPass::Phase::kDone; t += 0.01) {
    const ToolLoad l = pass.advanceTo(t);
    power_steps += l.power * l.steps;
    steps += l.steps;
  }
  const nlohmann::json j = pass.finish();
  const long n = j.at("pass_steps").get<long>();
  EXPECT_EQ(steps, n);
  EXPECT_NEAR(power_steps / n, j.at("mean_power_w").get<double>(),
              1e-9 * std::abs(power_steps / n));
  // The rotor works while its axis is short of x0 + distance: distance / speed of pass
  // clock, one step either way.
  EXPECT_NEAR(n * dt, kDistance / kSpeed, 1.0001 * dt);
  // The soil lands for land_s after the lift.
  EXPECT_NEAR(run.sim().time() - t0 - n * dt, kLand, 1.0001 * dt);
  EXPECT_NEAR(j.at("forward_speed_mps").get<double>(), kSpeed, 1e-9);
  EXPECT_NEAR(j.at("rotor_rpm").get<double>(), kRpm, 1e-6);
  // The power the blades deliver is -(F . v + T_axis w) at every step; at constant speeds
  // the means obey the same balance.
  const double w = kRpm * M_PI / 30.0;
  const double p = j.at("mean_power_w").get<double>();
  EXPECT_GT(p, 1.0);  // the blades work soil
  EXPECT_NEAR(p,
              -(j.at("mean_force_n").at(0).get<double>() * kSpeed +
                j.at("mean_axis_torque_nm").get<double>() * w),
              1e-6 * p);
  // tool.csv: a header and a row every 2 ms of the pass (to a step), the first at 2 ms.
  std::ifstream csv(run.config().dir + "/tool.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t_s,force_x_n,force_y_n,force_z_n,axis_torque_nm,power_w");
  double last = 0.0;
  int rows = 0;
  while (std::getline(csv, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    EXPECT_NEAR(t - last, 0.002, 1.0001 * dt) << "row " << rows;
    last = t;
    ++rows;
  }
  EXPECT_EQ(rows, static_cast<int>(std::floor(kDistance / kSpeed / 0.002)));
  // Two frames over the distance (at its start and half-way) and the final one.
  EXPECT_EQ(j.at("vtk_frames_written").get<int>(), 2);
  for (const char* f : {"frame_0.vtk", "frame_1.vtk", "frame_final.vtk", "final.ckpt"})
    EXPECT_TRUE(std::filesystem::exists(run.config().dir + "/" + f)) << f;
  EXPECT_TRUE(j.at("resumed_from").is_null());
  EXPECT_TRUE(j.at("step_profile").is_null());  // output.profile is off by default
}

TEST(SoilPass, OutputProfileSaysWhereThePassStepsWent) {
  std::string file = scenario("profiled");
  {
    std::string text = slurp(file);
    text.replace(text.find("vtk_frames: 2"), 13, "vtk_frames: 0, profile: 1");
    std::ofstream(file) << text;
  }
  SoilBinRun run(loadSoilBinConfig(file));
  run.prepare();
  SoilPass pass(run, byScenario(run), options(run));
  pass.begin();
  const double t0 = run.sim().time(), dt = run.sim().dt();
  while (pass.phase() != SoilPass::Phase::kDone) pass.advanceTo(run.sim().time() + 0.01);
  const nlohmann::json j = pass.finish();
  const nlohmann::json& pr = j.at("step_profile");
  ASSERT_TRUE(pr.is_object()) << j.dump();
  // The phases share the timed steps: each in [0, 1], summing to 1; the pour before begin()
  // is not in them, the pass and its landing are, step for step.
  double sum = 0.0;
  for (const char* k : {"integration", "neighbours", "pairs", "bonds", "walls", "tools"}) {
    const double f = pr.at(k).get<double>();
    EXPECT_GE(f, 0.0) << k;
    EXPECT_LE(f, 1.0) << k;
    sum += f;
  }
  EXPECT_NEAR(sum, 1.0, 1e-9);
  EXPECT_GT(pr.at("pairs").get<double>(), 0.0);
  EXPECT_GT(pr.at("tools").get<double>(), 0.0);  // the rotor works the bed
  EXPECT_EQ(pr.at("steps").get<long>(), std::lround((run.sim().time() - t0) / dt));
  EXPECT_GT(pr.at("timed_s").get<double>(), 0.0);
  EXPECT_GE(pr.at("neighbour_builds").get<long>(), 1);  // the thrown soil moves past the skin
}

TEST(SoilPass, AResumedPassEndsAsTheUninterruptedOne) {
  nlohmann::json whole;
  std::string whole_dir;
  {
    SoilBinRun run(loadSoilBinConfig(scenario("uncut")));
    run.prepare();
    SoilPass pass(run, byScenario(run), options(run));
    pass.begin();
    pass.runToEnd();
    whole = pass.finish();
    whole_dir = run.config().dir;
  }
  const std::string cfg = scenario("cut");
  std::string ckpt, early;
  {
    SoilBinRun run(loadSoilBinConfig(cfg));
    run.prepare();
    SoilPass pass(run, byScenario(run), options(run));
    pass.begin();
    pass.advanceTo(run.passStart() + 0.02);
    early = pass.save("early");
    pass.advanceTo(run.passStart() + 0.04);
    ckpt = pass.save("half");
    pass.advanceTo(run.passStart() + 0.05);  // rows after the checkpoint: cut off on resume
  }
  SoilBinRun run(loadSoilBinConfig(cfg));
  run.prepare();
  SoilPass pass(run, byScenario(run), options(run));
  pass.resume(ckpt, SoilPass::readState(ckpt));
  EXPECT_NE(pass.resumedFrom().find(ckpt), std::string::npos);
  EXPECT_TRUE(pass.runToEnd());
  const nlohmann::json resumed = pass.finish();
  EXPECT_EQ(figures(resumed), figures(whole));
  for (const char* f : {"tool.csv", "tool_parts.csv", "frame_0.vtk", "frame_1.vtk",
                        "frame_final.vtk", "final.ckpt"}) {
    EXPECT_TRUE(slurp(whole_dir + "/" + f) == slurp(run.config().dir + "/" + f)) << f;
  }
}

TEST(SoilPass, AStateThatDoesNotFitIsRefusedNamingTheFile) {
  const std::string cfg = scenario("bad");
  SoilBinRun run(loadSoilBinConfig(cfg));
  run.prepare();
  const std::string dir = run.config().dir;
  SoilPass pass(run, byScenario(run), options(run));
  pass.begin();
  pass.advanceTo(run.passStart() + 0.005);
  const std::string a = pass.save("a");
  pass.advanceTo(run.passStart() + 0.01);
  const std::string b = pass.save("b");
  auto refused = [](const std::function<void()>& f, const std::string& want) {
    try {
      f();
      ADD_FAILURE() << "not refused: " << want;
    } catch (const DemError& e) {
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
    }
  };
  // No state beside the checkpoint, and a state that is not JSON.
  std::filesystem::copy_file(a, dir + "/lone.ckpt");
  refused([&] { SoilPass::readState(dir + "/lone.ckpt"); }, dir + "/lone.pass.json: missing");
  std::ofstream(dir + "/lone.pass.json") << "{ not json";
  refused([&] { SoilPass::readState(dir + "/lone.ckpt"); }, dir + "/lone.pass.json: not JSON");
  // The state of b with the engine of a: another checkpoint's.
  refused([&] { pass.resume(a, SoilPass::readState(b)); }, "dem_time_s");
  // tool.csv shorter than it was at the checkpoint.
  std::ofstream(dir + "/tool.csv") << "t_s\n";
  refused([&] { pass.resume(b, SoilPass::readState(b)); }, dir + "/tool.csv: 4 bytes");
  // A phase this class never writes.
  nlohmann::json s = SoilPass::readState(a);
  s["phase"] = "ploughing";
  loadCheckpoint(run.sim(), a);
  refused([&] { pass.restore(s, "edited.json", a); }, "edited.json: phase \"ploughing\"");
  // A missing key names the file.
  s = SoilPass::readState(a);
  s.erase("sums");
  refused([&] { pass.restore(s, "edited.json", a); }, "edited.json: not a soil pass state");
}

TEST(SoilPass, TheEntryZoneIsLeftOutOfTheWorkedLengthAndTheStripsSoilIsCounted) {
  // The blades first reach in at x = start_x + R = -0.06 + 0.05 m, inside the open end: the
  // worked length starts at the bin's start, or at entry_length where that is further in.
  // A pass of 0.2 m: the blades end at x = -0.06 + 0.2 - 0.05 = 0.09 m.
  SoilBinRun plain(loadSoilBinConfig(scenario("plain", "", 0.2)));
  plain.prepare();
  EXPECT_DOUBLE_EQ(plain.workedX().first, 0.0);
  SoilBinRun entry(loadSoilBinConfig(scenario("entry", ", entry_length: 0.03", 0.2)));
  entry.prepare();
  EXPECT_DOUBLE_EQ(entry.workedX().first, 0.03);
  // It ends where the blades are at the end of the pass: start_x + distance - R.
  EXPECT_NEAR(entry.workedX().second, 0.09, 1e-12);
  ASSERT_FALSE(entry.boxes().empty());
  EXPECT_DOUBLE_EQ(entry.boxes().front().x0, 0.03);
  // Before the pass all of the strip's soil is in it, and the strip's level is the surface's.
  const nlohmann::json j = entry.summary(entry.measure());
  EXPECT_GT(j["strip_soil_before_kg"].get<double>(), 0.0);
  EXPECT_NEAR(j["strip_soil_kept_percent"].get<double>(), 100.0, 1e-9);
  EXPECT_DOUBLE_EQ(j["strip_soil_beside_plus_y_percent"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["strip_soil_beside_minus_y_percent"].get<double>(), 0.0);
  EXPECT_NEAR(j["strip_soil_out_of_bin_percent"].get<double>(), 0.0, 1e-9);
  for (const char* axis : {"x", "y", "z"})
    for (double d : j["strip_soil_displacement_p10_p50_p90_m"][axis].get<std::vector<double>>())
      EXPECT_DOUBLE_EQ(d, 0.0) << axis;
  EXPECT_NEAR(j["strip_surface_level_after_m"].get<double>(),
              j["strip_surface_level_before_m"].get<double>(), 1e-3);
  // Its blades reach 20 mm under a surface about 40 mm high: 20 mm above the floor, less than
  // two 11 mm diameters, so no sill can stand under them (and the run warns).
  EXPECT_TRUE(j["entry_sill_top_m"].is_null());
  // The settled bed is at rest; set moving at 0.2 m/s (over the 0.1 m/s surface limit), all of
  // it counts as still moving, and the heightmap finds no soil: every probe stops on the floor.
  EXPECT_LT(j["soil_moving_percent_at_measure"].get<double>(), 1.0);
  {
    Particles& q = entry.sim().particles();
    for (size_t i = 0; i < q.size(); ++i) q.setVelocity(i, Vec3(0.2, 0.0, 0.0));
    const nlohmann::json moving = entry.summary(entry.measure());
    EXPECT_DOUBLE_EQ(moving["soil_moving_percent_at_measure"].get<double>(), 100.0);
    EXPECT_DOUBLE_EQ(moving["strip_surface_level_after_m"].get<double>(), 0.0);
    for (size_t i = 0; i < q.size(); ++i) q.setVelocity(i, Vec3::Zero());
  }
  // The tiny bed's surface lies near its 40 mm of soil.
  EXPECT_NEAR(j["strip_surface_level_before_m"].get<double>(), 0.04, 0.01);
  // Its tilled soil was poured to about 0.5 (at most 0.01 above the asked 0.5, the pour's
  // measure): under the profilometer's surface the columns are as loose, and as before.
  const double before = j["strip_soil_porosity_before"].get<double>();
  EXPECT_GT(before, 0.4);
  EXPECT_LT(before, 0.6);
  EXPECT_DOUBLE_EQ(j["strip_soil_porosity_after"].get<double>(), before);
}

TEST(SoilPass, AnOpenExitLetsTheToolDriveOutAndItsZoneIsLeftOutOfTheWorkedLength) {
  // The tiny bin is 0.16 m long. A pass of 0.32 m takes the axis from -0.06 to 0.26 m: the
  // blades (R = 0.05 m) end 0.05 m past the open far end. The worked length ends exit_length
  // (0.05 m) before the far end, at 0.11 m, not at the end of the pass (0.21 m, past the bin).
  SoilBinRun run(loadSoilBinConfig(
      scenario("exit", ", entry_length: 0.02, open_exit: 1, exit_length: 0.05", 0.32)));
  run.prepare();
  EXPECT_DOUBLE_EQ(run.workedX().first, 0.02);
  EXPECT_NEAR(run.workedX().second, 0.11, 1e-12);
  for (const auto& b : run.boxes()) EXPECT_LE(b.x1, 0.11 + 1e-12);
  // Both end walls are gone (moved 1 km off, their indices kept); the side walls stay.
  int ends = 0;
  for (const auto& w : run.sim().walls()) {
    if (std::abs(w.normal.x()) > 0.99) {
      ++ends;
      EXPECT_GT(std::abs(w.point.x()), 999.0);
    }
  }
  EXPECT_EQ(ends, 2);
  // Without open_exit the far wall stays where the bin ends.
  SoilBinRun closed(loadSoilBinConfig(scenario("closed", ", exit_length: 0.05", 0.32)));
  closed.prepare();
  bool far_wall = false;
  for (const auto& w : closed.sim().walls())
    far_wall = far_wall || (w.normal.x() < -0.99 && std::abs(w.point.x() - 0.16) < 1e-12);
  EXPECT_TRUE(far_wall);
  EXPECT_NEAR(closed.workedX().second, 0.11, 1e-12);
}

namespace {

/// One PLOW body at 0.4 scale (120 mm working width, 216 mm tall) 60 mm deep in a small bin
/// (0.55 x 0.36 m) of coarse soil: 13 mm spheres of the PLOW clay without its bonds, so that
/// a test sees the body's shape at work, not how a bonded bed holds together. The share edge
/// cuts y in [0.12, 0.24]; `run` is added to the run section.
std::string ploughScenario(const std::string& name, const std::string& run = "") {
  const std::string dir = agri_test::tempDir() + "/" + name;
  std::filesystem::create_directories(dir);
  const std::string file = dir + ".yaml", materials = dir + "/clay.yaml";
  const std::string clay = slurp(std::string(AMS_SOURCE_DIR) + "/config/dem/materials_plow.yaml");
  const size_t bonds = clay.find("\nbonds:");
  if (bonds == std::string::npos) ADD_FAILURE() << "materials_plow.yaml has no bonds section";
  std::ofstream(materials) << clay.substr(0, bonds + 1);
  std::ofstream(file) << "materials: " << materials << "\n"
                      << "seed: 2\n"
                      << "bed: {length: 0.55, width: 0.36, tilled_depth: 0.07, pan_depth: 0.02, "
                         "radius_min: 0.006, radius_max: 0.007, tilled_porosity: 0.42, "
                         "pan_porosity: 0.42}\n"
                      << "settle: {ke_per_particle: 1.0e-7, max_time: 0.15}\n"
                      << "tool: {plough: {theta: 12, delta_theta: 11, scale: 0.4}, speed: 1.1, "
                         "depth: 0.06, start_x: -0.14, y: 0.24}\n"
                      << "run: {" << run
                      << "distance: 0.6, land_s: 0.05, strip_width: 0.12, box_length: 0.1}\n"
                      << "timestep: {rayleigh_fraction: 0.2}\n"
                      << "output: {dir: " << dir
                      << ", vtk_frames: 0, bed_cache: " << agri_test::tempDir() << "/beds}\n";
  return file;
}

/// The body's pass: its slice's displacement aside and on (m).
std::pair<double, double> ploughSlice(SoilBinRun& run, nlohmann::json& j) {
  SoilPass pass(run, byScenario(run), options(run));
  pass.begin();
  EXPECT_TRUE(pass.runToEnd());
  j = pass.finish();
  EXPECT_NEAR(j["plough_working_width_m"].get<double>(), 0.12, 1e-9);
  EXPECT_EQ(j["slice_lateral_displacement_m"].size(), 1u);
  const double aside = j["slice_lateral_displacement_m"][0].get<double>();
  const double on = j["slice_forward_displacement_m"][0].get<double>();
  std::cerr << "[test] slice aside " << aside << " m, on " << on << " m, top layer at "
            << j["slice_top_layer_z_m"][0] << " m, middle " << j["slice_middle_z_m"][0] << " m\n";
  return {aside, on};
}

}  // namespace

TEST(SoilPass, APloughBodyTurnsItsSliceAsideAndAnOpenFurrowTakesMoreOfIt) {
  // The body turns its slice to +y: the slice's centroid moves aside by at least half a
  // working width and on by less than one. A body that pushes its slice the other way (as
  // the mesh in the study's own y did, turning it to -y) fails.
  SoilBinRun closed(loadSoilBinConfig(ploughScenario("plough")));
  closed.prepare();
  // The share edge cuts y in [0.24 - 0.12, 0.24]: the strip is centred on it.
  EXPECT_NEAR(closed.stripY().first, 0.12, 1e-12);
  EXPECT_NEAR(closed.stripY().second, 0.24, 1e-12);
  // The same bed with the last pass's open furrow dug beside the body (run.open_furrow): y
  // from the heel (0.24) one working width on, to the +y wall, 60 mm deep. By hand: 0.55 x
  // 0.12 x 0.06 m of a bed poured at 0.42 porosity, in spheres of 6-7 mm (mean volume
  // 4/3 pi (7^4 - 6^4) / 4 mm^3 = 1.157e-6 m^3): 1,985 particles.
  SoilBinRun open(loadSoilBinConfig(ploughScenario("furrow", "open_furrow: 1, ")));
  open.prepare();
  const size_t dug = closed.sim().particles().size() - open.sim().particles().size();
  EXPECT_NEAR(static_cast<double>(dug), 1985.0, 0.15 * 1985.0);
  // No particle centre is left in the furrow, and the tool's depth is still measured from the
  // surface as poured (the furrow would lower the mean by 60 mm x 0.12 / 0.36 = 20 mm).
  const Particles& p = open.sim().particles();
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.y[i] >= 0.24 && p.y[i] < 0.36 && p.x[i] > 0.0 && p.x[i] < 0.55) {
      ASSERT_LT(p.z[i], open.meanSurface() - 0.06 + 1e-9) << i;
    }
  }
  EXPECT_NEAR(open.meanSurface(), closed.meanSurface(), 1e-9);
  nlohmann::json j, k;
  const auto [aside, on] = ploughSlice(closed, j);
  const double w = 0.12;
  EXPECT_GE(aside, 0.5 * w) << "on " << on << " m";
  EXPECT_LT(on, w) << "aside " << aside << " m";
  EXPECT_TRUE(j["open_furrow_particles_dug"].is_null());
  // Measured 2026-12-20: 71 mm aside and 91 mm on; the body in the study's own y moved the
  // same slice 67 mm the wrong way (-y). The slice's top layer still ends on top here (130 mm
  // against a middle of 92 mm): coarse cohesionless soil flows up the board and over, it does
  // not turn as one slice. So that criterion is reported (slice_top_layer_z_m) but not
  // asserted here.
  EXPECT_GT(j["slice_top_layer_z_m"][0].get<double>(), 0.0);
  EXPECT_GT(j["slice_middle_z_m"][0].get<double>(), 0.0);
  // With room beside it the slice goes further aside, and still less than a working width
  // on. Measured 2026-12-21: 99 mm aside and 83 mm on.
  const auto [aside_open, on_open] = ploughSlice(open, k);
  EXPECT_EQ(k["open_furrow_particles_dug"].get<size_t>(), dug);
  EXPECT_GT(aside_open, aside + 0.01);
  EXPECT_LT(on_open, w);
}

TEST(SoilPass, ABondedBedKeepsTheBondsStepThroughTheLastInitialise) {
  // A soft bonded soil (materials_plant.yaml: G = 1 MPa, stiff bonds), no straw, no fixed
  // step: its Rayleigh step is about four times the bonds' stable step. prepare() initialises
  // the engine again after the bonds are made (the rotor, the open entry); the step must still
  // be the bonds' (half their critical step), not the Rayleigh step the engine takes by itself.
  const std::string dir = agri_test::tempDir() + "/soft";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + ".yaml")
      << "materials: " << AMS_SOURCE_DIR << "/config/dem/materials_plant.yaml\n"
      << "seed: 3\n"
      << "bed: {length: 0.16, width: 0.12, tilled_depth: 0.03, pan_depth: 0.01, tilled_porosity: "
         "0.45}\n"
      << "settle: {ke_per_particle: 1.0e-8, max_time: 0.2}\n"
      << "tool: {radius: 0.05, blades: 2, blade_height: 0.1, blade_width: 0.03, rpm: 281.5, "
         "speed: 1.09, depth: 0.02, start_x: -0.06, y: 0.06}\n"
      << "run: {distance: 0.05, strip_width: 0.12, box_length: 0.05}\n"
      << "output: {dir: " << dir << ", bed_cache: " << agri_test::tempDir() << "/beds}\n";
  SoilBinRun run(loadSoilBinConfig(dir + ".yaml"));
  run.prepare();
  const Simulation& sim = run.sim();
  ASSERT_GT(sim.topology().bondCount(), 0u);
  double rayleigh = 1e300;
  const Particles& p = sim.particles();
  for (size_t i = 0; i < p.size(); ++i)
    rayleigh = std::min(rayleigh, sim.rayleighStep(p.species[i], p.radius[i]));
  const double limit = kBondStepFraction * bondCriticalStep(sim);
  EXPECT_LT(limit, 0.5 * rayleigh);  // the case this test is about
  EXPECT_LE(sim.dt(), limit * (1 + 1e-12));
}
