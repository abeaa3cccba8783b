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
  /// Tangential contact history of pair k (carried over to the same pair at a rebuild, so the
  /// history lives in a flat array beside the pairs instead of a hash map).
  Vec3& shear(size_t k) { return shear_[k]; }
  const std::vector<Vec3>& shears() const { return shear_; }
  /// Pairs of particle i (indices into pairs(), ascending): pairOf()[pairStart()[i] ..
  /// pairStart()[i + 1]).
  const std::vector<uint32_t>& pairStart() const { return pair_start_; }
  const std::vector<uint32_t>& pairOf() const { return pair_of_; }
  /// Index of pair (i, j), i < j, or -1.
  long find(uint32_t i, uint32_t j) const;
  double skin() const { return skin_; }
  long builds() const { return builds_; }

 private:
  double skin_;
  std::vector<std::pair<uint32_t, uint32_t>> pairs_;
  std::vector<Vec3> shear_;
  std::vector<uint32_t> pair_start_, pair_of_;
  std::vector<double> x0_, y0_, z0_;
  std::vector<uint32_t> cell_start_, cell_items_;
  long builds_ = 0;
};

}  // namespace dem
}  // namespace agri_machine_stack
