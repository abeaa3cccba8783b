#include "agri_machine_stack/dem/bed_cache.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "agri_machine_stack/dem/checkpoint.hpp"

namespace agri_machine_stack {
namespace dem {
namespace {

// Bumped whenever a pour's result changes: the key holds the inputs, not the engine's code.
// 2: compaction ends at rest; 3: gentle re-pour, full tolerance; 4: the pair loop's arithmetic
// (PairKernel, 2026-12-18) changed the last bits of every pour.
constexpr int kBedCacheVersion = 4;

nlohmann::json boxJson(const Box& b) { return {b.x0, b.x1, b.y0, b.y1, b.z0, b.z1}; }
Box boxOf(const nlohmann::json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>(),
          j.at(3).get<double>(), j.at(4).get<double>(), j.at(5).get<double>()};
}
nlohmann::json layerJson(const LayerPorosity& l) {
  return {{"asked", l.asked},
          {"poured", l.poured},
          {"reached", l.reached},
          {"compacted", l.compacted},
          {"interior", boxJson(l.interior)}};
}
LayerPorosity layerOf(const nlohmann::json& j) {
  LayerPorosity l;
  // NaN (a layer too thin to measure) is written as null.
  auto num = [&](const char* k) {
    return j.at(k).is_null() ? std::nan("") : j.at(k).get<double>();
  };
  l.asked = num("asked");
  l.poured = num("poured");
  l.reached = num("reached");
  l.compacted = j.at("compacted").get<bool>();
  l.interior = boxOf(j.at("interior"));
  return l;
}

}  // namespace

BedCache::BedCache(std::string dir) : dir_(std::move(dir)) {
  if (dir_.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw DemError("bed cache " + dir_ + ": cannot create the folder (" + ec.message() + ")");
}

std::string BedCache::defaultDir() {
  if (const char* e = std::getenv("AGRI_BED_CACHE")) return std::string(e) == "off" ? "" : e;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
    return std::string(x) + "/agri_machine_stack/beds";
  if (const char* h = std::getenv("HOME"); h && *h)
    return std::string(h) + "/.cache/agri_machine_stack/beds";
  return "";
}

nlohmann::json BedCache::key(const BedSpec& b, const PourOptions& o, const MaterialTable& m,
                             const SimulationOptions& s) {
  nlohmann::json k;
  k["version"] = kBedCacheVersion;
  k["checkpoint_version"] = kCheckpointVersion;
  k["bed"] = {{"length", b.length},
              {"width", b.width},
              {"tilled_depth", b.tilled_depth},
              {"pan_depth", b.pan_depth},
              {"radius_min", b.radius_min},
              {"radius_max", b.radius_max},
              {"tilled_porosity", b.tilled_porosity},
              {"pan_porosity", b.pan_porosity},
              {"seed", b.seed}};
  k["pour"] = {{"insert_fraction", o.insert_fraction},
               {"settle_ke", o.settle_ke},
               {"settle_max", o.settle_max},
               {"compact_max", o.compact_max},
               {"tolerance", o.tolerance}};
  k["time_step"] = {{"dt", s.dt},
                    {"rayleigh_fraction", s.rayleigh_fraction},
                    {"skin", s.skin},
                    {"gravity", {s.gravity.x(), s.gravity.y(), s.gravity.z()}},
                    {"max_speed", s.max_speed},
                    {"reorder_every", s.reorder_every}};
  nlohmann::json sp = nlohmann::json::array(), in = nlohmann::json::array();
  for (size_t a = 0; a < m.count(); ++a) {
    const Species& x = m.species(static_cast<int>(a));
    sp.push_back({x.name, x.density, x.shear_modulus, x.poisson});
    for (size_t c = a; c < m.count(); ++c) {
      const Interaction& i = m.interaction(static_cast<int>(a), static_cast<int>(c));
      in.push_back({a, c, i.restitution, i.friction, i.rolling_friction, i.surface_energy});
    }
  }
  k["species"] = sp;
  k["interactions"] = in;
  return k;
}

std::string BedCache::stem(const nlohmann::json& key) const {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(key.dump())));
  return dir_ + "/bed-" + hex;
}

std::optional<PouredBed> BedCache::load(const nlohmann::json& key, Simulation& sim) const {
  if (!enabled()) return std::nullopt;
  const std::string base = stem(key);
  if (!std::filesystem::exists(base + ".json") || !std::filesystem::exists(base + ".ckpt"))
    return std::nullopt;
  auto refuse = [&](const std::string& file, const std::string& why) {
    std::cerr << "[dem] warning: bed cache " << file << " refused (" << why
              << "); pouring the bed anew\n";
    return std::nullopt;
  };
  PouredBed bed;
  try {
    nlohmann::json j;
    std::ifstream(base + ".json") >> j;
    if (j.at("key") != key) return refuse(base + ".json", "made for another bed");
    const auto& r = j.at("bed");
    bed.info.first = r.at("first").get<size_t>();
    bed.info.count = r.at("count").get<size_t>();
    bed.tilled = layerOf(r.at("tilled"));
    bed.pan = layerOf(r.at("pan"));
    bed.pour_s = r.at("pour_s").get<double>();
  } catch (const std::exception& e) {
    return refuse(base + ".json", e.what());
  }
  try {
    // The checkpoint restores a run of as many particles: stand-ins it overwrites.
    if (sim.particles().size() != 0)
      throw DemError("the bed goes into a simulation without particles");
    for (size_t i = 0; i < bed.info.first + bed.info.count; ++i)
      sim.particles().add(Vec3(0, 0, -1.0 - i), 1e-3, 1000, 0);
    loadCheckpoint(sim, base + ".ckpt");
  } catch (const DemError& e) {
    return refuse(base + ".ckpt", e.what());
  }
  std::cerr << "[dem] bed from the cache: " << base << ".ckpt\n";
  return bed;
}

void BedCache::store(const nlohmann::json& key, const Simulation& sim, const PouredBed& bed) const {
  if (!enabled()) return;
  const std::string base = stem(key);
  try {
    // Both files are written under names of this process's own and renamed into place (the
    // checkpoint first, then the JSON that load() looks for): a reader on a shared folder, a
    // cluster's other jobs included, sees a whole bed or none, never a half-written file.
    const std::string own = "." + std::to_string(::getpid()) + ".tmp";
    saveCheckpoint(sim, base + ".ckpt" + own);
    std::filesystem::rename(base + ".ckpt" + own, base + ".ckpt");
    nlohmann::json j;
    j["key"] = key;
    j["bed"] = {{"first", bed.info.first},
                {"count", bed.info.count},
                {"tilled", layerJson(bed.tilled)},
                {"pan", layerJson(bed.pan)},
                {"pour_s", bed.pour_s}};
    const std::string tmp = base + ".json" + own;
    {
      std::ofstream f(tmp);
      f << j.dump(1) << "\n";
      if (!f) throw DemError(tmp + ": cannot write");
    }
    std::filesystem::rename(tmp, base + ".json");
  } catch (const std::exception& e) {
    std::cerr << "[dem] warning: bed cache " << base << ": not stored (" << e.what() << ")\n";
  }
}

}  // namespace dem
}  // namespace agri_machine_stack
