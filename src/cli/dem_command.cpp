// `agri dem run SCENARIO.yaml`: a soil bin from the command line: generate and settle the
// bed, lay straw, drive a rotor through it, write the measurements, VTK frames and a
// summary, with a progress line. SIGINT writes a checkpoint; --resume continues from one.
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <memory>
#include <nlohmann/json.hpp>

#include "agri_machine_stack/cli/commands.hpp"
#include "agri_machine_stack/cli/dem_rotor.hpp"
#include "agri_machine_stack/dem/checkpoint.hpp"
#include "agri_machine_stack/dem/materials_yaml.hpp"
#include "agri_machine_stack/dem/soil_bin.hpp"
#include "agri_machine_stack/quality/seedbed_indices.hpp"

namespace agri_machine_stack {
namespace cli {
namespace {

std::atomic<bool> g_interrupted{false};
void onSigint(int) { g_interrupted = true; }

std::string folderOf(const std::string& p) {
  const auto s = p.find_last_of('/');
  return s == std::string::npos ? "." : p.substr(0, s);
}

double num(const YAML::Node& n, const char* key, double def, const std::string& file, const std::string& where) {
  if (!n || !n[key]) return def;
  try {
    return n[key].as<double>();
  } catch (const YAML::Exception&) {
    throw dem::DemError(file + ": " + where + "." + key + " must be a number");
  }
}

void writeHeightmap(const dem::Heightmap& h, const std::string& path) {
  std::ofstream f(path);
  f << "# surface height (m): the highest soil particle top (z + r) whose centre lies in the cell, soil in flight (after the pass: faster than output.surface_max_speed) left out; empty cells blank\n";
  f << "x_m,y_m,z_m\n";
  for (int j = 0; j < h.ny; ++j) {
    for (int i = 0; i < h.nx; ++i) {
      const size_t c = static_cast<size_t>(j) * h.nx + i;
      f << h.x0 + (i + 0.5) * h.cell << "," << h.y0 + (j + 0.5) * h.cell << ",";
      if (h.valid[c]) f << h.height[c];
      f << "\n";
    }
  }
}

/// Flatness (mm) of transverse lines (along y) of the heightmap between x0 and x1.
double flatnessMm(const dem::Heightmap& h, double x0, double x1, double y0, double y1, int& lines) {
  std::vector<std::vector<double>> ls;
  for (int i = 0; i < h.nx; ++i) {
    const double x = h.x0 + (i + 0.5) * h.cell;
    if (x < x0 || x > x1) continue;
    std::vector<double> l;
    for (int j = 0; j < h.ny; ++j) {
      const double y = h.y0 + (j + 0.5) * h.cell;
      const size_t c = static_cast<size_t>(j) * h.nx + i;
      if (y >= y0 && y <= y1 && h.valid[c]) l.push_back(h.height[c]);
    }
    if (l.size() >= 2) ls.push_back(l);
  }
  lines = static_cast<int>(ls.size());
  return ls.empty() ? 0.0 : 1000.0 * quality::seedbedFlatness(ls);
}

/// Refuses keys the scenario format does not have (a misspelt key would otherwise run on
/// silently with its default), naming the file and the key.
void checkKeys(const YAML::Node& sc, const std::string& file) {
  static const std::map<std::string, std::set<std::string>> known = {
      {"", {"materials", "seed", "bed", "settle", "straw", "tool", "run", "timestep", "output", "active_region"}},
      {"bed", {"length", "width", "tilled_depth", "pan_depth", "radius_min", "radius_max", "tilled_porosity", "pan_porosity"}},
      {"settle", {"ke_per_particle", "max_time", "straw_time"}},
      {"straw", {"mass_per_area", "lengths", "diameter"}},
      {"tool", {"urdf", "rotor", "radius", "blades", "blade_height", "blade_thickness", "blade_width", "rpm", "speed",
                "depth", "start_x", "y"}},
      {"run", {"distance", "land_s", "strip_width", "box_length", "open_entry"}},
      {"timestep", {"rayleigh_fraction", "dt", "max_speed", "reorder_every"}},
      {"output", {"dir", "heightmap_cell", "surface_max_speed", "vtk_frames", "progress_s", "checkpoint_every_s"}},
      {"active_region", {"margin", "rest_speed", "update_every"}}};
  if (!sc.IsMap()) throw dem::DemError(file + ": a scenario is a map of sections");
  for (const auto& kv : sc) {
    const std::string k = kv.first.as<std::string>();
    if (!known.at("").count(k)) throw dem::DemError(file + ": unknown key \"" + k + "\"");
    if (k == "materials" || k == "seed") continue;
    if (!kv.second.IsMap()) throw dem::DemError(file + ": \"" + k + "\" must be a map");
    for (const auto& inner : kv.second) {
      const std::string ik = inner.first.as<std::string>();
      if (!known.at(k).count(ik)) throw dem::DemError(file + ": unknown key \"" + k + "." + ik + "\"");
    }
  }
}

/// Every straw as the segment between its end spheres' centres (for plots before/after).
void writeStraw(const dem::Simulation& sim, const std::string& path) {
  std::ofstream f(path);
  f << "straw,x0_m,y0_m,z0_m,x1_m,y1_m,z1_m,mass_kg\n";
  const auto& p = sim.particles();
  for (size_t k = 0; k < sim.clumps().size(); ++k) {
    const auto& c = sim.clumps()[k];
    if (c.members.empty()) continue;
    const uint32_t a = c.members.front(), b = c.members.back();
    f << k << "," << p.x[a] << "," << p.y[a] << "," << p.z[a] << "," << p.x[b] << "," << p.y[b] << "," << p.z[b] << ","
      << c.mass << "\n";
  }
}

struct RunOptions {
  std::string scenario, resume;
};

nlohmann::json runDem(const RunOptions& o, bool print) {
  const std::string& file = o.scenario;
  YAML::Node sc;
  try {
    sc = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw dem::DemError(file + ": " + e.what());
  }
  checkKeys(sc, file);
  if (!sc["materials"]) throw dem::DemError(file + ": needs \"materials\" (a config/dem/materials_*.yaml)");
  std::string mpath = sc["materials"].as<std::string>();
  if (mpath[0] != '/') mpath = folderOf(file) + "/" + mpath;
  dem::MaterialTable mat = dem::loadMaterials(mpath);
  const int tilled = mat.index("tilled"), pan = mat.index("pan"), tool = mat.index("tool"), straw = mat.index("straw");
  dem::SimulationOptions so;
  so.rayleigh_fraction = num(sc["timestep"], "rayleigh_fraction", 0.2, file, "timestep");
  so.dt = num(sc["timestep"], "dt", 0.0, file, "timestep");
  so.max_speed = num(sc["timestep"], "max_speed", so.max_speed, file, "timestep");
  so.reorder_every = static_cast<long>(num(sc["timestep"], "reorder_every", static_cast<double>(so.reorder_every), file, "timestep"));
  // The active region applies to the pass only: the bed settles everywhere first.
  dem::ActiveRegionOptions window;
  if (const YAML::Node ar = sc["active_region"]) {
    window.enabled = true;
    window.margin = num(ar, "margin", window.margin, file, "active_region");
    window.rest_speed = num(ar, "rest_speed", window.rest_speed, file, "active_region");
    window.update_every = static_cast<long>(num(ar, "update_every", static_cast<double>(window.update_every), file, "active_region"));
    if (!(window.margin > 0) || !(window.rest_speed >= 0) || window.update_every < 1) {
      throw dem::DemError(file + ": active_region needs margin > 0 m, rest_speed >= 0 m/s, update_every >= 1");
    }
  }
  if (!(so.max_speed > 0) || so.reorder_every < 0) throw dem::DemError(file + ": timestep.max_speed must be > 0 and reorder_every >= 0");
  dem::Simulation sim(mat, so);

  dem::BedSpec bed;
  const YAML::Node b = sc["bed"];
  bed.length = num(b, "length", bed.length, file, "bed");
  bed.width = num(b, "width", bed.width, file, "bed");
  bed.tilled_depth = num(b, "tilled_depth", bed.tilled_depth, file, "bed");
  bed.pan_depth = num(b, "pan_depth", bed.pan_depth, file, "bed");
  bed.radius_min = num(b, "radius_min", bed.radius_min, file, "bed");
  bed.radius_max = num(b, "radius_max", bed.radius_max, file, "bed");
  bed.tilled_porosity = num(b, "tilled_porosity", bed.tilled_porosity, file, "bed");
  bed.pan_porosity = num(b, "pan_porosity", bed.pan_porosity, file, "bed");
  bed.seed = static_cast<uint64_t>(num(sc, "seed", 1, file, "scenario"));
  const dem::BedInfo info = dem::generateBed(sim, bed, tilled, pan, tool);

  const YAML::Node out = sc["output"];
  const std::string dir = out && out["dir"] ? out["dir"].as<std::string>() : "results/dem";
  std::system(("mkdir -p '" + dir + "'").c_str());
  const double cell = num(out, "heightmap_cell", 0.01, file, "output");
  const int vtk_frames = static_cast<int>(num(out, "vtk_frames", 4, file, "output"));
  const double progress_s = num(out, "progress_s", 2.0, file, "output");
  const auto wall0 = std::chrono::steady_clock::now();
  auto wall = [&]() { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); };

