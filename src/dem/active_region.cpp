// The moving active region of Simulation (see ActiveRegionOptions).
#include <algorithm>

#include "agri_machine_stack/dem/simulation.hpp"

namespace agri_machine_stack {
namespace dem {

void Simulation::buildNeighbors() {
  const bool any_lost = lost_.any(p_.size());
  nl_->build(p_, opt_.active_region.enabled || any_lost ? &frozen_ : nullptr,
             any_lost ? &lost_.flags() : nullptr);
  rebuild_pending_ = false;
}

size_t Simulation::activeCount() const {
  if (frozen_.size() != p_.size()) return p_.size();
  return static_cast<size_t>(std::count(frozen_.begin(), frozen_.end(), uint8_t{0}));
}

void Simulation::setActiveRegion(const ActiveRegionOptions& a) {
  opt_.active_region = a;
  updateActiveRegion();
  if (nl_) buildNeighbors();
}

bool Simulation::updateActiveRegion() {
  const ActiveRegionOptions& a = opt_.active_region;
  const size_t n = p_.size();
  const std::vector<uint8_t> before = frozen_;
  frozen_.assign(n, 0);
  const std::vector<uint8_t>& lost = lost_.flags();
  for (size_t i = 0; i < n; ++i) frozen_[i] = i < lost.size() ? lost[i] : 0;  // lost stay frozen
  const bool changed = before != frozen_;
  moves_dirty_ = moves_dirty_ || changed;
  if (!a.enabled || tools_.empty()) return changed;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const auto& t : tools_) {
    Vec3 l, h;
    t->worldBounds(l, h);
    lo = lo.cwiseMin(l);
    hi = hi.cwiseMax(h);
  }
  const double rest2 = a.rest_speed * a.rest_speed;
  for (size_t i = 0; i < n; ++i) {
    const bool inside = p_.x[i] >= lo.x() - a.margin && p_.x[i] <= hi.x() + a.margin &&
                        p_.y[i] >= lo.y() - a.margin && p_.y[i] <= hi.y() + a.margin;
    const double v2 = p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i] + p_.vz[i] * p_.vz[i];
    frozen_[i] = (inside || v2 > rest2) && !(i < lost.size() && lost[i]) ? 0 : 1;
  }
  // A body moves as one: any active member wakes the whole clump.
  for (const auto& c : topo_.clumps_) {
    bool any = false;
    for (uint32_t m : c.members) any |= frozen_[m] == 0;
    for (uint32_t m : c.members) frozen_[m] = any ? 0 : 1;
  }
  if (frozen_ == before) return false;
  moves_dirty_ = true;
  return true;
}

bool Simulation::retireLeavers() {
  if (!lost_.retire(p_, topo_.clumps_, topo_.clump_of_, frozen_)) return false;
  moves_dirty_ = true;
  rebuild_pending_ = true;
  return true;
}

}  // namespace dem
}  // namespace agri_machine_stack
