#include "agri_machine_stack/dem/topology.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "agri_machine_stack/dem/species.hpp"

namespace agri_machine_stack {
namespace dem {

namespace {
bool sameParameters(const BondParameters& a, const BondParameters& b) {
  return a.normal_stiffness == b.normal_stiffness && a.shear_stiffness == b.shear_stiffness &&
         a.critical_normal == b.critical_normal && a.critical_shear == b.critical_shear &&
         a.radius_ratio == b.radius_ratio && a.moment_contribution == b.moment_contribution;
}
}  // namespace

ParallelBond Topology::bond(size_t q) const {
  const BondShape& sh = shapes_.at(q);
  return ParallelBond::ofRadius(params_[sh.params], sh.rb);
}

void Topology::addBond(uint32_t i, uint32_t j, const BondParameters& bp, const Particles& p) {
  if (i >= p.size() || j >= p.size() || i == j)
    throw DemError("a bond needs two distinct existing particles");
  const ParallelBond model(bp, p.radius[i], p.radius[j]);  // checks bp
  uint32_t set = 0;
  while (set < params_.size() && !sameParameters(params_[set], bp)) ++set;
  if (set == params_.size()) params_.push_back(bp);
  ends_.push_back(BondEnds{std::min(i, j), std::max(i, j)});
  states_.push_back(BondState{});
  shapes_.push_back(BondShape{model.radius(), model.polarMoment(), set});
  intact_stale_ = true;
}

const Topology::IntactBonds& Topology::intactBonds(size_t n) const {
  if (!intact_stale_ && intact_.start.size() == n + 1) return intact_;
  IntactBonds& o = intact_;
  o.bonds.clear();
  o.start.assign(n + 1, 0);
  for (size_t q = 0; q < ends_.size(); ++q) {
    const BondEnds& b = ends_[q];
    if (b.i >= n || b.j >= n) throw DemError("a bond's end is not a particle");
    if (states_[q].broken) continue;
    o.bonds.push_back(static_cast<uint32_t>(q));
    ++o.start[b.i + 1];
    ++o.start[b.j + 1];
  }
  for (size_t k = 0; k < n; ++k) o.start[k + 1] += o.start[k];
  o.list.resize(2 * o.bonds.size());
  std::vector<uint32_t> next(o.start.begin(), o.start.end() - 1);
  for (size_t r = 0; r < o.bonds.size(); ++r) {  // in bond order, so each particle's are too
    const BondEnds& b = ends_[o.bonds[r]];
    o.list[next[b.i]++] = static_cast<uint32_t>(2 * r);
    o.list[next[b.j]++] = static_cast<uint32_t>(2 * r + 1);
  }
  intact_stale_ = false;
  return o;
}

size_t Topology::addClump(Clump c, size_t n) {
  clump_of_.resize(n, -1);
  for (uint32_t i : c.members) clump_of_[i] = static_cast<int32_t>(clumps_.size());
  clumps_.push_back(std::move(c));
  return clumps_.size() - 1;
}

void Topology::remap(const std::vector<uint32_t>& to_new) {
  std::vector<int32_t> clump_of(to_new.size(), -1);
  for (size_t k = 0; k < to_new.size() && k < clump_of_.size(); ++k)
    clump_of[to_new[k]] = clump_of_[k];
  clump_of_.swap(clump_of);
  for (auto& c : clumps_) {
    for (auto& m : c.members) m = to_new[m];
  }
  for (auto& b : ends_) {
    b.i = to_new[b.i];
    b.j = to_new[b.j];
  }
  intact_stale_ = true;
}

double Topology::shortestBondPeriod(const Particles& p) const {
  double t = std::numeric_limits<double>::infinity();
  for (size_t q = 0; q < ends_.size(); ++q) {
    const BondEnds& b = ends_[q];
    const BondShape& sh = shapes_[q];
    const double m = std::min(p.mass[b.i], p.mass[b.j]);
    const double k = params_[sh.params].normal_stiffness * (M_PI * sh.rb * sh.rb);
    t = std::min(t, 2.0 * M_PI * std::sqrt(m / k));
  }
  return t;
}

size_t Topology::brokenBonds() const {
  size_t n = 0;
  for (const auto& s : states_) n += s.broken ? 1 : 0;
  return n;
}

std::vector<uint32_t> Topology::clusters(size_t n) const {
  std::vector<uint32_t> parent(n);
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<uint32_t>(i);
  auto find = [&](uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (size_t q = 0; q < ends_.size(); ++q) {
    if (states_[q].broken) continue;
    const BondEnds& b = ends_[q];
    const uint32_t a = find(b.i), c = find(b.j);
    if (a != c) parent[std::max(a, c)] = std::min(a, c);
  }
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = find(static_cast<uint32_t>(i));
  return parent;
}

}  // namespace dem
}  // namespace agri_machine_stack
