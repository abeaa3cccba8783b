// A cache of poured and settled beds: pouring a study-depth bed takes minutes, and sweeps,
// the demo and resumes ask for the same bed again and again. A bed is kept as a checkpoint
// (bed-<hash>.ckpt) beside a JSON file (bed-<hash>.json) that holds the full key it was made
// for and the layers' porosities. The key is a canonical JSON of everything that shapes the
// bed: the bed section, the seed, the settling and compaction limits, the materials as loaded
// (values, not file text) and the time step options. ROS-free.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "agri_machine_stack/dem/bed_builder.hpp"

namespace agri_machine_stack {
namespace dem {

class BedCache {
 public:
  /// `dir` empty: the cache is off. Throws DemError when it cannot be created.
  explicit BedCache(std::string dir);

  /// $AGRI_BED_CACHE if set ("off" turns the cache off), else
  /// $XDG_CACHE_HOME/agri_machine_stack/beds, else $HOME/.cache/agri_machine_stack/beds (empty when
  /// none of them is set).
  static std::string defaultDir();

  /// The key of a bed built by pourBed with these inputs.
  static nlohmann::json key(const BedSpec& bed, const PourOptions& pour, const MaterialTable& m,
                            const SimulationOptions& sim);

  bool enabled() const { return !dir_.empty(); }
  /// bed-<16 hex digits of the key's FNV-1a 64 hash>, without extension, in the cache folder.
  std::string stem(const nlohmann::json& key) const;

  /// Restores the cached bed into `sim` (which must already have the bin's walls and no
  /// particles) and returns its report; none when the cache is off or holds no such bed. A
  /// file that is unreadable, truncated, fails its checksum or was made for another key is
  /// refused: a warning names it and the reason, and none is returned (the caller pours anew
  /// and stores over it).
  std::optional<PouredBed> load(const nlohmann::json& key, Simulation& sim) const;
  /// Stores the bed (atomically: temporary files renamed into place); a failure to write is
  /// a warning, not an error (the run goes on with the bed it has).
  void store(const nlohmann::json& key, const Simulation& sim, const PouredBed& bed) const;

 private:
  std::string dir_;
};

}  // namespace dem
}  // namespace agri_machine_stack
