// The moving active region of a simulation, kept apart from the engine's stepping: which
// particles are frozen in place while the tools are far, and which move. ROS-free.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "agri_machine_stack/dem/clump.hpp"
#include "agri_machine_stack/dem/particles.hpp"
#include "agri_machine_stack/dem/tool_mesh.hpp"

namespace agri_machine_stack {
namespace dem {

/// Moving active region (optional): only particles within `margin` (in x and y) of the tools'
/// bounding box, or moving faster than `rest_speed`, are integrated; the rest are frozen in
/// place (a static boundary for the active ones) until the window reaches them. The set is
/// updated every `update_every` steps (fixed step numbers, so restarts agree). Contacts
/// between two frozen particles are not computed, and their tangential history is dropped.
struct ActiveRegionOptions {
  bool enabled = false;
  double margin = 0.1;       ///< m around the tools' bounding box, in x and y
  double rest_speed = 0.01;  ///< m/s; faster particles stay active outside the window
  long update_every = 50;    ///< steps
};

class ActiveRegion {
 public:
  /// Per particle: 1 while frozen (empty when the region was never used).
  const std::vector<uint8_t>& frozen() const { return frozen_; }
  /// The particles that move, of n.
  size_t activeCount(size_t n) const;

 private:
  friend class Simulation;
  /// Recomputes the flags. Lost particles stay frozen. With the window enabled and tools
  /// present, a particle moves when it is within the margin of the tools' box or faster than
  /// rest_speed; any moving member wakes its whole clump. True when a flag changed.
  bool update(const ActiveRegionOptions& a, const Particles& p,
              const std::vector<std::shared_ptr<ToolMesh>>& tools, const std::vector<uint8_t>& lost,
              const std::vector<Clump>& clumps);

  std::vector<uint8_t> frozen_;
};

}  // namespace dem
}  // namespace agri_machine_stack
