#include "agri_machine_stack/dem/soil_bin_run.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "agri_machine_stack/dem/bed_cache.hpp"
#include "agri_machine_stack/dem/bond_step.hpp"

namespace agri_machine_stack {
namespace dem {
namespace {

std::string folderOf(const std::string& p) {
  const auto s = p.find_last_of('/');
  return s == std::string::npos ? "." : p.substr(0, s);
}

double num(const YAML::Node& n, const char* key, double def, const std::string& file,
           const std::string& where) {
  if (!n || !n[key]) return def;
  double v = 0.0;
  try {
    v = n[key].as<double>();
  } catch (const YAML::Exception&) {
    throw DemError(file + ": " + where + "." + key + " must be a number");
  }
  if (!std::isfinite(v))
    throw DemError(file + ": " + where + "." + key + " must be a finite number, not " +
                   n[key].Scalar());
  return v;
}

/// A count read as a number: a whole number in [lo, hi], checked before any cast.
long whole(const YAML::Node& n, const char* key, double def, const std::string& file,
           const std::string& where, double lo, double hi) {
  const double v = num(n, key, def, file, where);
  if (v != std::floor(v) || v < lo || v > hi) {
    std::ostringstream s;
    s << file << ": " << where << "." << key << " = " << v << ": must be a whole number from " << lo
      << " to " << hi;
    throw DemError(s.str());
  }
  return static_cast<long>(v);
}

/// A length or time that must be > 0 (and at most hi).
double positive(const YAML::Node& n, const char* key, double def, const std::string& file,
                const std::string& where, double hi = 1e9) {
  const double v = num(n, key, def, file, where);
  if (!(v > 0) || v > hi) {
    std::ostringstream s;
    s << file << ": " << where << "." << key << " = " << v << ": must be > 0 and at most " << hi;
    throw DemError(s.str());
  }
  return v;
}

/// Refuses keys the scenario format does not have (a misspelt key would otherwise run on
/// silently with its default), naming the file and the key.
void checkKeys(const YAML::Node& sc, const std::string& file) {
  static const std::map<std::string, std::set<std::string>> known = {
      {"",
       {"materials", "seed", "bed", "settle", "straw", "tool", "run", "timestep", "output",
        "active_region", "seeding"}},
      {"bed",
       {"length", "width", "tilled_depth", "pan_depth", "radius_min", "radius_max",
        "tilled_porosity", "pan_porosity"}},
      {"settle", {"ke_per_particle", "max_time", "straw_time", "compact_max_time"}},
      {"straw", {"mass_per_area", "lengths", "diameter"}},
      {"tool",
       {"urdf", "rotor", "plough", "radius", "blades", "blade_height", "blade_thickness",
        "blade_width", "rpm", "speed", "depth", "start_x", "y"}},
      {"run",
       {"distance", "land_s", "strip_width", "box_length", "open_entry", "entry_length",
        "open_exit", "exit_length", "open_furrow"}},
      {"timestep", {"rayleigh_fraction", "dt", "max_speed", "reorder_every"}},
      {"output",
       {"dir", "bed_cache", "heightmap_cell", "surface_max_speed", "vtk_frames", "progress_s",
        "checkpoint_every_s", "profile"}},
      {"active_region", {"margin", "rest_speed", "update_every"}},
      {"seeding",
       {"diameter", "density", "clearance", "settle_s", "in_flight", "row", "spacing", "rest_speed",
        "max_settle_s", "depth_footprint", "urdf"}}};
  if (!sc.IsMap()) throw DemError(file + ": a scenario is a map of sections");
  for (const auto& kv : sc) {
    const std::string k = kv.first.as<std::string>();
    if (k == "bonds") {
      throw DemError(
          file +
          ": \"bonds\" has moved to the materials file: a list \"bonds\" of species pairs "
          "with their stiffness, strength, radius ratio and gap (config/dem/materials_vrt.yaml)");
    }
    if (!known.at("").count(k)) throw DemError(file + ": unknown key \"" + k + "\"");
    if (k == "materials" || k == "seed") continue;
    if (!kv.second.IsMap()) throw DemError(file + ": \"" + k + "\" must be a map");
    for (const auto& inner : kv.second) {
      const std::string ik = inner.first.as<std::string>();
      if (!known.at(k).count(ik)) throw DemError(file + ": unknown key \"" + k + "." + ik + "\"");
    }
  }
}

SoilBinConfig readSoilBinConfig(const std::string& file) {
  YAML::Node sc;
  try {
    sc = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw DemError(file + ": " + e.what());
  }
  checkKeys(sc, file);
  SoilBinConfig c;
  c.file = file;
  c.folder = folderOf(file);
  if (!sc["materials"])
    throw DemError(file + ": needs \"materials\" (a config/dem/materials_*.yaml)");
  c.materials = sc["materials"].as<std::string>();
  if (c.materials[0] != '/') c.materials = c.folder + "/" + c.materials;
  const YAML::Node ts = sc["timestep"];
  c.sim.rayleigh_fraction = num(ts, "rayleigh_fraction", 0.2, file, "timestep");
  c.sim.dt = num(ts, "dt", 0.0, file, "timestep");
  c.sim.max_speed = num(ts, "max_speed", c.sim.max_speed, file, "timestep");
  c.sim.reorder_every = whole(ts, "reorder_every", static_cast<double>(c.sim.reorder_every), file,
                              "timestep", 0, 1e9);
  if (!(c.sim.max_speed > 0)) throw DemError(file + ": timestep.max_speed must be > 0");
  // The active region applies to the pass only: the bed settles everywhere first.
  if (const YAML::Node ar = sc["active_region"]) {
    c.window.enabled = true;
    c.window.margin = num(ar, "margin", c.window.margin, file, "active_region");
    c.window.rest_speed = num(ar, "rest_speed", c.window.rest_speed, file, "active_region");
    c.window.update_every = whole(ar, "update_every", static_cast<double>(c.window.update_every),
                                  file, "active_region", 1, 1e9);
    if (!(c.window.margin > 0) || !(c.window.rest_speed >= 0) || c.window.update_every < 1) {
      throw DemError(file +
                     ": active_region needs margin > 0 m, rest_speed >= 0 m/s, update_every >= 1");
    }
  }
  const YAML::Node b = sc["bed"];
  BedSpec& bed = c.bed;
  bed.length = num(b, "length", bed.length, file, "bed");
  bed.width = num(b, "width", bed.width, file, "bed");
  bed.tilled_depth = num(b, "tilled_depth", bed.tilled_depth, file, "bed");
  bed.pan_depth = num(b, "pan_depth", bed.pan_depth, file, "bed");
  bed.radius_min = num(b, "radius_min", bed.radius_min, file, "bed");
  bed.radius_max = num(b, "radius_max", bed.radius_max, file, "bed");
  bed.tilled_porosity = num(b, "tilled_porosity", bed.tilled_porosity, file, "bed");
  bed.pan_porosity = num(b, "pan_porosity", bed.pan_porosity, file, "bed");
  bed.length = positive(b, "length", bed.length, file, "bed", 1e3);
  bed.width = positive(b, "width", bed.width, file, "bed", 1e3);
  bed.seed = static_cast<uint64_t>(whole(sc, "seed", 1, file, "scenario", 0, 9007199254740992.0));
  const YAML::Node st = sc["settle"];
  c.settle_ke = num(st, "ke_per_particle", c.settle_ke, file, "settle");
  c.settle_max = num(st, "max_time", c.settle_max, file, "settle");
  c.straw_time = num(st, "straw_time", c.straw_time, file, "settle");
  c.compact_max = num(st, "compact_max_time", c.compact_max, file, "settle");
  if (!(c.settle_ke >= 0) || !(c.settle_max > 0) || !(c.straw_time >= 0) || !(c.compact_max >= 0)) {
    throw DemError(file +
                   ": settle needs ke_per_particle >= 0 J, max_time > 0 s, straw_time >= 0 s, "
                   "compact_max_time >= 0 s");
  }
  if (const YAML::Node sw = sc["straw"]) {
    c.has_straw = true;
    c.straw.mass_per_area = num(sw, "mass_per_area", c.straw.mass_per_area, file, "straw");
    try {
      if (sw["lengths"]) c.straw.lengths = sw["lengths"].as<std::vector<double>>();
    } catch (const YAML::Exception&) {
      throw DemError(file + ": straw.lengths must be a list of numbers (m)");
    }
    c.straw.diameter = num(sw, "diameter", c.straw.diameter, file, "straw");
    c.straw.x1 = bed.length;
    c.straw.y1 = bed.width;
    c.straw.seed = bed.seed + 1;
    // Checked here, before the bed is poured: a straw must fit in the bin (layStraw says why).
    const double span = std::hypot(bed.length - c.straw.diameter, bed.width - c.straw.diameter);
    for (double len : c.straw.lengths) {
      if (!std::isfinite(len) || !(len > c.straw.diameter) || !(len - c.straw.diameter < span)) {
        std::ostringstream m;
        m << file << ": straw.lengths: a " << len << " m straw of " << c.straw.diameter
          << " m diameter does not fit in the " << bed.length << " x " << bed.width << " m bin";
        throw DemError(m.str());
      }
    }
  }
  c.tool = sc["tool"];
  c.depth = num(c.tool, "depth", c.depth, file, "tool");
  const YAML::Node run = sc["run"];
  c.distance = num(run, "distance", c.distance, file, "run");
  // Given strips and boxes must fit in the bin (the defaults matter only to a machine pass).
  c.strip_width = positive(run, "strip_width", c.strip_width, file, "run",
                           run && run["strip_width"] ? bed.width : 1e9);
  c.box_length = positive(run, "box_length", c.box_length, file, "run",
                          run && run["box_length"] ? bed.length : 1e9);
  c.land_s = num(run, "land_s", c.land_s, file, "run");
  c.entry_length = num(run, "entry_length", c.entry_length, file, "run");
  if (!(c.entry_length >= 0) || !(c.entry_length < bed.length)) {
    std::ostringstream m;
    m << file << ": run.entry_length must be >= 0 m and shorter than the " << bed.length
      << " m bin, not " << c.entry_length;
    throw DemError(m.str());
  }
  c.exit_length = num(run, "exit_length", c.exit_length, file, "run");
  if (!(c.exit_length >= 0) || !(c.entry_length + c.exit_length < bed.length)) {
    std::ostringstream m;
    m << file << ": run.exit_length must be >= 0 m and leave some of the " << bed.length
      << " m bin after the " << c.entry_length << " m entry zone, not " << c.exit_length;
    throw DemError(m.str());
  }
  c.open_entry = num(run, "open_entry", 1.0, file, "run") != 0.0;
  c.open_exit = num(run, "open_exit", 0.0, file, "run") != 0.0;
  c.open_furrow = num(run, "open_furrow", 0.0, file, "run") != 0.0;
  if (!(c.distance > 0)) throw DemError(file + ": run.distance must be > 0 m");
  if (!(c.land_s >= 0)) throw DemError(file + ": run.land_s must be >= 0 s");
  const YAML::Node out = sc["output"];
  if (out && out["dir"]) c.dir = out["dir"].as<std::string>();
  c.bed_cache = BedCache::defaultDir();
  if (out && out["bed_cache"]) {
    c.bed_cache = out["bed_cache"].as<std::string>();
    if (c.bed_cache == "off") c.bed_cache.clear();
  }
  c.heightmap_cell = positive(out, "heightmap_cell", c.heightmap_cell, file, "output",
                              std::min(bed.length, bed.width));
  c.surface_max_speed = num(out, "surface_max_speed", c.surface_max_speed, file, "output");
  c.vtk_frames = static_cast<int>(whole(out, "vtk_frames", c.vtk_frames, file, "output", 0, 1e5));
  c.progress_s = num(out, "progress_s", c.progress_s, file, "output");
  c.sim.profile = num(out, "profile", 0.0, file, "output") != 0.0;
  c.checkpoint_every_s = num(out, "checkpoint_every_s", c.checkpoint_every_s, file, "output");
  if (const YAML::Node sd = sc["seeding"]) {
    SoilBinConfig::Seeding g;
    g.diameter = num(sd, "diameter", g.diameter, file, "seeding");
    g.density = num(sd, "density", g.density, file, "seeding");
    g.clearance = num(sd, "clearance", g.clearance, file, "seeding");
    g.settle_s = num(sd, "settle_s", g.settle_s, file, "seeding");
    g.in_flight = num(sd, "in_flight", g.in_flight, file, "seeding");
    g.row = static_cast<int>(whole(sd, "row", g.row, file, "seeding", 0, 1000));
    g.spacing = num(sd, "spacing", g.spacing, file, "seeding");
    g.rest_speed = num(sd, "rest_speed", g.rest_speed, file, "seeding");
    g.max_settle_s = num(sd, "max_settle_s", g.max_settle_s, file, "seeding");
    g.depth_footprint = num(sd, "depth_footprint", g.depth_footprint, file, "seeding");
    if (!(g.spacing >= 0 && g.spacing < 2) || !(g.rest_speed > 0) ||
        !(g.max_settle_s >= g.settle_s) || !(g.depth_footprint > 0 && g.depth_footprint < 1)) {
      std::ostringstream s;
      s << file << ": seeding needs 0 <= spacing < 2 m (0: the crop's), rest_speed > 0 m/s, "
        << "max_settle_s >= settle_s and 0 < depth_footprint < 1 m (spacing " << g.spacing
        << ", rest_speed " << g.rest_speed << ", max_settle_s " << g.max_settle_s
        << ", depth_footprint " << g.depth_footprint << ")";
      throw DemError(s.str());
    }
    if (sd["urdf"]) {
      g.urdf = sd["urdf"].as<std::string>();
    } else if (sc["tool"] && sc["tool"]["urdf"]) {
      g.urdf = sc["tool"]["urdf"].as<std::string>();
    }
    if (!g.urdf.empty() && g.urdf[0] != '/') g.urdf = c.folder + "/" + g.urdf;
    if (g.row > 0 && g.urdf.empty()) {
      throw DemError(file + ": seeding.row = " + std::to_string(g.row) +
                     " takes the row's opener from an implement URDF: give seeding.urdf or "
                     "tool.urdf");
    }
    if (!(g.diameter > 0 && g.diameter < 0.05) || !(g.density > 0) || !(g.clearance >= 0) ||
        !(g.settle_s >= 0) || !(g.in_flight > 0)) {
      throw DemError(file +
                     ": seeding needs 0 < diameter < 0.05 m, density > 0 kg/m^3, clearance >= 0 m, "
                     "settle_s >= 0 s, "
                     "in_flight > 0 m/s");
    }
    c.seeding = g;
  }
  return c;
}

}  // namespace

SoilBinConfig loadSoilBinConfig(const std::string& file) {
  // A value of another YAML type than the key wants, wherever the checks above did not
  // catch it, still names the file.
  try {
    return readSoilBinConfig(file);
  } catch (const YAML::Exception& e) {
    throw DemError(file + ": " + e.what());
  }
}

void requireToolFromOutside(const SoilBinConfig& cfg) {
  if (cfg.seeding && cfg.seeding->row > 0) {
    throw DemError(cfg.file + ": seeding.row = " + std::to_string(cfg.seeding->row) +
                   " is for agri dem run; dem_soil_node seeds the row its seed_row parameter "
                   "names from planter_sim_node's seed_drops; remove it");
  }
  if (!cfg.tool) return;
  for (const auto& kv : cfg.tool) {
    const std::string k = kv.first.as<std::string>();
    if (k == "start_x" || k == "y") continue;
    const bool kin = k == "rpm" || k == "speed" || k == "depth";
    throw DemError(cfg.file + ": tool." + k + " is given by " +
                   (kin ? "tractor_kinematics_node through tf (rotor_rpm, cmd_vel, working_depth)"
                        : "the implement URDF (robot_description)") +
                   "; remove it (only tool.start_x and tool.y place the rotor in the bin)");
  }
}

SoilBinRun::SoilBinRun(SoilBinConfig cfg)
    : cfg_(std::move(cfg)), mat_(loadMaterials(cfg_.materials)) {
  tilled_ = mat_.index("tilled");
  pan_ = mat_.index("pan");
  tool_ = mat_.index("tool");
  if (cfg_.has_straw) straw_ = mat_.index("straw");
  if (cfg_.seeding) {
    try {
      seed_ = mat_.index("seed");
    } catch (const DemError&) {
      throw DemError(cfg_.file + ": seeding needs a \"seed\" species in " + cfg_.materials);
    }
  }
  sim_ = std::make_unique<Simulation>(mat_, cfg_.sim);
  if (cfg_.urdf_rotor) {
    const auto& u = *cfg_.urdf_rotor;
    rotor_ = makeBinRotorFromUrdf(u.xml, u.source, u.link, u.package_root, tool_, "rotor_link");
    rotor_.x0 = num(cfg_.tool, "start_x", 0.0, cfg_.file, "tool");
    rotor_.y = num(cfg_.tool, "y", 0.5 * cfg_.bed.width, cfg_.file, "tool");
  } else {
    rotor_ = makeBinRotor(cfg_.tool, cfg_.file, cfg_.folder, cfg_.bed.width, tool_);
  }
  checkToolAcross();
  if (cfg_.open_furrow && rotor_.cut_y.empty())  // refused before the pour
    throw DemError(cfg_.file + ": run.open_furrow = 1 is for plough bodies (tool.plough), not " +
                   rotor_.source);
}

void SoilBinRun::checkToolAcross() const {
  // A tool that reaches through a side wall crushes the soil against it, and the run blows up
  // minutes later: refused before the pour. A turning vertical rotor sweeps its tip circle;
  // anything else keeps the y extent it has at the start (a horizontal rotor turns about y).
  double lo = 0.0, hi = 0.0;
  if (rotor_.omega != 0.0 && std::abs((rotor_.orientation * rotor_.axis).z()) > 0.9) {
    lo = rotor_.y - rotor_.radius;
    hi = rotor_.y + rotor_.radius;
  } else {
    rotor_.place(0.0);
    Vec3 a, b;
    rotor_.mesh->worldBounds(a, b);
    lo = a.y();
    hi = b.y();
  }
  const double slack = 1e-6;
  if (lo < -slack || hi > cfg_.bed.width + slack) {
    std::ostringstream m;
    m << cfg_.file << ": tool.y = " << rotor_.y << ": the tool (" << rotor_.source
      << ") reaches across y = " << lo << " .. " << hi << " m, through a side wall of the bin "
      << "(bed.width = " << cfg_.bed.width << " m): its blades would crush the soil against "
      << "the wall. Move tool.y or widen the bin to at least " << (hi - lo) << " m";
    throw DemError(m.str());
  }
}

void SoilBinRun::prepare() {
  PourOptions pour;
  pour.settle_ke = cfg_.settle_ke;
  pour.settle_max = cfg_.settle_max;
  pour.compact_max = cfg_.compact_max;
  // The poured bed comes from the cache when one was made for the same key; the bonds, the
  // straw and the rotor come after it, on either path.
  const BedCache cache(cfg_.bed_cache);
  const nlohmann::json key = BedCache::key(cfg_.bed, pour, mat_, cfg_.sim);
  std::optional<PouredBed> cached;
  if (cache.enabled()) {
    addBinWalls(*sim_, cfg_.bed, tool_);
    cached = cache.load(key, *sim_);
    // A refused file may have half-loaded: start again from an empty simulation (assigned in
    // place, so that references to it stay valid).
    if (!cached) *sim_ = Simulation(mat_, cfg_.sim);
  }
  Simulation& bin = *sim_;
  bed_file_ = cache.enabled() ? cache.stem(key) + ".ckpt" : "";
  bed_from_cache_ = cached.has_value();
  if (cached) {
    bed_ = *cached;
  } else {
    try {
      bed_ = pourBed(bin, cfg_.bed, tilled_, pan_, tool_, pour);
    } catch (const DemError& e) {
      throw DemError(cfg_.file + ": " + e.what());
    }
    cache.store(key, bin, bed_);
  }
  prepareOnBed(bin);
}

void SoilBinRun::prepareOnBed(Simulation& sim) {
  info_ = bed_.info;
  settle_time_ = bed_.pour_s;
  std::cerr << "[dem] " << sim.particles().size() << " particles poured and settled in "
            << settle_time_ << " s simulated, dt = " << sim.dt() << " s\n";
  {
    // Order of the settled bed's interior (both layers), neighbours within 1.2 mean diameters.
    const BedSpec& b = cfg_.bed;
    const double dmean = b.radius_min + b.radius_max;
    const Box inner{bed_.tilled.interior.x0,
                    bed_.tilled.interior.x1,
                    bed_.tilled.interior.y0,
                    bed_.tilled.interior.y1,
                    b.pan_depth > 0 ? bed_.pan.interior.z0 : bed_.tilled.interior.z0,
                    bed_.tilled.interior.z1};
    q6_ = bondOrderQ6(sim.particles(), inner, {tilled_, pan_}, 1.2 * dmean);
  }
  if (cfg_.open_furrow) digOpenFurrow(sim);
  if (mat_.hasBonds()) {
    n_bonds_ = sim.bondTouching();
    std::cerr << "[dem] " << n_bonds_ << " bonds in the settled bed (" << cfg_.materials << ")\n";
    requireStableBonds(sim, cfg_.materials);
  }
  // Tracer sublayers of the settled tilled layer (PLOW eq 15): 0 = the top third. Particles
  // are found by id: the engine sorts its arrays by cell now and then.
  const auto& p = sim.particles();
  tracer_.assign(p.size(), -1);
  auto inBed = [&](size_t i) {
    return p.id[i] >= info_.first && p.id[i] < info_.first + info_.count;
  };
  double& tilled_bottom = tilled_bottom_;
  for (size_t i = 0; i < p.size(); ++i) {
    if (!inBed(i) || p.species[i] != tilled_) continue;
    tilled_top_ = std::max(tilled_top_, p.z[i]);
    tilled_bottom = std::min(tilled_bottom, p.z[i]);
  }
  for (size_t i = 0; i < p.size(); ++i) {
    if (!inBed(i) || p.species[i] != tilled_) continue;
    const double f = (tilled_top_ - p.z[i]) / std::max(1e-9, tilled_top_ - tilled_bottom);
    tracer_[p.id[i]] = std::min(2, static_cast<int>(3.0 * f));
  }
  if (cfg_.has_straw) {
    n_straw_ = layStraw(sim, cfg_.straw, straw_);
    initialiseBonded(sim);
    settle_time_ += settle(sim, cfg_.settle_ke, cfg_.straw_time);
  }
  const BedSpec& bed = cfg_.bed;
  before_ =
      surfaceHeightmap(sim, 0, bed.length, 0, bed.width, cfg_.heightmap_cell, {tilled_, pan_});
  double top = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (inBed(i)) top = std::max(top, p.z[i] + p.radius[i]);
  }
  mean_surface_ = furrow_surface_ ? *furrow_surface_ : meanHeight(before_).value_or(top);
  // Straw boxes along the worked strip (the study's bins 600 mm apart; shorter here).
  const auto wx = workedX();
  const auto sy = stripY();
  for (double x = wx.first; x + cfg_.box_length <= wx.second; x += cfg_.box_length) {
    boxes_.push_back({x, x + cfg_.box_length, sy.first, sy.second, -1.0, 10.0});
  }
  {
    SoilBinResults untouched;
    linesOf(before_, untouched);
    flatness_before_mm_ = flatnessMillimetres(untouched.profiles);
  }
  straw_before_ = strawNow();
  tracer_before_ = tracerMassInBoxes();
  strip_ = StripSoil(p, {tilled_}, {wx.first, wx.second, sy.first, sy.second, -1.0, 10.0},
                     {0.0, bed.length, sy.first, sy.second, -1.0, 10.0});
  strip_level_before_ = meanLevel(before_, wx.first, wx.second, sy.first, sy.second);
  strip_porosity_before_ = columnPorosity(p, {tilled_, pan_}, before_, wx.first, wx.second,
                                          sy.first, sy.second, bed.pan_depth);
  // Each plough body's furrow slice: the soil over its share edge's width, from the share's
  // depth up, along the worked length.
  slices_.clear();
  for (const auto& cut : rotor_.cut_y) {
    slices_.emplace_back(p, std::vector<int>{tilled_, pan_},
                         Box{wx.first, wx.second, rotor_.y + cut.first, rotor_.y + cut.second,
                             mean_surface_ - cfg_.depth, 10.0});
  }
  surface_straw_before_ = surfaceStrawMass(before_);
  rotor_.z_bottom = mean_surface_ - cfg_.depth;
  sim.addTool(rotor_.mesh);
  // The rotor enters through the bin's open start (a blade sweeping through a wall would crush
  // the soil against it). A sill stays up to the pan's top, two diameters under the rotor: a
  // bonded bed would otherwise slide out on the floor, pushed as one slab.
  if (cfg_.open_entry) {
    const double sill = std::min(bed.pan_depth, rotor_.z_bottom - 4 * bed.radius_max);
    if (openEntry(sim, bed.width, sill, tool_)) {
      sill_top_ = sill;
    } else {
      std::cerr << "[dem] warning: run.open_entry: the tool's lowest point is " << rotor_.z_bottom
                << " m above the floor, less than two diameters: no sill holds the bed at the open "
                   "end, and a bonded bed can slide out through it (a deeper pan keeps one)\n";
    }
  }
  // With the far end open too, the tool drives on out of the bin over a second sill.
  if (cfg_.open_exit) {
    const double sill = std::min(bed.pan_depth, rotor_.z_bottom - 4 * bed.radius_max);
    if (openExit(sim, bed.length, bed.width, sill, tool_)) exit_sill_top_ = sill;
  }
  // Soil or straw thrown more than 1 m from the bin (or 1 m above its surface: it would land
  // long after the measurement) is lost, as atoms leaving a LIGGGHTS box.
  sim.setDomain(Vec3(-1.0, -1.0, -0.05),
                Vec3(cfg_.bed.length + 1.0, cfg_.bed.width + 1.0, mean_surface_ + 1.0));
  t_pass0_ = sim.time();
  rotor_.place(0.0);
  initialiseBonded(sim);
  if (cfg_.window.enabled) sim.setActiveRegion(cfg_.window);
}

void SoilBinRun::digOpenFurrow(Simulation& sim) {
  // The last pass's open furrow beside the first body, on the side it turns its slice to: one
  // working width from the body's heel, down to the share's depth under the surface as poured
  // (which the tool's depth stays measured from).
  const BedSpec& b = cfg_.bed;
  furrow_surface_ = meanHeight(surfaceHeightmap(sim, 0, b.length, 0, b.width, cfg_.heightmap_cell,
                                                {tilled_, pan_}))
                        .value_or(b.pan_depth + b.tilled_depth);
  const double heel = rotor_.y + rotor_.cut_y.front().second;
  const double w = rotor_.cut_y.front().second - rotor_.cut_y.front().first;
  furrow_removed_ =
      digOut(sim, {-1.0, b.length + 1.0, heel, heel + w, *furrow_surface_ - cfg_.depth, 10.0});
  info_.first = 0;  // digOut numbers the particles left from 0, all of them the bed's
  info_.count = sim.particles().size();
  std::cerr << "[dem] run.open_furrow: " << furrow_removed_ << " particles dug out of y = " << heel
            << " .. " << heel + w << " m, " << cfg_.depth << " m deep\n";
}

void SoilBinRun::initialiseBonded(Simulation& sim) const {
  sim.initialise();  // takes the Rayleigh step again: the bonds' limit is set once more
  if (n_bonds_ > 0) requireStableBonds(sim, cfg_.materials, false);
}

std::pair<double, double> SoilBinRun::workedX() const {
  return {std::max(cfg_.entry_length, rotor_.x0 + rotor_.radius),
          std::min(cfg_.bed.length - cfg_.exit_length, rotor_.x0 + cfg_.distance - rotor_.back())};
}

std::vector<double> SoilBinRun::tracerMassInBoxes() const {
  // The settled tilled layer's soil (every tracer sublayer) inside each box, wherever it lies.
  const auto& p = sim_->particles();
  std::vector<double> m(boxes_.size(), 0.0);
  for (size_t i = 0; i < p.size(); ++i) {
    const uint32_t id = p.id[i];
    if (id >= tracer_.size() || tracer_[id] < 0) continue;
    const Vec3 x = p.position(i);
    for (size_t b = 0; b < boxes_.size(); ++b) {
      if (boxes_[b].contains(x)) m[b] += p.mass[i];
    }
  }
  return m;
}

std::pair<double, double> SoilBinRun::stripY() const {
  // A plough group's strip is centred on what its bodies cut; a rotor's on its axis.
  double c = rotor_.y;
  if (!rotor_.cut_y.empty()) {
    double lo = 1e300, hi = -1e300;
    for (const auto& cut : rotor_.cut_y)
      lo = std::min(lo, cut.first), hi = std::max(hi, cut.second);
    c += 0.5 * (lo + hi);
  }
  return {c - 0.5 * cfg_.strip_width, c + 0.5 * cfg_.strip_width};
}

SeedPlacement SoilBinRun::makeSeedPlacement() {
  if (!cfg_.seeding) throw DemError(cfg_.file + ": no seeding section");
  SeedSpec s;
  s.species = seed_;
  s.diameter = cfg_.seeding->diameter;
  s.density = cfg_.seeding->density;
  s.clearance = cfg_.seeding->clearance;
  s.in_flight = cfg_.seeding->in_flight;
  const double r = 0.5 * s.diameter;
  return SeedPlacement(*sim_, s, r, cfg_.bed.length - r, r, cfg_.bed.width - r, 0.0);
}

Heightmap SoilBinRun::surface(double max_speed) const {
  return surfaceHeightmap(*sim_, 0, cfg_.bed.length, 0, cfg_.bed.width, cfg_.heightmap_cell,
                          {tilled_, pan_}, max_speed);
}

std::vector<double> SoilBinRun::strawNow() const {
  std::vector<double> n;
  for (const auto& b : boxes_) n.push_back(static_cast<double>(strawInBox(*sim_, b).first));
  return n;
}

double SoilBinRun::surfaceStrawMass(const Heightmap& h) const {
  const auto wx = workedX();
  const auto sy = stripY();
  double m = 0.0;
  for (const auto& c : sim_->clumps()) {
    if (c.x.x() < wx.first || c.x.x() >= wx.second || c.x.y() < sy.first || c.x.y() >= sy.second)
      continue;
    const int i = static_cast<int>(std::floor((c.x.x() - h.x0) / h.cell));
    const int j = static_cast<int>(std::floor((c.x.y() - h.y0) / h.cell));
    bool on_top = true;  // a cell without soil has nothing above the straw
    if (i >= 0 && i < h.nx && j >= 0 && j < h.ny) {
      const size_t k = static_cast<size_t>(j) * h.nx + i;
      if (h.valid[k]) on_top = c.x.z() >= h.height[k] - cfg_.straw.diameter;
    }
    if (on_top) m += c.mass;
  }
  return m;
}

}  // namespace dem
}  // namespace agri_machine_stack
