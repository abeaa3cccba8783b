#include "agri_machine_stack/dem/lost_particles.hpp"

#include "agri_machine_stack/dem/species.hpp"

namespace agri_machine_stack {
namespace dem {

void LostParticles::setDomain(const Vec3& lo, const Vec3& hi) {
  if (!(lo.array() < hi.array()).all() || !lo.allFinite() || !hi.allFinite()) {
    throw DemError("domain: lo must be below hi in x, y and z");
  }
  domain_ = true;
  lo_ = lo;
  hi_ = hi;
}

void LostParticles::clear() {
  flags_.clear();
  count_ = 0;
  mass_ = 0.0;
}

void LostParticles::reorder(const std::vector<uint32_t>& order) {
  if (flags_.size() != order.size()) return;
  std::vector<uint8_t> w(flags_.size());
  for (size_t k = 0; k < order.size(); ++k) w[k] = flags_[order[k]];
  flags_.swap(w);
}

bool LostParticles::retire(Particles& p, std::vector<Clump>& clumps, std::vector<int32_t>& clump_of,
                           std::vector<uint8_t>& frozen) {
  if (!domain_) return false;
  const size_t n = p.size();
  flags_.resize(n, 0);
  frozen.resize(n, 0);
  clump_of.resize(n, -1);
  auto park = [&](uint32_t id) {
    return Vec3(-1000.0 - 0.25 * (id % 1000), -1000.0 - 0.25 * (id / 1000), 1.0);
  };
  auto still = [&](size_t i) {
    p.setVelocity(i, Vec3::Zero());
    p.setSpin(i, Vec3::Zero());
    flags_[i] = 1;
    frozen[i] = 1;
  };
  bool any = false;
  for (size_t i = 0; i < n; ++i) {
    if (flags_[i]) continue;
    const Vec3 x = p.position(i);
    if ((x.array() >= lo_.array()).all() && (x.array() <= hi_.array()).all()) continue;
    any = true;
    if (clump_of[i] < 0) {
      const Vec3 at = park(p.id[i]);
      p.x[i] = at.x();
      p.y[i] = at.y();
      p.z[i] = at.z();
      still(i);
      ++count_;
      mass_ += p.mass[i];
      continue;
    }
    Clump& c = clumps[static_cast<size_t>(clump_of[i])];  // the body goes as one
    c.x = park(p.id[c.members.front()]);
    c.v.setZero();
    c.angular_momentum.setZero();
    c.placeMembers(p);
    for (uint32_t m : c.members) {
      still(m);
      ++count_;
    }
    mass_ += c.mass;
  }
  return any;
}

}  // namespace dem
}  // namespace agri_machine_stack
