// Linked-cell neighbour search with a Verlet skin (LIGGGHTS neighbor + fix check/timestep):
// pairs closer than r_i + r_j + skin are listed; the list is rebuilt when any particle has
// moved more than half the skin since the last build. ROS-free.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "agri_machine_stack/dem/particles.hpp"

namespace agri_machine_stack {
namespace dem {

class NeighborList {
 public:
  /// Throws DemError for a non-positive skin.
  explicit NeighborList(double skin);

  bool needsRebuild(const Particles& p) const;
  void build(const Particles& p);
  /// The largest displacement since the last build (m).
  double maxDisplacement(const Particles& p) const;

  const std::vector<std::pair<uint32_t, uint32_t>>& pairs() const { return pairs_; }
  double skin() const { return skin_; }
  long builds() const { return builds_; }

 private:
  double skin_;
  std::vector<std::pair<uint32_t, uint32_t>> pairs_;
  std::vector<double> x0_, y0_, z0_;
  std::vector<uint32_t> cell_start_, cell_items_;
  long builds_ = 0;
};

}  // namespace dem
}  // namespace agri_machine_stack
