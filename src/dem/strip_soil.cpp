#include "agri_machine_stack/dem/strip_soil.hpp"

#include <algorithm>

namespace agri_machine_stack {
namespace dem {

StripSoil::StripSoil(const Particles& p, const std::vector<int>& species, const Box& worked,
                     const Box& band)
    : band_(band) {
  uint32_t max_id = 0;
  for (size_t i = 0; i < p.size(); ++i) max_id = std::max(max_id, p.id[i]);
  marked_.assign(p.size() ? max_id + 1 : 0, 0);
  for (size_t i = 0; i < p.size(); ++i) {
    if (std::find(species.begin(), species.end(), p.species[i]) == species.end()) continue;
    if (!worked.contains(p.position(i))) continue;
    marked_[p.id[i]] = 1;
    mass_before_ += p.mass[i];
    ++count_before_;
  }
}

std::optional<double> StripSoil::keptPercent(const Particles& p) const {
  if (count_before_ == 0 || mass_before_ <= 0) return std::nullopt;
  double kept = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    const uint32_t id = p.id[i];
    if (id < marked_.size() && marked_[id] && band_.contains(p.position(i))) kept += p.mass[i];
  }
  return 100.0 * kept / mass_before_;
}

std::optional<double> meanLevel(const Heightmap& h, double x0, double x1, double y0, double y1) {
  double s = 0.0;
  size_t n = 0;
  for (int j = 0; j < h.ny; ++j) {
    const double y = h.y0 + (j + 0.5) * h.cell;
    if (y < y0 || y >= y1) continue;
    for (int i = 0; i < h.nx; ++i) {
      const double x = h.x0 + (i + 0.5) * h.cell;
      const size_t c = static_cast<size_t>(j) * h.nx + i;
      if (x < x0 || x >= x1 || !h.valid[c]) continue;
      s += h.height[c];
      ++n;
    }
  }
  if (n == 0) return std::nullopt;
  return s / static_cast<double>(n);
}

}  // namespace dem
}  // namespace agri_machine_stack
