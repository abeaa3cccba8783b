#include "agri_machine_stack/dem/active_region.hpp"

#include <algorithm>

namespace agri_machine_stack {
namespace dem {

size_t ActiveRegion::activeCount(size_t n) const {
  if (frozen_.size() != n) return n;
  return static_cast<size_t>(std::count(frozen_.begin(), frozen_.end(), uint8_t{0}));
}

bool ActiveRegion::update(const ActiveRegionOptions& a, const Particles& p,
                          const std::vector<std::shared_ptr<ToolMesh>>& tools,
                          const std::vector<uint8_t>& lost, const std::vector<Clump>& clumps) {
  const size_t n = p.size();
  const std::vector<uint8_t> before = frozen_;
  frozen_.assign(n, 0);
  for (size_t i = 0; i < n; ++i) frozen_[i] = i < lost.size() ? lost[i] : 0;  // lost stay frozen
  if (!a.enabled || tools.empty()) return before != frozen_;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const auto& t : tools) {
    Vec3 l, h;
    t->worldBounds(l, h);
    lo = lo.cwiseMin(l);
    hi = hi.cwiseMax(h);
  }
  const double rest2 = a.rest_speed * a.rest_speed;
  for (size_t i = 0; i < n; ++i) {
    const bool inside = p.x[i] >= lo.x() - a.margin && p.x[i] <= hi.x() + a.margin &&
                        p.y[i] >= lo.y() - a.margin && p.y[i] <= hi.y() + a.margin;
    const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
    frozen_[i] = (inside || v2 > rest2) && !(i < lost.size() && lost[i]) ? 0 : 1;
  }
  // A body moves as one: any active member wakes the whole clump.
  for (const auto& c : clumps) {
    bool any = false;
    for (uint32_t m : c.members) any |= frozen_[m] == 0;
    for (uint32_t m : c.members) frozen_[m] = any ? 0 : 1;
  }
  return frozen_ != before;
}

}  // namespace dem
}  // namespace agri_machine_stack
