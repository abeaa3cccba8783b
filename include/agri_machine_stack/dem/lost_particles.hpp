// The particles that left a simulation's domain (LIGGGHTS' non-periodic "f" boundary), kept
// apart from the engine. A particle, or a whole clump, that leaves the box [lo, hi] is lost:
// it is parked at rest far outside (x, y below -1000 m, by its id, so the spots never
// overlap) and frozen for good. So it no longer costs neighbour rebuilds by flying on, and no
// measurement over the bin sees it. ROS-free.
#pragma once

#include <cstdint>
#include <vector>

#include "agri_machine_stack/dem/clump.hpp"
#include "agri_machine_stack/dem/particles.hpp"

namespace agri_machine_stack {
namespace dem {

class LostParticles {
 public:
  /// The box the particles may be in. Throws DemError when lo is not below hi in x, y and z.
  void setDomain(const Vec3& lo, const Vec3& hi);
  bool hasDomain() const { return domain_; }

  size_t count() const { return count_; }
  double mass() const { return mass_; }  ///< kg
  /// Per particle: 1 once lost (empty before any is, or when there is no domain).
  const std::vector<uint8_t>& flags() const { return flags_; }
  /// True when some particle is lost and the flags cover all n particles.
  bool any(size_t n) const { return count_ > 0 && flags_.size() == n; }

  /// Parks and freezes (frozen[i] = 1) the free particles and the clumps outside the domain;
  /// clump_of gives each particle's clump or -1. True when any left this time.
  bool retire(Particles& p, std::vector<Clump>& clumps, std::vector<int32_t>& clump_of,
              std::vector<uint8_t>& frozen);
  /// Forgets every loss (a restore finds the parked particles again by retire()).
  void clear();
  /// The flags follow a sort of the particles: new index k was old order[k].
  void reorder(const std::vector<uint32_t>& order);

 private:
  bool domain_ = false;
  Vec3 lo_ = Vec3::Zero(), hi_ = Vec3::Zero();
  std::vector<uint8_t> flags_;
  size_t count_ = 0;
  double mass_ = 0.0;
};

}  // namespace dem
}  // namespace agri_machine_stack
