#include "agri_machine_stack/dem/neighbor_list.hpp"

#include <algorithm>
#include <cmath>

#include "agri_machine_stack/dem/species.hpp"

namespace agri_machine_stack {
namespace dem {

NeighborList::NeighborList(double skin) : skin_(skin) {
  if (!(skin > 0.0)) throw DemError("the neighbour skin must be > 0 m");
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

void NeighborList::build(const Particles& p) {
  ++builds_;
  const size_t n = p.size();
  x0_ = p.x;
  y0_ = p.y;
  z0_ = p.z;
  std::vector<std::pair<uint32_t, uint32_t>> old_pairs;
  std::vector<Vec3> old_shear;
  old_pairs.swap(pairs_);
  old_shear.swap(shear_);
  pair_start_.assign(n + 1, 0);
  pair_of_.clear();
  if (n < 2) return;
  const double rmax = *std::max_element(p.radius.begin(), p.radius.end());
  const double cell = 2.0 * rmax + skin_;
  const auto [xmin, xmax] = std::minmax_element(p.x.begin(), p.x.end());
  const auto [ymin, ymax] = std::minmax_element(p.y.begin(), p.y.end());
  const auto [zmin, zmax] = std::minmax_element(p.z.begin(), p.z.end());
  const double ox = *xmin, oy = *ymin, oz = *zmin;
  const int nx = std::max(1, static_cast<int>((*xmax - ox) / cell) + 1);
  const int ny = std::max(1, static_cast<int>((*ymax - oy) / cell) + 1);
  const int nz = std::max(1, static_cast<int>((*zmax - oz) / cell) + 1);
  const size_t ncell = static_cast<size_t>(nx) * ny * nz;
  std::vector<uint32_t> cell_of(n);
  cell_start_.assign(ncell + 1, 0);
  auto index = [&](int ix, int iy, int iz) { return (static_cast<size_t>(iz) * ny + iy) * nx + ix; };
  for (size_t i = 0; i < n; ++i) {
    const int ix = std::min(nx - 1, static_cast<int>((p.x[i] - ox) / cell));
    const int iy = std::min(ny - 1, static_cast<int>((p.y[i] - oy) / cell));
    const int iz = std::min(nz - 1, static_cast<int>((p.z[i] - oz) / cell));
    cell_of[i] = static_cast<uint32_t>(index(ix, iy, iz));
    ++cell_start_[cell_of[i] + 1];
  }
  for (size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.assign(n, 0);
  std::vector<uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (size_t i = 0; i < n; ++i) cell_items_[fill[cell_of[i]]++] = static_cast<uint32_t>(i);
  for (int iz = 0; iz < nz; ++iz) {
    for (int iy = 0; iy < ny; ++iy) {
      for (int ix = 0; ix < nx; ++ix) {
        const size_t c = index(ix, iy, iz);
        for (uint32_t a = cell_start_[c]; a < cell_start_[c + 1]; ++a) {
          const uint32_t i = cell_items_[a];
          for (int dz = -1; dz <= 1; ++dz) {
            for (int dy = -1; dy <= 1; ++dy) {
              for (int dx = -1; dx <= 1; ++dx) {
                const int jx = ix + dx, jy = iy + dy, jz = iz + dz;
                if (jx < 0 || jy < 0 || jz < 0 || jx >= nx || jy >= ny || jz >= nz) continue;
                const size_t d = index(jx, jy, jz);
                for (uint32_t b = cell_start_[d]; b < cell_start_[d + 1]; ++b) {
                  const uint32_t j = cell_items_[b];
                  if (j <= i) continue;
                  const double ddx = p.x[i] - p.x[j], ddy = p.y[i] - p.y[j], ddz = p.z[i] - p.z[j];
                  const double cut = p.radius[i] + p.radius[j] + skin_;
                  if (ddx * ddx + ddy * ddy + ddz * ddz < cut * cut) pairs_.emplace_back(i, j);
                }
              }
            }
          }
        }
      }
    }
  }
  std::sort(pairs_.begin(), pairs_.end());  // deterministic order, whatever the cells
  // Per-particle pair lists in ascending pair order (the order forces are summed in).
  for (const auto& pr : pairs_) {
    ++pair_start_[pr.first + 1];
    ++pair_start_[pr.second + 1];
  }
  for (size_t i = 0; i < n; ++i) pair_start_[i + 1] += pair_start_[i];
  pair_of_.assign(2 * pairs_.size(), 0);
  {
    std::vector<uint32_t> fill(pair_start_.begin(), pair_start_.end() - 1);
    for (size_t k = 0; k < pairs_.size(); ++k) {
      pair_of_[fill[pairs_[k].first]++] = static_cast<uint32_t>(k);
      pair_of_[fill[pairs_[k].second]++] = static_cast<uint32_t>(k);
    }
  }
  // Carry the contact history over to the pairs that remain (both lists are sorted).
  shear_.assign(pairs_.size(), Vec3::Zero());
  size_t a = 0;
  for (size_t k = 0; k < pairs_.size(); ++k) {
    while (a < old_pairs.size() && old_pairs[a] < pairs_[k]) ++a;
    if (a < old_pairs.size() && old_pairs[a] == pairs_[k]) shear_[k] = old_shear[a];
  }
}

long NeighborList::find(uint32_t i, uint32_t j) const {
  const auto key = std::make_pair(i, j);
  auto it = std::lower_bound(pairs_.begin(), pairs_.end(), key);
  return it != pairs_.end() && *it == key ? static_cast<long>(it - pairs_.begin()) : -1;
}

}  // namespace dem
}  // namespace agri_machine_stack
