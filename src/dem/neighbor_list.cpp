#include "agri_machine_stack/dem/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "agri_machine_stack/dem/species.hpp"

namespace agri_machine_stack {
namespace dem {

NeighborList::NeighborList(double skin, double range) : skin_(skin), range_(range) {
  if (!(skin > 0.0)) throw DemError("the neighbour skin must be > 0 m");
  if (!(range >= 0.0)) throw DemError("the interaction range beyond contact must be >= 0 m");
}

size_t NeighborList::firstPairOf(uint32_t i) const {
  return static_cast<size_t>(
      std::lower_bound(pairs_.begin(), pairs_.end(), std::make_pair(i, uint32_t{0})) -
      pairs_.begin());
}

double NeighborList::maxDisplacement(const Particles& p) const {
  double m2 = 0.0;
  for (size_t i = 0; i < x0_.size() && i < p.size(); ++i) {
    const double dx = p.x[i] - x0_[i], dy = p.y[i] - y0_[i], dz = p.z[i] - z0_[i];
    m2 = std::max(m2, dx * dx + dy * dy + dz * dz);
  }
  return std::sqrt(m2);
}

bool NeighborList::needsRebuild(const Particles& p) const {
  return x0_.size() != p.size() || maxDisplacement(p) > 0.5 * skin_;
}

void NeighborList::build(const Particles& p, const std::vector<uint8_t>* frozen,
                         const std::vector<uint8_t>* parked) {
  ++builds_;
  const size_t n = p.size();
  x0_ = p.x;
  y0_ = p.y;
  z0_ = p.z;
  // The last list becomes the old one. The buffers keep their memory from build to build, so
  // a rebuild does not ask the system for fresh pages.
  std::vector<std::pair<uint32_t, uint32_t>>& old_pairs = old_pairs_;
  std::vector<Vec3>& old_shear = old_shear_;
  old_pairs.swap(pairs_);
  old_shear.swap(shear_);
  pairs_.clear();
  shear_.clear();
  held_.clear();
  if (n < 2) return;
  const double rmax = *std::max_element(p.radius.begin(), p.radius.end());
  const double cell = 2.0 * rmax + skin_ + range_;
  double ox = 1e300, oy = 1e300, oz = 1e300, hx = -1e300, hy = -1e300, hz = -1e300;
  const bool skip = parked && parked->size() == n;
  for (int pass = 0; pass < 2 && hx < ox; ++pass) {  // every particle when all are parked
    for (size_t i = 0; i < n; ++i) {
      if (pass == 0 && skip && (*parked)[i]) continue;
      ox = std::min(ox, p.x[i]);
      hx = std::max(hx, p.x[i]);
      oy = std::min(oy, p.y[i]);
      hy = std::max(hy, p.y[i]);
      oz = std::min(oz, p.z[i]);
      hz = std::max(hz, p.z[i]);
    }
  }
  auto cellsOver = [&](double lo, double hi) {
    return std::max(1, static_cast<int>((hi - lo) / cell) + 1);
  };
  const double full =
      static_cast<double>(cellsOver(ox, hx)) * cellsOver(oy, hy) * cellsOver(oz, hz);
  if (full > 32.0 * n + 1e5) {
    // A few particles far from the rest (soil thrown out of an open bin) would stretch the
    // grid over empty space (tens of millions of cells, each rebuild). The grid then covers
    // the 0.5-99.5 % range of each axis and the particles beyond go to its edge cells: pairs
    // stay exact (clamping keeps particles in reach in the same or neighbouring cells, and
    // every candidate is distance-checked), only the edge cells hold more.
    auto range = [&](const std::vector<double>& v, double& lo, double& hi) {
      std::vector<double> s;
      for (size_t i = 0; i < n; ++i) {
        if (!skip || !(*parked)[i]) s.push_back(v[i]);
      }
      if (s.empty()) s = v;
      const size_t m = s.size(), k = m / 200;
      std::nth_element(s.begin(), s.begin() + k, s.end());
      lo = s[k];
      std::nth_element(s.begin(), s.begin() + (m - 1 - k), s.end());
      hi = s[m - 1 - k];
    };
    range(p.x, ox, hx);
    range(p.y, oy, hy);
    range(p.z, oz, hz);
    ++capped_builds_;
  }
  const int nx = cellsOver(ox, hx), ny = cellsOver(oy, hy), nz = cellsOver(oz, hz);
  const size_t ncell = static_cast<size_t>(nx) * ny * nz;
  cells_ = ncell;
  std::vector<uint32_t>& cell_of = cell_of_;
  std::vector<int>&cx = cx_, &cy = cy_, &cz = cz_;
  cell_of.resize(n);
  cx.resize(n);
  cy.resize(n);
  cz.resize(n);
  cell_start_.assign(ncell + 1, 0);
  // x slowest: cells (and a cell-ordered particle array) run along the bin's length.
  auto index = [&](int ix, int iy, int iz) {
    return (static_cast<size_t>(ix) * ny + iy) * nz + iz;
  };
  for (size_t i = 0; i < n; ++i) {
    cx[i] = std::clamp(static_cast<int>(std::floor((p.x[i] - ox) / cell)), 0, nx - 1);
    cy[i] = std::clamp(static_cast<int>(std::floor((p.y[i] - oy) / cell)), 0, ny - 1);
    cz[i] = std::clamp(static_cast<int>(std::floor((p.z[i] - oz) / cell)), 0, nz - 1);
    cell_of[i] = static_cast<uint32_t>(index(cx[i], cy[i], cz[i]));
    ++cell_start_[cell_of[i] + 1];
  }
  for (size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.assign(n, 0);
  std::vector<uint32_t>& fill = fill_;
  fill.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (size_t i = 0; i < n; ++i) cell_items_[fill[cell_of[i]]++] = static_cast<uint32_t>(i);
  const bool masked = frozen && frozen->size() == n;
  std::vector<uint32_t> live(masked ? ncell : 0, 0);  // active particles per cell
  if (masked) {
    for (size_t i = 0; i < n; ++i) live[cell_of[i]] += (*frozen)[i] ? 0 : 1;
  }
  // Particle by particle, its partners j > i in ascending order: the list comes out sorted.
  // Each thread lists a contiguous range of i; the ranges are joined in order, so the list
  // is the same on any thread count.
  const int threads = std::max(1, omp_get_max_threads());
  std::vector<std::vector<std::pair<uint32_t, uint32_t>>>& part = part_;
  if (part.size() < static_cast<size_t>(threads)) part.resize(static_cast<size_t>(threads));
#pragma omp parallel num_threads(threads)
  {
    const int me = omp_get_thread_num(), nth = omp_get_num_threads();
    const uint32_t i0 = static_cast<uint32_t>(n * static_cast<size_t>(me) / nth);
    const uint32_t i1 = static_cast<uint32_t>(n * static_cast<size_t>(me + 1) / nth);
    std::vector<std::pair<uint32_t, uint32_t>>& out = part[static_cast<size_t>(me)];
    out.clear();
    out.reserve(static_cast<size_t>(8) * (i1 - i0));
    std::vector<uint32_t> mine;
    for (uint32_t i = i0; i < i1; ++i) {
      size_t kept = 0;
      const bool i_frozen = masked && (*frozen)[i];
      if (i_frozen) {  // a frozen particle only pairs with active ones: any in reach?
        uint32_t near = 0;
        for (int dx = -1; dx <= 1; ++dx) {
          for (int dy = -1; dy <= 1; ++dy) {
            for (int dz = -1; dz <= 1; ++dz) {
              const int jx = cx[i] + dx, jy = cy[i] + dy, jz = cz[i] + dz;
              if (jx >= 0 && jy >= 0 && jz >= 0 && jx < nx && jy < ny && jz < nz)
                near += live[index(jx, jy, jz)];
            }
          }
        }
        if (near == 0) continue;
      }
      const double xi = p.x[i], yi = p.y[i], zi = p.z[i], reach_i = p.radius[i] + skin_ + range_;
      for (int dx = -1; dx <= 1; ++dx) {
        const int jx = cx[i] + dx;
        if (jx < 0 || jx >= nx) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          const int jy = cy[i] + dy;
          if (jy < 0 || jy >= ny) continue;
          // The three cells along z are consecutive: one run of items.
          const int z0 = std::max(0, cz[i] - 1), z1 = std::min(nz - 1, cz[i] + 1);
          const uint32_t b0 = cell_start_[index(jx, jy, z0)],
                         b1 = cell_start_[index(jx, jy, z1) + 1];
          // Without a branch on the distance: about one candidate in six is kept, in no
          // order a predictor could learn. Each is written, and kept when in reach.
          if (mine.size() < kept + (b1 - b0)) mine.resize(2 * (kept + (b1 - b0)));
          for (uint32_t b = b0; b < b1; ++b) {
            const uint32_t j = cell_items_[b];
            if (j <= i || (i_frozen && (*frozen)[j])) continue;
            const double ddx = xi - p.x[j], ddy = yi - p.y[j], ddz = zi - p.z[j];
            const double cut = reach_i + p.radius[j];
            mine[kept] = j;
            kept += ddx * ddx + ddy * ddy + ddz * ddz < cut * cut;
          }
        }
      }
      std::sort(mine.begin(), mine.begin() + static_cast<long>(kept));
      for (size_t q = 0; q < kept; ++q) out.emplace_back(i, mine[q]);
    }
  }
  size_t total = 0;
  for (int t = 0; t < threads; ++t) total += part[static_cast<size_t>(t)].size();
  pairs_.reserve(total);
  for (int t = 0; t < threads; ++t) {
    const auto& v = part[static_cast<size_t>(t)];
    pairs_.insert(pairs_.end(), v.begin(), v.end());
  }
  // Carry the contact history over to the pairs that remain (both lists are sorted; each
  // thread merges a range of the new list).
  // Every slot is written below (its old history or zero): no filling first.
  shear_.resize(pairs_.size());
  held_.resize(pairs_.size());
  const long np = static_cast<long>(pairs_.size());
#pragma omp parallel num_threads(threads)
  {
    const int me = omp_get_thread_num(), nth = omp_get_num_threads();
    const size_t k0 = static_cast<size_t>(np * me / nth),
                 k1 = static_cast<size_t>(np * (me + 1) / nth);
    if (k0 < k1) {
      size_t a = static_cast<size_t>(
          std::lower_bound(old_pairs.begin(), old_pairs.end(), pairs_[k0]) - old_pairs.begin());
      for (size_t k = k0; k < k1; ++k) {
        while (a < old_pairs.size() && old_pairs[a] < pairs_[k]) ++a;
        const bool kept =
            a < old_pairs.size() && old_pairs[a] == pairs_[k] && !old_shear[a].isZero(0.0);
        shear_[k] = kept ? old_shear[a] : Vec3::Zero();
        held_[k] = kept ? 1 : 0;
      }
    }
  }
}

long NeighborList::find(uint32_t i, uint32_t j) const {
  const auto key = std::make_pair(i, j);
  auto it = std::lower_bound(pairs_.begin(), pairs_.end(), key);
  return it != pairs_.end() && *it == key ? static_cast<long>(it - pairs_.begin()) : -1;
}

}  // namespace dem
}  // namespace agri_machine_stack
