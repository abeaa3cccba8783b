// What ties particles together, kept apart from the engine's stepping: the rigid clumps
// (straw) and the parallel bonds (cohesive soil), with each particle's clump. Simulation owns
// one and changes it (adding, stepping, sorting); everyone else reads it. ROS-free.
#pragma once

#include <cstdint>
#include <vector>

#include "agri_machine_stack/dem/clump.hpp"
#include "agri_machine_stack/dem/parallel_bond.hpp"
#include "agri_machine_stack/dem/particles.hpp"

namespace agri_machine_stack {
namespace dem {

/// A bond's two particles (i < j when it is made; a bond's state is signed from i).
struct BondEnds {
  uint32_t i = 0, j = 0;
};

class Topology {
 public:
  const std::vector<Clump>& clumps() const { return clumps_; }
  /// The bonds, kept apart from the contact history in three arrays, bond q in each: its ends,
  /// its state (read and written every step), and its cylinder (R_b and J, with its
  /// parameter set: the step makes its constants from them). bond(q) gives the whole model.
  size_t bondCount() const { return ends_.size(); }
  /// Bytes a bond takes in these arrays (its loads in the step come on top).
  static constexpr size_t bytesPerBond() {
    return sizeof(BondEnds) + sizeof(BondState) + sizeof(BondShape);
  }
  const std::vector<BondEnds>& bondEnds() const { return ends_; }
  const std::vector<BondState>& bondStates() const { return states_; }
  /// Bond q's model (parameters, R_b, A, J and constants), made as addBond made it.
  ParallelBond bond(size_t q) const;
  /// The clump of particle i, or -1 for a free sphere.
  int32_t clumpOf(size_t i) const { return i < clump_of_.size() ? clump_of_[i] : -1; }
  size_t brokenBonds() const;
  /// Cluster id of each of the n particles from the intact bonds (union-find); unbonded
  /// particles are clusters of one.
  std::vector<uint32_t> clusters(size_t n) const;
  /// The shortest period 2 pi sqrt(m / (k A)) of a bond's normal spring over the bonds (the
  /// lighter particle's mass, k A the bond's normal stiffness times its area); infinity
  /// when there are none.
  double shortestBondPeriod(const Particles& p) const;
  /// The intact bonds, which the step runs over: `bonds` holds their indices in bond order;
  /// particle k's entries are list[start[k] .. start[k + 1]), in bond order, each 2 r + side
  /// (r indexing `bonds`; side 0: k is that bond's i, 1: its j). Built when first asked after
  /// bonds were added, their ends or states were set, n changed, or noteBroken() was called.
  /// Until then a bond that broke since is still listed; its state says it is broken.
  struct IntactBonds {
    std::vector<uint32_t> bonds, start, list;
  };
  const IntactBonds& intactBonds(size_t n) const;

 private:
  friend class Simulation;
  /// Bonds i and j of p. Throws DemError unless they are two distinct existing particles.
  void addBond(uint32_t i, uint32_t j, const BondParameters& bp, const Particles& p);
  /// Adds a clump whose members are already in the particle arrays (n of them); returns its
  /// index.
  size_t addClump(Clump c, size_t n);
  /// Moves clump members, clump_of and bond ends to new particle indices (i and j keep their
  /// sides: a bond's state is signed from i).
  void remap(const std::vector<uint32_t>& to_new);
  /// Bonds broke, or their states were set: intactBonds() lists them anew when next asked.
  void noteBroken() { intact_stale_ = true; }

  std::vector<Clump> clumps_;
  /// A bond's cylinder: what its constants are made from each step (BondConstants::make).
  struct BondShape {
    double rb = 0.0, polar = 0.0;  ///< R_b (m) and J (m^4)
    uint32_t params = 0;           ///< index into params_
  };
  std::vector<BondEnds> ends_;
  std::vector<BondState> states_;
  std::vector<BondShape> shapes_;
  std::vector<BondParameters> params_;  ///< the distinct parameter sets, in order of first use
  std::vector<int32_t> clump_of_;       ///< per particle: clump index or -1
  mutable IntactBonds intact_;
  mutable bool intact_stale_ = true;
};

}  // namespace dem
}  // namespace agri_machine_stack
