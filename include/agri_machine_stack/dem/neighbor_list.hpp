// Linked-cell neighbour search with a Verlet skin (LIGGGHTS neighbor + fix check/timestep):
// pairs closer than r_i + r_j + range + skin are listed (range: how far beyond touching a
// pair still interacts, the JKR cut-off gap; 0 otherwise); the list is rebuilt when any
// particle has moved more than half the skin since the last build. Pairs are sorted by
// (i, j), i < j. ROS-free.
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
  explicit NeighborList(double skin, double range = 0.0);

  bool needsRebuild(const Particles& p) const;
  /// frozen (optional, per particle): pairs of two frozen particles are left out (the
  /// moving active region), so the list grows with the active particles, not the bin.
  /// parked (optional, per particle): particles left out of the grid's extent (lost ones,
  /// parked far away); they go to its edge cells, their pairs still exact.
  void build(const Particles& p, const std::vector<uint8_t>* frozen = nullptr,
             const std::vector<uint8_t>* parked = nullptr);
  /// The largest displacement since the last build (m).
  double maxDisplacement(const Particles& p) const;

  const std::vector<std::pair<uint32_t, uint32_t>>& pairs() const { return pairs_; }
  /// Tangential contact history of pair k (carried over to the same pair at a rebuild, so the
  /// history lives in a flat array beside the pairs instead of a hash map).
  Vec3& shear(size_t k) { return shear_[k]; }
  const std::vector<Vec3>& shears() const { return shear_; }
  Vec3* shearData() { return shear_.data(); }
  /// Per pair: 1 while its history may be non-zero (so a pair apart costs one byte, not a
  /// write of its history, per step). Set it when the history is written.
  std::vector<uint8_t>& held() { return held_; }
  /// First pair whose i is >= particle index `i` (pairs are sorted by i).
  size_t firstPairOf(uint32_t i) const;
  /// Particle indices grouped by cell (cells ordered with x slowest), from the last build.
  const std::vector<uint32_t>& cellOrder() const { return cell_items_; }
  /// Positions at the last build (for the displacement check).
  const std::vector<double>& x0() const { return x0_; }
  const std::vector<double>& y0() const { return y0_; }
  const std::vector<double>& z0() const { return z0_; }
  /// Index of pair (i, j), i < j, or -1.
  long find(uint32_t i, uint32_t j) const;
  double skin() const { return skin_; }
  double range() const { return range_; }
  long builds() const { return builds_; }
  /// Cells of the last build's grid, and how many builds capped the grid to the bulk of the
  /// particles (far outliers on its edge cells).
  size_t cells() const { return cells_; }
  long cappedBuilds() const { return capped_builds_; }

 private:
  double skin_, range_;
  std::vector<std::pair<uint32_t, uint32_t>> pairs_;
  std::vector<Vec3> shear_;
  std::vector<uint8_t> held_;
  std::vector<double> x0_, y0_, z0_;
  std::vector<uint32_t> cell_start_, cell_items_;
  // Scratch kept from build to build, so a rebuild reuses its memory.
  std::vector<std::pair<uint32_t, uint32_t>> old_pairs_;
  std::vector<Vec3> old_shear_;
  std::vector<std::vector<std::pair<uint32_t, uint32_t>>> part_;
  std::vector<uint32_t> cell_of_, fill_;
  std::vector<int> cx_, cy_, cz_;
  long builds_ = 0, capped_builds_ = 0;
  size_t cells_ = 0;
};

}  // namespace dem
}  // namespace agri_machine_stack
