// Simulation state kept across a restart or a reordering: contact history out and in,
// restore from a checkpoint, and sorting the particles by cell.
#include <algorithm>
#include <cmath>
#include <string>

#include "agri_machine_stack/dem/simulation.hpp"

namespace agri_machine_stack {
namespace dem {

void Simulation::restore(SavedState s) {
  Particles& p = s.particles;
  if (p.size() == 0) throw DemError("restore: no particles");
  if (!s.clumps.empty() && s.clumps.size() != topo_.clumps_.size())
    throw DemError("restore: " + std::to_string(s.clumps.size()) + " clumps saved, the run has " +
                   std::to_string(topo_.clumps_.size()));
  if (s.bond_ends.size() != s.bond_states.size() ||
      (!s.bond_ends.empty() && s.bond_ends.size() != topo_.bondCount()))
    throw DemError("restore: " + std::to_string(s.bond_ends.size()) + " bonds saved, the run has " +
                   std::to_string(topo_.bondCount()));
  for (size_t k = 0; k < s.clumps.size(); ++k) {
    Clump& c = topo_.clumps_[k];
    const ClumpMotion& m = s.clumps[k];
    c.x = m.x;
    c.v = m.v;
    c.q = m.q;
    c.angular_momentum = m.angular_momentum;
    c.force = m.force;
    c.torque = m.torque;
  }
  if (p.id.size() != p.size()) {
    p.id.resize(p.size());
    for (size_t k = 0; k < p.id.size(); ++k) p.id[k] = static_cast<uint32_t>(k);
  }
  if (p.size() == p_.size()) {
    // The saved run may have reordered its particles: carry clumps and bonds over by id.
    std::vector<uint32_t> index_of_id(p.size(), 0);
    for (size_t k = 0; k < p.size(); ++k) {
      if (p.id[k] >= p.size()) throw DemError("restore: particle id out of range");
      index_of_id[p.id[k]] = static_cast<uint32_t>(k);
    }
    std::vector<uint32_t> to_new(p_.size());
    for (size_t k = 0; k < p_.size(); ++k) {
      const uint32_t id = k < p_.id.size() ? p_.id[k] : static_cast<uint32_t>(k);
      to_new[k] = index_of_id[id];
    }
    remapTopology(to_new);
  }
  p_ = std::move(p);
  // Lost particles are found again below (outside the domain, parked) before the list.
  lost_.clear();
  moves_dirty_ = true;
  t_ = s.time;
  step_ = s.step;
  dt_ = s.dt;
  makeNeighborList();
  if (s.frozen.size() == p_.size()) {
    region_.frozen_ = std::move(s.frozen);
  } else {
    updateActiveRegion();
  }
  retireLeavers();
  buildNeighbors();
  wall_shear_.assign(p_.size() * walls_.size(), Vec3::Zero());
  wall_held_.assign(p_.size() * walls_.size(), 0);
  tool_shear_.assign(p_.size() * tools_.size(), Vec3::Zero());
  applyHistory(s.history);
  // The bonds now stand in the saved run's order: their ends must be the saved ones.
  for (size_t k = 0; k < s.bond_ends.size(); ++k) {
    const BondEnds& b = topo_.ends_[k];
    if (b.i != s.bond_ends[k].first || b.j != s.bond_ends[k].second)
      throw DemError("restore: the saved bonds differ from the run's (bond " + std::to_string(k) +
                     ")");
    topo_.states_[k] = s.bond_states[k];
  }
  topo_.noteBroken();
  bonds_broke_ = false;
}

void Simulation::applyHistory(const History& h) {
  const size_t nw = walls_.size(), nt = tools_.size();
  for (const auto& kv : h) {
    const uint32_t i = static_cast<uint32_t>(kv.first >> 32),
                   j = static_cast<uint32_t>(kv.first & 0xffffffffu);
    if (j >= 0xC0000000u) {
      if (i < p_.size() && j - 0xC0000000u < nt)
        tool_shear_[i * nt + (j - 0xC0000000u)] = kv.second;
    } else if (j >= 0x80000000u) {
      if (i < p_.size() && j - 0x80000000u < nw)
        wall_shear_[i * nw + (j - 0x80000000u)] = kv.second;
      if (i < p_.size() && j - 0x80000000u < nw) wall_held_[i * nw + (j - 0x80000000u)] = 1;
    } else {
      const long k = nl_->find(i, j);
      if (k < 0) throw DemError("restore: a contact in the history is not a neighbour pair");
      nl_->shear(static_cast<size_t>(k)) = kv.second;
      nl_->held()[static_cast<size_t>(k)] = 1;
    }
  }
}

void Simulation::remapTopology(const std::vector<uint32_t>& to_new) {
  moves_dirty_ = true;
  topo_.remap(to_new);
}

void Simulation::reorderByCell() {
  buildNeighbors();
  const std::vector<uint32_t> order = nl_->cellOrder();
  const size_t n = p_.size();
  if (order.size() != n) return;  // fewer than two particles: nothing to sort
  std::vector<uint32_t> to_new(n);
  for (size_t k = 0; k < n; ++k) to_new[order[k]] = static_cast<uint32_t>(k);
  // Pair history by the new indices; walls' and tools' rows move with their particles.
  History h;
  const auto& pairs = nl_->pairs();
  for (size_t k = 0; k < pairs.size(); ++k) {
    if (nl_->shears()[k].isZero(0.0)) continue;
    const uint32_t a = to_new[pairs[k].first], b = to_new[pairs[k].second];
    h[pairKey(std::min(a, b), std::max(a, b))] = nl_->shears()[k];
  }
  auto rows = [&](auto& v, size_t width) {
    auto w = v;
    for (size_t k = 0; k < n; ++k) {
      for (size_t c = 0; c < width; ++c) w[k * width + c] = v[order[k] * width + c];
    }
    v.swap(w);
  };
  sizeHistory();
  rows(wall_shear_, walls_.size());
  rows(wall_held_, walls_.size());
  rows(tool_shear_, tools_.size());
  rows(region_.frozen_, 1);
  lost_.reorder(order);
  p_.permute(order);
  remapTopology(to_new);
  makeNeighborList();
  buildNeighbors();
  applyHistory(h);
}

Simulation::History Simulation::history() const {
  History h;
  const auto& pairs = nl_->pairs();
  for (size_t k = 0; k < pairs.size(); ++k) {
    if (!nl_->shears()[k].isZero(0.0))
      h[pairKey(pairs[k].first, pairs[k].second)] = nl_->shears()[k];
  }
  const size_t nw = walls_.size(), nt = tools_.size();
  for (size_t i = 0; i < p_.size(); ++i) {
    for (size_t w = 0; w < nw; ++w) {
      const Vec3& v = wall_shear_[i * nw + w];
      if (!v.isZero(0.0))
        h[pairKey(static_cast<uint32_t>(i), 0x80000000u + static_cast<uint32_t>(w))] = v;
    }
    for (size_t t = 0; t < nt; ++t) {
      const Vec3& v = tool_shear_[i * nt + t];
      if (!v.isZero(0.0))
        h[pairKey(static_cast<uint32_t>(i), 0xC0000000u + static_cast<uint32_t>(t))] = v;
    }
  }
  return h;
}

size_t Simulation::addParticle(const Vec3& p, double r, double density, int species,
                               const Vec3& v) {
  if (species < 0 || static_cast<size_t>(species) >= mat_.count())
    throw DemError("addParticle: species " + std::to_string(species) + " unknown");
  if (!(r > 0) || !(density > 0) || !p.allFinite() || !v.allFinite()) {
    throw DemError(
        "addParticle: needs radius > 0 m, density > 0 kg/m^3 and a finite position and velocity "
        "(radius " +
        std::to_string(r) + ", density " + std::to_string(density) + ")");
  }
  const size_t i = p_.add(p, r, density, species, v);
  topo_.clump_of_.resize(p_.size(), -1);
  sizeHistory();
  moves_dirty_ = true;
  rebuild_pending_ = true;
  return i;
}

void Simulation::setTimeStep(double dt) {
  if (!(dt > 0) || !std::isfinite(dt))
    throw DemError("time step must be > 0 s and finite, not " + std::to_string(dt));
  dt_ = dt;
}

void Simulation::setMaxSpeed(double v) {
  if (!(v > 0)) throw DemError("max speed must be > 0 m/s, not " + std::to_string(v));
  opt_.max_speed = v;
}

double Simulation::rayleighStep(int species, double radius) const {
  return opt_.rayleigh_fraction * rayleighTime(mat_.species(species), radius);
}

// The active region and the lost particles, as the step uses them.
void Simulation::buildNeighbors() {
  const bool any_lost = lost_.any(p_.size());
  nl_->build(p_, opt_.active_region.enabled || any_lost ? &region_.frozen_ : nullptr,
             any_lost ? &lost_.flags() : nullptr);
  rebuild_pending_ = false;
}

size_t Simulation::activeCount() const { return region_.activeCount(p_.size()); }

void Simulation::setActiveRegion(const ActiveRegionOptions& a) {
  opt_.active_region = a;
  updateActiveRegion();
  if (nl_) buildNeighbors();
}

bool Simulation::updateActiveRegion() {
  const bool changed = region_.update(opt_.active_region, p_, tools_, lost_.flags(), topo_.clumps_);
  moves_dirty_ = moves_dirty_ || changed;
  return changed;
}

bool Simulation::retireLeavers() {
  if (!lost_.retire(p_, topo_.clumps_, topo_.clump_of_, region_.frozen_)) return false;
  moves_dirty_ = true;
  rebuild_pending_ = true;
  return true;
}

}  // namespace dem
}  // namespace agri_machine_stack