  const YAML::Node st = sc["settle"];
  const YAML::Node tl = sc["tool"];
  const YAML::Node sw = sc["straw"];
  DemRotor rotor = makeDemRotor(tl, file, folderOf(file), bed.width, tool);
  const double depth = num(tl, "depth", 0.15, file, "tool");
  const double distance = num(sc["run"], "distance", 0.3, file, "run");
  const double strip = num(sc["run"], "strip_width", 0.25, file, "run");
  if (!(distance > 0)) throw dem::DemError(file + ": run.distance must be > 0 m");

  double settle_time = 0.0;
  size_t n_straw = 0;
  double surface = 0.0;
  sim.initialise();
  std::cerr << "[dem] " << sim.particles().size() << " particles, dt = " << sim.dt() << " s; settling\n";
  settle_time = dem::settle(sim, num(st, "ke_per_particle", 1e-8, file, "settle"), num(st, "max_time", 0.4, file, "settle"));
  // Tracer sublayers of the settled tilled layer (PLOW eq 15): 0 = the top third.
  std::vector<int> tracer(sim.particles().size(), -1);
  double tilled_top = 0.0, tilled_bottom = 1e9;
  // Particles are found by id: the engine sorts its arrays by cell now and then.
  const auto& pid = sim.particles().id;
  auto inBed = [&](size_t i) { return pid[i] >= info.first && pid[i] < info.first + info.count; };
  for (size_t i = 0; i < sim.particles().size(); ++i) {
    if (!inBed(i) || sim.particles().species[i] != tilled) continue;
    tilled_top = std::max(tilled_top, sim.particles().z[i]);
    tilled_bottom = std::min(tilled_bottom, sim.particles().z[i]);
  }
  for (size_t i = 0; i < sim.particles().size(); ++i) {
    if (!inBed(i) || sim.particles().species[i] != tilled) continue;
    const double f = (tilled_top - sim.particles().z[i]) / std::max(1e-9, tilled_top - tilled_bottom);
    tracer[pid[i]] = std::min(2, static_cast<int>(3.0 * f));
  }
  if (sw) {
    dem::StrawSpec ss;
    ss.mass_per_area = num(sw, "mass_per_area", ss.mass_per_area, file, "straw");
    if (sw["lengths"]) ss.lengths = sw["lengths"].as<std::vector<double>>();
    ss.diameter = num(sw, "diameter", ss.diameter, file, "straw");
    ss.x1 = bed.length;
    ss.y1 = bed.width;
    ss.seed = bed.seed + 1;
    n_straw = dem::layStraw(sim, ss, straw);
    sim.initialise();
    settle_time += dem::settle(sim, num(st, "ke_per_particle", 1e-8, file, "settle"), num(st, "straw_time", 0.15, file, "settle"));
  }
  for (size_t i = 0; i < sim.particles().size(); ++i) if (inBed(i)) surface = std::max(surface, sim.particles().z[i] + sim.particles().radius[i]);
  const double mean_surface = [&]() {
    const auto h = dem::surfaceHeightmap(sim, 0, bed.length, 0, bed.width, cell, {tilled, pan});
    double s = 0; int n = 0;
    for (size_t c = 0; c < h.height.size(); ++c) if (h.valid[c]) { s += h.height[c]; ++n; }
    return n ? s / n : surface;
  }();
  const auto before = dem::surfaceHeightmap(sim, 0, bed.length, 0, bed.width, cell, {tilled, pan});
  writeHeightmap(before, dir + "/heightmap_before.csv");
  writeStraw(sim, dir + "/straw_before.csv");
  // Straw boxes along the worked strip (the study's bins 600 mm apart; shorter here).
  std::vector<dem::Box> boxes;
  const double bx = num(sc["run"], "box_length", 0.1, file, "run");
  for (double x = std::max(0.0, rotor.x0 + rotor.radius); x + bx <= std::min(bed.length, rotor.x0 + distance - rotor.radius); x += bx) {
    boxes.push_back({x, x + bx, rotor.y - 0.5 * strip, rotor.y + 0.5 * strip, -1.0, 10.0});
  }
  std::vector<double> straw_before;
  for (const auto& bx_ : boxes) straw_before.push_back(static_cast<double>(dem::strawInBox(sim, bx_).first));

