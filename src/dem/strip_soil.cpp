#include "agri_machine_stack/dem/strip_soil.hpp"

#include <algorithm>
#include <cmath>

namespace agri_machine_stack {
namespace dem {
namespace {

/// Size of an array indexed by particle id (ids are the indices the particles were added with).
size_t idSpan(const Particles& p) {
  uint32_t max_id = 0;
  for (size_t i = 0; i < p.size(); ++i) max_id = std::max(max_id, p.id[i]);
  return p.size() ? max_id + 1 : 0;
}

bool isOneOf(int species, const std::vector<int>& of) {
  return std::find(of.begin(), of.end(), species) != of.end();
}

}  // namespace

StripSoil::StripSoil(const Particles& p, const std::vector<int>& species, const Box& worked,
                     const Box& band)
    : band_(band) {
  marked_.assign(idSpan(p), 0);
  at_.assign(marked_.size(), Vec3::Zero());
  for (size_t i = 0; i < p.size(); ++i) {
    if (!isOneOf(p.species[i], species)) continue;
    if (!worked.contains(p.position(i))) continue;
    marked_[p.id[i]] = 1;
    at_[p.id[i]] = p.position(i);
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

std::optional<StripSoil::Whereabouts> StripSoil::whereabouts(
    const Particles& p, const std::vector<uint8_t>& lost) const {
  if (count_before_ == 0 || mass_before_ <= 0) return std::nullopt;
  Whereabouts w;
  std::array<std::vector<std::pair<double, double>>, 3> moved;  // (displacement, mass)
  double in_bin = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    const uint32_t id = p.id[i];
    if (id >= marked_.size() || !marked_[id] || (i < lost.size() && lost[i])) continue;
    const Vec3 x = p.position(i);
    if (x.x() < band_.x0 || x.x() >= band_.x1) continue;  // out of the bin: counted below
    const double m = p.mass[i];
    in_bin += m;
    if (band_.contains(x)) {
      w.kept += m;
    } else if (x.y() >= band_.y1) {
      w.beside_plus_y += m;
    } else if (x.y() < band_.y0) {
      w.beside_minus_y += m;
    }  // above or below the band's heights: neither beside nor out (not with its -1..10 m)
    const Vec3 d = x - at_[id];
    for (int k = 0; k < 3; ++k) moved[k].emplace_back(d[k], m);
  }
  const double to_percent = 100.0 / mass_before_;
  w.kept *= to_percent;
  w.beside_plus_y *= to_percent;
  w.beside_minus_y *= to_percent;
  w.out_of_bin = 100.0 * (mass_before_ - in_bin) / mass_before_;
  for (int k = 0; k < 3; ++k) {
    auto& v = moved[k];
    std::sort(v.begin(), v.end());
    const std::array<double, 3> at{0.1, 0.5, 0.9};
    size_t j = 0;
    double cum = 0.0;
    for (int q = 0; q < 3 && !v.empty(); ++q) {
      // The first displacement at which the mass below it reaches the share asked.
      while (j + 1 < v.size() && cum + v[j].second < at[q] * in_bin) cum += v[j++].second;
      w.displacement[k][q] = v[j].first;
    }
  }
  return w;
}

FurrowSlice::FurrowSlice(const Particles& p, const std::vector<int>& species, const Box& slice) {
  marks_.assign(idSpan(p), Mark{});
  double z_lo = 1e300, z_hi = -1e300;
  for (size_t i = 0; i < p.size(); ++i) {
    if (!isOneOf(p.species[i], species)) continue;
    const Vec3 x = p.position(i);
    if (!slice.contains(x)) continue;
    marks_[p.id[i]] = {true, false, x};
    ++count_;
    z_lo = std::min(z_lo, x.z());
    z_hi = std::max(z_hi, x.z());
  }
  const double top_from = z_hi - (z_hi - z_lo) / 3.0;
  for (auto& m : marks_) m.top = m.in && m.at.z() >= top_from;
}

std::optional<FurrowSlice::Moved> FurrowSlice::moved(const Particles& p,
                                                     const std::vector<uint8_t>& lost) const {
  Moved r;
  double mass = 0.0, top_mass = 0.0, top_z = 0.0, z = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    const uint32_t id = p.id[i];
    if (id >= marks_.size() || !marks_[id].in || (i < lost.size() && lost[i])) continue;
    const Vec3 x = p.position(i);
    r.displacement += p.mass[i] * (x - marks_[id].at);
    z += p.mass[i] * x.z();
    mass += p.mass[i];
    if (marks_[id].top) {
      top_z += p.mass[i] * x.z();
      top_mass += p.mass[i];
    }
    ++r.particles;
  }
  if (r.particles == 0 || !(mass > 0) || !(top_mass > 0)) return std::nullopt;
  r.displacement /= mass;
  r.middle_z = z / mass;
  r.top_z = top_z / top_mass;
  return r;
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

std::optional<double> columnPorosity(const Particles& p, const std::vector<int>& species,
                                     const Heightmap& h, double x0, double x1, double y0, double y1,
                                     double z_floor, const std::vector<uint8_t>& lost) {
  if (!(h.cell > 0) || h.nx <= 0 || h.ny <= 0) return std::nullopt;
  // Which cell each particle's centre lies in; its column counts it when under the surface.
  double columns = 0.0, solid = 0.0;
  auto cellOf = [&](double x, double y, int& i, int& j) {
    i = static_cast<int>(std::floor((x - h.x0) / h.cell));
    j = static_cast<int>(std::floor((y - h.y0) / h.cell));
    return i >= 0 && j >= 0 && i < h.nx && j < h.ny;
  };
  auto inRange = [&](int i, int j) {
    const double cx = h.x0 + (i + 0.5) * h.cell, cy = h.y0 + (j + 0.5) * h.cell;
    return cx >= x0 && cx < x1 && cy >= y0 && cy < y1;
  };
  for (int j = 0; j < h.ny; ++j) {
    for (int i = 0; i < h.nx; ++i) {
      const size_t c = static_cast<size_t>(j) * h.nx + i;
      if (inRange(i, j) && h.valid[c] && h.height[c] > z_floor)
        columns += (h.height[c] - z_floor) * h.cell * h.cell;
    }
  }
  if (!(columns > 0)) return std::nullopt;
  for (size_t k = 0; k < p.size(); ++k) {
    if (!isOneOf(p.species[k], species) || (k < lost.size() && lost[k])) continue;
    int i = 0, j = 0;
    if (!cellOf(p.x[k], p.y[k], i, j) || !inRange(i, j)) continue;
    const size_t c = static_cast<size_t>(j) * h.nx + i;
    if (!h.valid[c] || p.z[k] < z_floor || p.z[k] >= h.height[c]) continue;
    const double r = p.radius[k];
    solid += 4.0 / 3.0 * M_PI * r * r * r;
  }
  return 1.0 - solid / columns;
}

}  // namespace dem
}  // namespace agri_machine_stack
