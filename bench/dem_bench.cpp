// bench/dem_vs_liggghts: the same soil bin in our engine and in LIGGGHTS 3.8 (Debian's
// liggghts), on this machine, in one run: particle-steps per second and their ratio.
// Problem (issue: DEM engine): a 1.0 x 0.25 x 0.20 m box, radii 4.5-5.5 mm, 1280 kg/m^3,
// Hertz-Mindlin, E = 2G(1 + nu) from G = 6e7 Pa, nu = 0.38 (or --youngs 1e7), e = 0.6,
// mu = 0.5; a bed settled to about 0.15 m; then a vertical 20 x 230 x 100 mm plate turning at
// 240 r/min on a 0.1 m radius while moving at 1.2 m/s, 0.15 m deep. Same N, dt and skin.
// Walls and plate use the soil's material in both codes.
#include <omp.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "agri_machine_stack/dem/soil_bin.hpp"
#include "agri_machine_stack/dem/soil_bin_run.hpp"
#include "agri_machine_stack/dem/soil_pass.hpp"
#include "agri_machine_stack/io/run_program.hpp"
#include "machine_ceiling.hpp"

using namespace agri_machine_stack::dem;

namespace {

struct Case {
  std::string name;
  int threads;
  size_t n;
  double dt;
  long steps;
  double ours, theirs;
  StepProfile profile;
  size_t bonds;
  double simulated_s = 0.0, wall_s = 0.0;  ///< vrt_study_depth: the pass timed
  bench::MachineCeiling ceiling{};         ///< 2-thread rows: measured just after the case
};

/// vrt_study_depth (ours only): the VRT pass on the study-depth bin (config/dem/
/// vrt_study_bin.yaml, the study's optimum), its bed from the cache (or poured, untimed), over
/// `distance` m of the rotor's travel and the landing after it. Only the pass is timed.
Case vrtStudyPass(const std::string& scenario, const std::string& dir, double distance,
                  int threads) {
  SoilBinConfig cfg = loadSoilBinConfig(scenario);
  cfg.dir = dir + "/vrt_study_depth";
  cfg.distance = distance;
  cfg.sim.profile = true;  // where its step goes (a few clock reads per step)
  std::filesystem::create_directories(cfg.dir);
  omp_set_num_threads(threads);
  SoilBinRun run(cfg);
  run.prepare();
  const BinRotor& rotor = run.rotor();
  SoilPass::Options po;
  po.dir = cfg.dir;
  po.vtk_frames = 0;
  po.checkpoint_every_s = 0.0;  // none
  po.progress_s = 60.0;
  po.progress = [](const std::string& line) {
    std::cerr << "[bench] vrt_study_depth: " << line << "\n";
  };
  SoilPass pass(
      run, [&rotor](double t) { rotor.place(t); }, po);
  pass.begin();
  const Simulation& sim = run.sim();
  const long step0 = sim.stepCount();
  const auto a = std::chrono::steady_clock::now();
  pass.runToEnd();
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
  const long steps = sim.stepCount() - step0;
  Case c{"vrt_study_depth",
         threads,
         sim.particles().size(),
         sim.dt(),
         steps,
         0.0,
         0.0,
         sim.profile(),  // from pass.begin(), which resets it
         sim.topology().bondCount()};
  c.ours = c.n * static_cast<double>(steps) / sec;
  c.simulated_s = pass.passTime();
  c.wall_s = sec;
  std::fprintf(stderr,
               "[bench] vrt_study_depth, %d thread(s): %zu particles, %zu bonds, %ld steps of "
               "%.3g s in %.0f s: %.3g ms per step, %.0f s of wall time per simulated s\n",
               threads, c.n, c.bonds, steps, c.dt, sec, 1e3 * sec / steps, sec / c.simulated_s);
  return c;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

void writeData(const Simulation& sim, const std::string& path, double axis_z) {
  std::ofstream f(path);
  const Particles& p = sim.particles();
  f.precision(17);
  f << "LIGGGHTS data file from agri_machine_stack, axis_z " << axis_z << "\n\n"
    << p.size() << " atoms\n1 atom types\n\n"
    << "0 1.0 xlo xhi\n0 0.25 ylo yhi\n-0.01 0.40 zlo zhi\n\nAtoms\n\n";
  for (size_t i = 0; i < p.size(); ++i) {
    f << i + 1 << " 1 " << 2 * p.radius[i] << " "
      << p.mass[i] / (4.0 / 3.0 * M_PI * std::pow(p.radius[i], 3)) << " " << p.x[i] << " " << p.y[i]
      << " " << p.z[i] << "\n";
  }
  f << "\nVelocities\n\n";
  for (size_t i = 0; i < p.size(); ++i) {
    f << i + 1 << " " << p.vx[i] << " " << p.vy[i] << " " << p.vz[i] << " " << p.wx[i] << " "
      << p.wy[i] << " " << p.wz[i] << "\n";
  }
}

// Reads back a bed written by writeData (--reuse-bed): the particles at rest and the axis.
bool readData(const std::string& path, Particles& bed, double& axis_z, int species) {
  std::ifstream f(path);
  std::string line;
  if (!std::getline(f, line)) return false;
  const size_t at = line.find("axis_z ");
  if (at == std::string::npos) return false;
  axis_z = std::stod(line.substr(at + 7));
  size_t n = 0;
  while (std::getline(f, line) && line != "Atoms") {
    if (line.find(" atoms") != std::string::npos) n = std::stoul(line);
  }
  std::getline(f, line);
  for (size_t k = 0; k < n && std::getline(f, line); ++k) {
    std::istringstream row(line);
    double id, type, d, rho, x, y, z;
    if (!(row >> id >> type >> d >> rho >> x >> y >> z)) return false;
    bed.add(Vec3(x, y, z), 0.5 * d, rho, species);
  }
  return bed.size() == n && n > 0;
}

void writeStl(const std::vector<Triangle>& tris, const std::string& path) {
  std::ofstream f(path);
  f << "solid plate\n";
  for (const auto& t : tris) {
    const Vec3 n = (t.b - t.a).cross(t.c - t.a).normalized();
    f << "facet normal " << n.x() << " " << n.y() << " " << n.z() << "\nouter loop\n";
    for (const Vec3* v : {&t.a, &t.b, &t.c})
      f << "vertex " << v->x() << " " << v->y() << " " << v->z() << "\n";
    f << "endloop\nendfacet\n";
  }
  f << "endsolid plate\n";
}

std::string liggghtsInput(const std::string& dir, double youngs, double dt, double skin, long steps,
                          bool tool, double axis_z) {
  std::ostringstream s;
  s << "units si\natom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
    << "communicate single vel yes\nread_data " << dir << "/bed.data\n"
    << "neighbor " << skin << " bin\nneigh_modify delay 0\n"
    << "fix m1 all property/global youngsModulus peratomtype " << youngs << "\n"
    << "fix m2 all property/global poissonsRatio peratomtype 0.38\n"
    << "fix m3 all property/global coefficientRestitution peratomtypepair 1 0.6\n"
    << "fix m4 all property/global coefficientFriction peratomtypepair 1 0.5\n"
    << "pair_style gran model hertz tangential history\npair_coeff * *\n"
    << "timestep " << dt << "\nfix gravi all gravity 9.81 vector 0.0 0.0 -1.0\n"
    << "fix w1 all wall/gran model hertz tangential history primitive type 1 zplane 0.0\n"
    << "fix w2 all wall/gran model hertz tangential history primitive type 1 xplane 0.0\n"
    << "fix w3 all wall/gran model hertz tangential history primitive type 1 xplane 1.0\n"
    << "fix w4 all wall/gran model hertz tangential history primitive type 1 yplane 0.0\n"
    << "fix w5 all wall/gran model hertz tangential history primitive type 1 yplane 0.25\n";
  if (tool) {
    s << "fix plate all mesh/surface file " << dir << "/plate.stl type 1\n"
      << "fix wplate all wall/gran model hertz tangential history mesh n_meshes 1 meshes plate\n"
      << "fix mvlin all move/mesh mesh plate linear 1.2 0.0 0.0\n"
      << "fix mvrot all move/mesh mesh plate rotate origin 0.12 0.125 " << axis_z
      << " axis 0 0 1 period 0.25\n";
  }
  s << "fix integr all nve/sphere\nthermo 1000\nrun " << steps << "\n";
  return s.str();
}

double liggghtsRate(const std::string& dir, int ranks, size_t n, long steps) {
  // No shell: mpirun or liggghts with their arguments; the log goes to a file beside.
  std::vector<std::string> args;
  if (ranks > 1) {
    args = {"mpirun", "--allow-run-as-root", "--oversubscribe", "-np", std::to_string(ranks)};
  }
  for (const char* a : {"liggghts", "-in"}) args.emplace_back(a);
  args.push_back(dir + "/in.bench");
  args.emplace_back("-log");
  args.emplace_back("none");
  const agri_machine_stack::io::ProgramOutput run = agri_machine_stack::io::captureProgram(args);
  const std::string log = dir + "/liggghts_" + std::to_string(ranks) + ".log";
  std::ofstream(log) << run.out << run.err;
  std::smatch m;
  if (run.status != 0 ||
      !std::regex_search(run.out, m, std::regex("Loop time of ([0-9.eE+-]+) on"))) {
    std::cerr << "liggghts failed (exit status " << run.status << "); see " << log << "\n";
    return 0.0;
  }
  return static_cast<double>(n) * steps / std::stod(m[1]);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"DEM speed against LIGGGHTS on the same soil bin"};
  double youngs = 2 * 6e7 * 1.38, settle_time = 0.15, length = 1.0;
  long steps = 1000;
  std::string json_path, dir = "_build/bench_dem";
  bool ours_only = false, reuse_bed = false;
  double vrt_distance = 0.3;
  std::string vrt_scenario = "config/dem/vrt_study_bin.yaml";
  app.add_option("--youngs", youngs, "Young's modulus (Pa); default 2 G (1 + nu) = 1.656e8");
  app.add_option("--steps", steps, "steps timed per case (default 1000)");
  app.add_option("--settle", settle_time, "settling time before timing (s, default 0.15)");
  app.add_option("--length", length, "bin length (m, default 1.0; smaller for a quick look)");
  app.add_option("--json", json_path, "write the cases as JSON");
  app.add_option("--dir", dir, "work folder");
  app.add_flag("--ours-only", ours_only, "skip LIGGGHTS (a quick look at our rates)");
  app.add_flag("--reuse-bed", reuse_bed, "reuse the settled bed of an earlier run in --dir");
  app.add_option("--vrt-distance", vrt_distance,
                 "vrt_study_depth: the rotor's travel timed (m, default 0.3; 0: leave the case "
                 "out; the scenario's whole pass: 0.82)");
  app.add_option("--vrt-scenario", vrt_scenario,
                 "vrt_study_depth: the study-depth VRT scenario (default "
                 "config/dem/vrt_study_bin.yaml)");
  CLI11_PARSE(app, argc, argv);
  // The study-depth scenario is read first: a bad one stops the benchmark before the bed.
  if (!(vrt_distance >= 0.0)) {
    std::cerr << "dem_bench: error: --vrt-distance " << vrt_distance << ": must be >= 0 m\n";
    return 2;
  }
  if (vrt_distance > 0.0) {
    try {
      (void)loadSoilBinConfig(vrt_scenario);
    } catch (const std::exception& e) {
      std::cerr << "dem_bench: error: --vrt-scenario: " << e.what() << "\n";
      return 2;
    }
  }
  std::filesystem::create_directories(dir);
  dir = std::filesystem::absolute(dir).string();  // LIGGGHTS reads its files by this path
  MaterialTable m;
  const double g = youngs / (2 * 1.38);
  const int soil = m.addSpecies({"soil", 1280.0, g, 0.38});
  m.setInteraction(soil, soil, {0.6, 0.5, 0.0});
  m.finalise();
  SimulationOptions o;
  Simulation sim(m, o);
  BedSpec b;
  b.length = length;
  b.width = 0.25;
  b.pan_depth = 0.0;
  b.tilled_depth = 0.19;
  b.tilled_porosity = 0.45;
  generateBed(sim, b, soil, soil, soil);
  sim.initialise();
  Particles bed;
  double axis_z = 0.0;
  if (reuse_bed && readData(dir + "/bed.data", bed, axis_z, soil)) {
    std::cerr << "[bench] reusing " << dir << "/bed.data (" << bed.size() << " particles)\n";
  } else {
    std::cerr << "[bench] " << sim.particles().size() << " particles, dt " << sim.dt()
              << " s, skin " << sim.neighbors().skin() << " m; settling " << settle_time << " s\n";
    settle(sim, 0.0, settle_time);
    double top = 0.0;
    for (size_t i = 0; i < sim.particles().size(); ++i) top = std::max(top, sim.particles().z[i]);
    // Carve the plate's start position out of the bed (both codes start clear of it, without
    // contact history), then keep the bed at rest.
    axis_z = top - 0.15 + 0.115;
    {
      const Particles& p = sim.particles();
      for (size_t i = 0; i < p.size(); ++i) {
        const Vec3 c = p.position(i) - Vec3(0.12 + 0.1, 0.125, axis_z);
        const double r = p.radius[i] + 0.001;
        if (std::abs(c.x()) < 0.05 + r && std::abs(c.y()) < 0.01 + r && std::abs(c.z()) < 0.115 + r)
          continue;
        const size_t k = bed.add(p.position(i), p.radius[i], 1280.0, soil);
        (void)k;
      }
    }
    {
      Simulation rest(m, o);
      for (int w = 0; w < 5; ++w) rest.addWall(sim.walls()[w]);
      rest.particles() = bed;
      rest.initialise();
      settle(rest, 0.0, 0.01);
      bed = rest.particles();
      for (size_t i = 0; i < bed.size(); ++i) {
        bed.setVelocity(i, Vec3::Zero());
        bed.setSpin(i, Vec3::Zero());
      }
      rest.particles() = bed;
      writeData(rest, dir + "/bed.data", axis_z);
    }
  }
  // Plate: 20 (x) x 230 (radial) x 100 (z) mm? The issue: a vertical 20 x 230 x 100 mm plate on
  // a 0.1 m radius: 20 mm thick, 230 mm tall, 100 mm wide, centred 0.1 m from the axis.
  std::vector<Triangle> plate = boxMesh(Vec3(0.1, 0.02, 0.23));
  for (auto& t : plate)
    for (Vec3* v : {&t.a, &t.b, &t.c}) *v += Vec3(0.12 + 0.1, 0.125, axis_z);
  writeStl(plate, dir + "/plate.stl");
  std::vector<Case> cases;
  for (const std::string kind : {"settled", "tool", "bonded"}) {
    const bool tool = kind == "tool", bonded = kind == "bonded";
    std::shared_ptr<ToolMesh> mesh;
    if (tool) {
      std::vector<Triangle> local = boxMesh(Vec3(0.1, 0.02, 0.23));
      for (auto& t : local)
        for (Vec3* v : {&t.a, &t.b, &t.c}) v->x() += 0.1;
      mesh = std::make_shared<ToolMesh>("plate", local, soil);
    }
    const double w = 240 * M_PI / 30;
    auto place = [&](double t) {
      if (!mesh) return;
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = Eigen::AngleAxisd(w * t, Vec3::UnitZ()).toRotationMatrix();
      pose.translation() = Vec3(0.12 + 1.2 * t, 0.125, axis_z);
      mesh->setMotion(pose, Vec3(1.2, 0, 0), Vec3(0, 0, w));
    };
    std::ofstream(dir + "/in.bench")
        << liggghtsInput(dir, youngs, sim.dt(), sim.neighbors().skin(), steps, tool, axis_z);
    for (int threads : {1, 2}) {
      // The same start for each thread count: a fresh copy of the bed.
      SimulationOptions timed = o;
      timed.profile = true;
      Simulation r(m, timed);
      for (int k = 0; k < 5; ++k) r.addWall(sim.walls()[k]);
      if (mesh) r.addTool(mesh);
      r.particles() = bed;
      // Bonded: parallel bonds between the touching particles (the defaults of
      // BondParameters, pairs closer than 0.5 mm), as the soil bins bond their beds.
      const size_t bonds = bonded ? r.bondTouching(soil, BondParameters(), 0.0005) : 0;
      omp_set_num_threads(threads);
      place(0.0);
      r.initialise();
      const double t0 = r.time();
      const auto a = std::chrono::steady_clock::now();
      long contacts = 0;
      for (long k = 0; k < steps; ++k) {
        place(r.time() + r.dt() - t0);
        contacts += r.step().contacts;
      }
      const double sec =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
      Case c{kind, threads, r.particles().size(), sim.dt(), steps, 0.0, 0.0, r.profile(), bonds};
      c.ours = c.n * static_cast<double>(steps) / sec;
      const StepProfile& pr = c.profile;
      std::fprintf(stderr,
                   "[bench] %s, %d thread(s): %.3g ms per step: pairs %.0f %%, walls %.0f %%, "
                   "tools %.0f %%, bonds %.0f %%, neighbours %.0f %%, integration %.0f %%; "
                   "%zu listed pairs, %.0f contacts per step, %ld list builds, %zu bonds\n",
                   kind.c_str(), threads, 1e3 * sec / steps, 100 * pr.pairs / pr.total(),
                   100 * pr.walls / pr.total(), 100 * pr.tools / pr.total(),
                   100 * pr.bonds / pr.total(), 100 * pr.neighbours / pr.total(),
                   100 * pr.integration / pr.total(), r.neighbors().pairs().size(),
                   static_cast<double>(contacts) / steps, r.neighbors().builds(), bonds);
      if (!ours_only && !bonded) c.theirs = liggghtsRate(dir, threads, c.n, steps);
      if (threads > 1) {
        c.ceiling = bench::measureMachineCeiling();
        std::fprintf(stderr,
                     "[bench] the machine's own 2-thread scaling: %.2f compute, %.2f memory\n",
                     c.ceiling.compute, c.ceiling.memory);
      }
      cases.push_back(c);
    }
  }
  if (vrt_distance > 0.0) {
    try {
      cases.push_back(vrtStudyPass(vrt_scenario, dir, vrt_distance, omp_get_num_procs()));
    } catch (const std::exception& e) {
      std::cerr << "dem_bench: error: vrt_study_depth (" << vrt_scenario << "): " << e.what()
                << "\n";
      return 1;
    }
  }
  nlohmann::json out = nlohmann::json::array();
  std::printf("%-8s %7s %8s %10s %6s %14s %14s %7s %8s\n", "case", "threads", "N", "dt", "steps",
              "ours p-s/s", "liggghts p-s/s", "ratio", "scaling");
  auto rateOf = [&](const std::string& name, int threads) {
    for (const auto& c : cases)
      if (c.name == name && c.threads == threads) return c.ours;
    return 0.0;
  };
  for (const auto& c : cases) {
    nlohmann::json row = {{"case", c.name},
                          {"threads", c.threads},
                          {"n_particles", c.n},
                          {"dt", c.dt},
                          {"steps", c.steps},
                          {"ours_particle_steps_per_s", c.ours},
                          {"liggghts_particle_steps_per_s", nullptr},
                          {"ratio", nullptr},
                          {"scaling", nullptr}};
    if (c.theirs > 0) {
      row["liggghts_particle_steps_per_s"] = c.theirs;
      row["ratio"] = c.ours / c.theirs;
    }
    // 2-thread rate / (2 x 1-thread rate), the same case in this run.
    const double one = rateOf(c.name, 1);
    if (c.threads > 1 && one > 0) row["scaling"] = c.ours / (c.threads * one);
    if (c.ceiling.compute > 0) {
      row["machine_scaling"] = {{"compute", c.ceiling.compute}, {"memory", c.ceiling.memory}};
    }
    if (c.name == "bonded") {
      row["bonds"] = c.bonds;
      row["cost_vs_settled"] = rateOf("settled", c.threads) / c.ours;  // time per step, x
    }
    if (c.name == "vrt_study_depth") {
      row["bonds"] = c.bonds;
      row["simulated_s"] = c.simulated_s;
      row["wall_s"] = c.wall_s;
      row["wall_s_per_simulated_s"] = c.wall_s / c.simulated_s;
    }
    const StepProfile& pr = c.profile;
    if (!(pr.total() > 0)) {
      row["profile_fraction"] = nullptr;
    } else {
      row["profile_fraction"] = {
          {"pairs", pr.pairs / pr.total()},           {"bonds", pr.bonds / pr.total()},
          {"walls", pr.walls / pr.total()},           {"tools", pr.tools / pr.total()},
          {"neighbours", pr.neighbours / pr.total()}, {"integration", pr.integration / pr.total()}};
    }
    out.push_back(row);
    auto num = [](const nlohmann::json& v, const char* f) {
      return v.is_null() ? std::string("-") : fmt(f, v.get<double>());
    };
    std::printf("%-8s %7d %8zu %10.3g %6ld %14.3g %14s %7s %8s\n", c.name.c_str(), c.threads, c.n,
                c.dt, c.steps, c.ours, num(row["liggghts_particle_steps_per_s"], "%.3g").c_str(),
                num(row["ratio"], "%.2f").c_str(), num(row["scaling"], "%.2f").c_str());
  }
  std::printf(
      "memory: %zu bytes of particle state per particle, %zu of the pair loop's packed copies "
      "(plus per neighbour pair 8 bytes of indices, 24 of history and a one-byte flag, and 32 "
      "for the list before, kept for the next rebuild); %zu bytes per bond, and %zu for its "
      "loads and lists in the step while it is intact\n",
      Particles::bytesPerParticle(), sizeof(PairPosition) + sizeof(PairMotion) + sizeof(PairLoad),
      Topology::bytesPerBond(), Simulation::bytesPerBondLoad());
  if (!json_path.empty()) std::ofstream(json_path) << out.dump(2) << "\n";
  return 0;
}