  // The rotor: blades are boxes whose outer edge lies at the tip radius.
  rotor.z_bottom = mean_surface - depth;
  sim.addTool(rotor.mesh);
  // The rotor enters through the bin's open start: the x = 0 end wall goes before the pass
  // (a blade sweeping through a wall would crush the soil against it). Moved far off rather
  // than removed, so the walls keep their indices.
  const bool open_entry = num(sc["run"], "open_entry", 1.0, file, "run") != 0.0;
  if (open_entry) {
    for (auto& w : sim.walls()) {
      if (w.normal.x() > 0.99 && std::abs(w.point.x()) < 1e-12) w.point.x() = -1e3;
    }
  }
  const double t_pass0 = sim.time();
  rotor.place(0.0);
  sim.initialise();
  if (window.enabled) sim.setActiveRegion(window);
  if (!o.resume.empty()) {
    dem::loadCheckpoint(sim, o.resume);
    std::cerr << "[dem] resumed from " << o.resume << " at t = " << sim.time() << " s\n";
  }
  std::signal(SIGINT, onSigint);
  // After the pass the rotor is lifted clear and the thrown soil and straw land for
  // run.land_s before anything is measured.
  const double land = num(sc["run"], "land_s", 0.1, file, "run");
  if (!(land >= 0)) throw dem::DemError(file + ": run.land_s must be >= 0 s");
  const double t_pass_end = t_pass0 + distance / rotor.speed;
  rotor.lift_after = distance / rotor.speed;
  const double t_end = t_pass_end + land;
  std::ofstream tcsv(dir + "/tool.csv", o.resume.empty() ? std::ios::trunc : std::ios::app);
  if (o.resume.empty()) tcsv << "t_s,force_x_n,force_y_n,force_z_n,axis_torque_nm,power_w\n";
  const long steps_total = static_cast<long>((t_end - sim.time()) / sim.dt());
  const long frame_every = vtk_frames > 0 ? std::max(1L, steps_total / vtk_frames) : 0;
  const long sample_every = std::max(1L, static_cast<long>(0.002 / sim.dt()));
  double last_progress = wall(), torque_sum = 0, power_sum = 0;
  long samples = 0, frame = 0, pass_steps = 0;
  const double wall_pass0 = wall();
  const double ckpt_every = num(out, "checkpoint_every_s", 0.05, file, "output");
  const std::string ckpt_path = dir + "/checkpoint.ckpt";
  double next_ckpt = sim.time() + ckpt_every, last_ckpt_t = -1.0, active_sum = 0.0;
  long active_samples = 0;
  while (sim.time() < t_end) {
    rotor.place(sim.time() + sim.dt() - t_pass0);
    try {
      sim.step();
    } catch (const dem::DemError& e) {
      // A blow-up: the periodic checkpoint before it is kept (the run never overwrites it
      // with a bad state).
      throw dem::DemError(std::string(e.what()) + (last_ckpt_t >= 0 ? "; the last good checkpoint is " + ckpt_path +
                                                                           " (t = " + std::to_string(last_ckpt_t) + " s)"
                                                                     : "; no checkpoint was written before it"));
    }
    if (ckpt_every > 0 && sim.time() >= next_ckpt) {
      dem::saveCheckpoint(sim, ckpt_path);
      last_ckpt_t = sim.time();
      next_ckpt += ckpt_every;
    }
    ++pass_steps;
    if (pass_steps % sample_every == 0 && sim.time() <= t_pass_end) {
      dem::Vec3 f = dem::Vec3::Zero();
      double tq = 0, pw = 0;
      f = rotor.mesh->force;
      tq = rotor.mesh->axisTorque();
      pw = rotor.mesh->power();
      tcsv << sim.time() - t_pass0 << "," << f.x() << "," << f.y() << "," << f.z() << "," << tq << "," << pw << "\n";
      torque_sum += tq;
      power_sum += pw;
      ++samples;
      active_sum += static_cast<double>(sim.activeCount()) / sim.particles().size();
      ++active_samples;
    }
    if (frame_every > 0 && pass_steps % frame_every == 0) {
      dem::writeVtk(sim, dir + "/frame_" + std::to_string(frame++) + ".vtk");
    }
    if (wall() - last_progress > progress_s) {
      last_progress = wall();
      const double rate = pass_steps / (wall() - wall_pass0);
      std::cerr << std::fixed << std::setprecision(3) << "[dem] t = " << sim.time() - t_pass0 << " / "
                << t_end - t_pass0 << " s, " << std::setprecision(0) << rate << " steps/s, "
                << rate * sim.particles().size() << " particle-steps/s, ETA "
                << (t_end - sim.time()) / sim.dt() / rate << " s\n";
    }
    if (g_interrupted) {
      dem::saveCheckpoint(sim, dir + "/interrupted.ckpt");
      std::cerr << "[dem] interrupted: checkpoint " << dir << "/interrupted.ckpt (resume with --resume)\n";
      std::exit(130);
    }
  }
  std::signal(SIGINT, SIG_DFL);
  // Surface after the pass: soil still in flight (faster than output.surface_max_speed) is
  // not surface.
  const double surface_v = num(out, "surface_max_speed", 0.1, file, "output");
  const auto after = dem::surfaceHeightmap(sim, 0, bed.length, 0, bed.width, cell, {tilled, pan}, surface_v);
  writeHeightmap(after, dir + "/heightmap_after.csv");
  writeStraw(sim, dir + "/straw_after.csv");
  dem::writeVtk(sim, dir + "/frame_final.vtk");
  dem::saveCheckpoint(sim, dir + "/final.ckpt");
  std::ofstream bcsv(dir + "/straw_boxes.csv");
  bcsv << "box,x0_m,x1_m,straw_before,straw_after,cleaning_rate_percent\n";
  std::vector<double> straw_after;
  nlohmann::json jboxes = nlohmann::json::array();
  for (size_t k = 0; k < boxes.size(); ++k) {
    straw_after.push_back(static_cast<double>(dem::strawInBox(sim, boxes[k]).first));
    const double eta = straw_before[k] > 0 ? 100.0 * (1 - straw_after[k] / straw_before[k]) : 0.0;
    bcsv << k << "," << boxes[k].x0 << "," << boxes[k].x1 << "," << straw_before[k] << "," << straw_after[k] << "," << eta << "\n";
  }
  double cleaning = 0.0;
  bool has_cleaning = false;
  try {
    cleaning = quality::strawCleaningRate(straw_before, straw_after);
    has_cleaning = true;
  } catch (const quality::QualityError&) {
  }
  // Tracer-layer masses per box: for each tracer sublayer (0 = the settled tilled layer's
  // top third), its mass in the top, middle and bottom third of the box depth (floor to the
  // settled tilled top). Surface-soil burial (PLOW eq 15): layer 0 in the bottom third over
  // all of layer 0 in the box.
  std::ofstream tracer_csv(dir + "/tracer_boxes.csv");
  tracer_csv << "box,x0_m,x1_m,layer,mass_top_third_kg,mass_middle_third_kg,mass_bottom_third_kg\n";
  nlohmann::json burial = nlohmann::json::array();
  for (size_t b = 0; b < boxes.size(); ++b) {
    double mass[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    for (size_t i = 0; i < sim.particles().size(); ++i) {
      const uint32_t id = sim.particles().id[i];
      if (id >= tracer.size() || tracer[id] < 0) continue;
      const dem::Vec3 p = sim.particles().position(i);
      if (!boxes[b].contains(p)) continue;
      const int third = p.z() < tilled_top / 3.0 ? 2 : (p.z() < 2.0 * tilled_top / 3.0 ? 1 : 0);
      mass[tracer[id]][third] += sim.particles().mass[i];
    }
    for (int l = 0; l < 3; ++l) {
      tracer_csv << b << "," << boxes[b].x0 << "," << boxes[b].x1 << "," << l << "," << mass[l][0] << "," << mass[l][1]
                 << "," << mass[l][2] << "\n";
    }
    const double total = mass[0][0] + mass[0][1] + mass[0][2];
    burial.push_back(total > 0 ? nlohmann::json(100.0 * mass[0][2] / total) : nlohmann::json(nullptr));
  }
  std::vector<double> d, m;
  dem::clodSizes(sim, {tilled, pan}, d, m);
  std::ofstream ccsv(dir + "/clods.csv");
  ccsv << "diameter_m,mass_kg\n";
  for (size_t k = 0; k < d.size(); ++k) ccsv << d[k] << "," << m[k] << "\n";
  int lines = 0;
  // Transverse lines over the worked length: from where the blades first reach in to where
  // they were at the end of the pass.
  const double flat = flatnessMm(after, std::max(0.0, rotor.x0 + rotor.radius), std::min(bed.length, rotor.x0 + distance - rotor.radius), rotor.y - 0.5 * strip,
                                 rotor.y + 0.5 * strip, lines);
  nlohmann::json j;
  j["scenario"] = file;
  j["n_particles"] = sim.particles().size();
  j["n_straw"] = n_straw;
  j["tool"] = rotor.source;
  j["dt"] = sim.dt();
  j["simulated_s"] = sim.time();
  j["pass_s"] = sim.time() - t_pass0;
  j["settle_s"] = settle_time;
  j["wall_s"] = wall();
  j["pass_particle_steps_per_s"] = pass_steps * static_cast<double>(sim.particles().size()) / std::max(1e-9, wall() - wall_pass0);
  j["generated_porosity_tilled"] = info.generated_porosity_tilled;
  j["generated_porosity_pan"] = info.generated_porosity_pan;
  j["flatness_mm"] = flat;
  j["flatness_lines"] = lines;
  if (has_cleaning) j["straw_cleaning_rate_percent"] = cleaning; else j["straw_cleaning_rate_percent"] = nullptr;
  j["mean_axis_torque_nm"] = samples ? torque_sum / samples : 0.0;
  j["mean_power_w"] = samples ? power_sum / samples : 0.0;
  j["bonds_broken"] = sim.brokenBonds();
  j["active_region"] = window.enabled;
  j["mean_active_fraction"] = active_samples ? active_sum / active_samples : 1.0;
  j["clods"] = d.size();
  j["soil_breakage_rate_percent"] = d.empty() ? 0.0 : quality::soilBreakageRate(d, m);
  j["surface_soil_burial_rate_percent_per_box"] = burial;
  j["bin_m"] = {bed.length, bed.width, bed.tilled_depth + bed.pan_depth};
  j["worked_x_m"] = {std::max(0.0, rotor.x0 + rotor.radius), std::min(bed.length, rotor.x0 + distance - rotor.radius)};
  j["strip_y_m"] = {rotor.y - 0.5 * strip, rotor.y + 0.5 * strip};
  j["forward_speed_mps"] = rotor.speed;
  j["rotor_rpm"] = rotor.omega * 30.0 / M_PI;
  std::ofstream(dir + "/summary.json") << j.dump(2) << "\n";
  if (print) std::cout << j.dump(2) << "\n";
  return j;
}

}  // namespace

void addDemCommand(CLI::App& app) {
  CLI::App* d = app.add_subcommand("dem", "DEM soil-straw-tool simulation");
  d->require_subcommand(1);
  auto o = std::make_shared<RunOptions>();
  CLI::App* r = d->add_subcommand("run", "run a soil-bin scenario (config/dem/*.yaml)");
  r->add_option("scenario", o->scenario, "scenario YAML")->required()->check(CLI::ExistingFile);
  r->add_option("--resume", o->resume, "continue from a checkpoint written by an interrupted run")->check(CLI::ExistingFile);
  r->callback([o]() { runDem(*o, true); });
}

nlohmann::json runDemScenario(const std::string& scenario) {
  RunOptions o;
  o.scenario = scenario;
  return runDem(o, false);
}

}  // namespace cli
}  // namespace agri_machine_stack
