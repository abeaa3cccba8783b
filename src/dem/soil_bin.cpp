#include "agri_machine_stack/dem/soil_bin.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <random>

#include "agri_machine_stack/dem/energy.hpp"
#include "agri_machine_stack/dem/soil_sample.hpp"

namespace agri_machine_stack {
namespace dem {
namespace {
double meanVolume(double a, double b) {
  // E[r^3] for r uniform in [a, b] = (b^4 - a^4) / (4 (b - a)).
  const double r3 = b > a ? (std::pow(b, 4) - std::pow(a, 4)) / (4 * (b - a)) : a * a * a;
  return 4.0 / 3.0 * M_PI * r3;
}
}  // namespace

BedInfo generateBed(Simulation& sim, const BedSpec& s, int tilled, int pan, int wall) {
  if (!(s.length > 0 && s.width > 0 && s.tilled_depth > 0 && s.pan_depth >= 0 && s.radius_min > 0 &&
        s.radius_max >= s.radius_min)) {
    throw DemError("bed: sizes and radii must be > 0 (radius_max >= radius_min)");
  }
  if (!(s.tilled_porosity > 0 && s.tilled_porosity < 1 && s.pan_porosity > 0 &&
        s.pan_porosity < 1)) {
    throw DemError("bed: porosities must lie in (0, 1)");
  }
  sim.addWall({Vec3::Zero(), Vec3::UnitZ(), wall, Vec3::Zero()});
  sim.addWall({Vec3::Zero(), Vec3::UnitX(), wall, Vec3::Zero()});
  sim.addWall({Vec3(s.length, 0, 0), -Vec3::UnitX(), wall, Vec3::Zero()});
  sim.addWall({Vec3::Zero(), Vec3::UnitY(), wall, Vec3::Zero()});
  sim.addWall({Vec3(0, s.width, 0), -Vec3::UnitY(), wall, Vec3::Zero()});
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> ur(s.radius_min, s.radius_max), jit(-1.0, 1.0);
  const double vmean = meanVolume(s.radius_min, s.radius_max);
  BedInfo info;
  info.first = sim.particles().size();
  auto layer = [&](double z0, double z1, double porosity, int species, double& generated) {
    double step = std::cbrt(vmean / (1.0 - porosity));
    step = std::max(step, 2.02 * s.radius_max);
    const int nx = static_cast<int>((s.length - 2 * s.radius_max) / step) + 1;
    const int ny = static_cast<int>((s.width - 2 * s.radius_max) / step) + 1;
    const int nz = std::max(1, static_cast<int>(std::round((z1 - z0) / step)));
    const double gap = 0.5 * (step - 2 * s.radius_max);
    double solid = 0.0;
    for (int k = 0; k < nz; ++k) {
      for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
          const Vec3 c(s.radius_max + i * step + gap * jit(rng),
                       s.radius_max + j * step + gap * jit(rng), z0 + s.radius_max + k * step);
          const double r = ur(rng);
          sim.particles().add(c, r, sim.materials().species(species).density, species);
          solid += 4.0 / 3.0 * M_PI * r * r * r;
        }
      }
    }
    generated = 1.0 - solid / (s.length * s.width * nz * step);
    return z0 + nz * step;
  };
  double top = 0.0;
  if (s.pan_depth > 0)
    top = layer(0.0, s.pan_depth, s.pan_porosity, pan, info.generated_porosity_pan);
  layer(top, top + s.tilled_depth, s.tilled_porosity, tilled, info.generated_porosity_tilled);
  info.count = sim.particles().size() - info.first;
  return info;
}

namespace {
// Moves the end wall at x = `x` (inward normal `inward` along x) far off, keeping its index,
// and puts a sill plate across the bin there, from the floor to `sill_top`.
std::shared_ptr<ToolMesh> openEnd(Simulation& sim, double x, double inward, double width,
                                  double sill_top, int species, const char* name) {
  for (size_t k = 0; k < sim.walls().size(); ++k) {
    const PlaneWall& w = sim.walls()[k];
    if (w.normal.x() * inward > 0.99 && std::abs(w.point.x() - x) < 1e-12)
      sim.moveWall(k, Vec3(x - inward * 1e3, w.point.y(), w.point.z()), w.velocity);
  }
  if (!(sill_top > 0)) return nullptr;
  return plate(sim, name, quad({x, 0, 0}, {x, width, 0}, {x, width, sill_top}, {x, 0, sill_top}),
               species);
}
}  // namespace

std::shared_ptr<ToolMesh> openEntry(Simulation& sim, double width, double sill_top, int species) {
  return openEnd(sim, 0.0, 1.0, width, sill_top, species, "entry sill");
}

std::shared_ptr<ToolMesh> openExit(Simulation& sim, double length, double width, double sill_top,
                                   int species) {
  return openEnd(sim, length, -1.0, width, sill_top, species, "exit sill");
}

std::optional<double> meanHeight(const Heightmap& h) {
  double sum = 0.0;
  size_t n = 0;
  for (size_t c = 0; c < h.height.size(); ++c) {
    if (!h.valid[c]) continue;
    sum += h.height[c];
    ++n;
  }
  if (n == 0) return std::nullopt;
  return sum / static_cast<double>(n);
}

size_t digOut(Simulation& sim, const Box& region) {
  if (sim.topology().bondCount() > 0 || !sim.clumps().empty())
    throw DemError("digOut: the bed must be dug before bonds or clumps are made");
  Particles& p = sim.particles();
  std::vector<uint32_t> kept;
  kept.reserve(p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    if (!region.contains(p.position(i))) kept.push_back(static_cast<uint32_t>(i));
  }
  const size_t removed = p.size() - kept.size();
  if (removed == 0) return 0;
  p.permute(kept);
  // A new bed: ids run 0..n-1 again. initialise() computes every force and torque afresh.
  for (size_t k = 0; k < p.size(); ++k) p.id[k] = static_cast<uint32_t>(k);
  sim.initialise();
  return removed;
}

double settle(Simulation& sim, double ke, double max_time) {
  const double t0 = sim.time();
  const long check = std::max(1L, static_cast<long>(0.005 / sim.dt()));
  while (sim.time() - t0 < max_time) {
    sim.run(check);
    if (sim.time() - t0 > 0.02 && EnergyAccount::kineticOf(sim) / sim.particles().size() < ke)
      break;
  }
  return sim.time() - t0;
}

size_t layStraw(Simulation& sim, const StrawSpec& s, int species) {
  if (!(s.mass_per_area > 0) || s.lengths.empty() || !(s.diameter > 0) || !(s.sphere_spacing > 0)) {
    throw DemError("straw: mass per area, lengths, diameter and spacing must be > 0");
  }
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> ux(s.x0, s.x1), uy(s.y0, s.y1), yaw(0, 2 * M_PI);
  double ztop = 0.0;
  for (size_t i = 0; i < sim.particles().size(); ++i)
    ztop = std::max(ztop, sim.particles().z[i] + sim.particles().radius[i]);
  const double target = s.mass_per_area * (s.x1 - s.x0) * (s.y1 - s.y0);
  double mass = 0.0;
  size_t n = 0;
  const double rho = sim.materials().species(species).density;
  // Rejection sampling within a layer: a straw may not touch one already placed; when 60
  // tries fail, the next layer (a diameter higher) opens.
  // A straw fits only when its end spheres can lie inside the region clear of its edges:
  // the span between their centres must be shorter than the diagonal of what is left.
  const double inner_x = s.x1 - s.x0 - s.diameter, inner_y = s.y1 - s.y0 - s.diameter;
  const double diagonal = inner_x > 0 && inner_y > 0 ? std::hypot(inner_x, inner_y) : 0.0;
  for (double len : s.lengths) {
    if (!(len > s.diameter) || !(len - s.diameter < diagonal)) {
      throw DemError("straw.lengths: a " + std::to_string(len) + " m straw of " +
                     std::to_string(s.diameter) + " m diameter does not fit in the " +
                     std::to_string(s.x1 - s.x0) + " x " + std::to_string(s.y1 - s.y0) +
                     " m bin (longer than its diameter, and its span under " +
                     std::to_string(diagonal) + " m)");
    }
  }
  std::vector<Vec3> placed;
  double layer_z = ztop + 0.6 * s.diameter;
  long tries = 0;
  while (mass < target) {
    const double len = s.lengths[n % s.lengths.size()];
    const int k = static_cast<int>(std::round((len - s.diameter) / s.sphere_spacing)) + 1;
    const std::vector<Vec3> chain = strawChain(len, s.diameter, std::max(2, k));
    std::vector<Vec3> c;
    for (int attempt = 0;; ++attempt) {
      if (++tries > 1000000)
        throw DemError("straw: no place found for straw " + std::to_string(n + 1) + " (" +
                       std::to_string(len) +
                       " m) in a million tries: the bin is too small for its lengths");
      if (attempt == 60) {
        layer_z += 1.1 * s.diameter;
        attempt = 0;
      }
      const Eigen::Matrix3d rot = Eigen::AngleAxisd(yaw(rng), Vec3::UnitZ()).toRotationMatrix();
      const Vec3 at(ux(rng), uy(rng), layer_z);
      c = chain;
      for (auto& p : c) p = rot * p + at;
      bool clear = true;
      const double rr = 0.5 * s.diameter;
      for (const auto& p : c) {  // inside the region, clear of the side walls
        if (p.x() < s.x0 + rr || p.x() > s.x1 - rr || p.y() < s.y0 + rr || p.y() > s.y1 - rr)
          clear = false;
      }
      for (const auto& p : c) {
        if (!clear) break;
        for (const auto& q : placed) {
          if ((p - q).squaredNorm() < 1.05 * s.diameter * s.diameter) {
            clear = false;
            break;
          }
        }
        if (!clear) break;
      }
      if (clear) break;
    }
    placed.insert(placed.end(), c.begin(), c.end());
    const size_t id =
        sim.addClump(c, std::vector<double>(c.size(), 0.5 * s.diameter), rho, species);
    mass += sim.clumps()[id].mass;
    ++n;
  }
  return n;
}

Heightmap surfaceHeightmap(const Simulation& sim, double x0, double x1, double y0, double y1,
                           double cell, const std::vector<int>& species, double max_speed,
                           double probe_radius) {
  if (!(cell > 0) || !std::isfinite(cell)) throw DemError("heightmap: the cell must be > 0 m");
  if (!(probe_radius >= 0) || !std::isfinite(probe_radius))
    throw DemError("heightmap: the probe radius must be >= 0 m");
  Heightmap h;
  const double v2max = max_speed * max_speed;
  h.x0 = x0;
  h.y0 = y0;
  h.cell = cell;
  h.nx = std::max(1, static_cast<int>(std::ceil((x1 - x0) / cell)));
  h.ny = std::max(1, static_cast<int>(std::ceil((y1 - y0) / cell)));
  h.height.assign(static_cast<size_t>(h.nx) * h.ny,
                  0.0);  // a probe that meets no sphere stops on the floor
  h.valid.assign(h.height.size(), true);
  const Particles& p = sim.particles();
  const double rp = probe_radius;
  for (size_t i = 0; i < p.size(); ++i) {
    if (std::find(species.begin(), species.end(), p.species[i]) == species.end()) continue;
    if (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i] > v2max) continue;
    // A probe of radius rp coming down along the vertical through (cx, cy) first touches the
    // sphere (centre c, radius r) when its centre is sqrt((r + rp)^2 - d^2) above c, d the
    // horizontal distance; its lowest point is then rp lower.
    const double reach = p.radius[i] + rp;
    const int i0 = std::max(0, static_cast<int>(std::ceil((p.x[i] - reach - x0) / cell - 0.5)));
    const int i1 =
        std::min(h.nx - 1, static_cast<int>(std::floor((p.x[i] + reach - x0) / cell - 0.5)));
    const int j0 = std::max(0, static_cast<int>(std::ceil((p.y[i] - reach - y0) / cell - 0.5)));
    const int j1 =
        std::min(h.ny - 1, static_cast<int>(std::floor((p.y[i] + reach - y0) / cell - 0.5)));
    for (int j = j0; j <= j1; ++j) {
      const double dy = y0 + (j + 0.5) * cell - p.y[i];
      for (int k = i0; k <= i1; ++k) {
        const double dx = x0 + (k + 0.5) * cell - p.x[i];
        const double d2 = dx * dx + dy * dy;
        if (d2 > reach * reach) continue;
        const double top = p.z[i] + std::sqrt(reach * reach - d2) - rp;
        double& z = h.height[static_cast<size_t>(j) * h.nx + k];
        z = std::max(z, top);
      }
    }
  }
  return h;
}

std::pair<size_t, double> strawInBox(const Simulation& sim, const Box& box) {
  std::pair<size_t, double> r{0, 0.0};
  for (const auto& c : sim.clumps()) {
    if (box.contains(c.x)) {
      ++r.first;
      r.second += c.mass;
    }
  }
  return r;
}

void clodSizes(const Simulation& sim, const std::vector<int>& species, std::vector<double>& d,
               std::vector<double>& m) {
  const auto cl = sim.topology().clusters(sim.particles().size());
  const Particles& p = sim.particles();
  std::map<uint32_t, std::pair<double, double>> acc;  // volume, mass
  const auto& lost = sim.lostParticles().flags();
  for (size_t i = 0; i < p.size(); ++i) {
    if (std::find(species.begin(), species.end(), p.species[i]) == species.end()) continue;
    if (i < lost.size() && lost[i]) continue;  // thrown out of the bin
    auto& a = acc[cl[i]];
    a.first += 4.0 / 3.0 * M_PI * std::pow(p.radius[i], 3);
    a.second += p.mass[i];
  }
  d.clear();
  m.clear();
  for (const auto& kv : acc) {
    d.push_back(std::cbrt(6.0 * kv.second.first / M_PI));
    m.push_back(kv.second.second);
  }
}

ClodsInBox clodsInBox(const Simulation& sim, const std::vector<int>& species, const Box& box,
                      double fine_d) {
  const auto cl = sim.topology().clusters(sim.particles().size());
  const Particles& p = sim.particles();
  auto soil = [&](size_t i) {
    return std::find(species.begin(), species.end(), p.species[i]) != species.end();
  };
  std::map<uint32_t, double> volume, inside;
  for (size_t i = 0; i < p.size(); ++i) {
    if (soil(i)) volume[cl[i]] += 4.0 / 3.0 * M_PI * std::pow(p.radius[i], 3);
  }
  ClodsInBox out;
  for (size_t i = 0; i < p.size(); ++i) {
    if (!soil(i) || !box.contains(p.position(i))) continue;
    out.all += p.mass[i];
    inside[cl[i]] += p.mass[i];
    if (std::cbrt(6.0 * volume[cl[i]] / M_PI) < fine_d) out.fine += p.mass[i];
  }
  for (const auto& kv : inside) {
    out.d.push_back(std::cbrt(6.0 * volume[kv.first] / M_PI));
    out.m.push_back(kv.second);
  }
  return out;
}

void writeVtk(const Simulation& sim, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw DemError(path + ": cannot write");
  const Particles& p = sim.particles();
  f << "# vtk DataFile Version 3.0\nagri_machine_stack DEM t = " << sim.time() << " s\nASCII\n"
    << "DATASET POLYDATA\nPOINTS " << p.size() << " double\n";
  for (size_t i = 0; i < p.size(); ++i) f << p.x[i] << " " << p.y[i] << " " << p.z[i] << "\n";
  f << "VERTICES " << p.size() << " " << 2 * p.size() << "\n";
  for (size_t i = 0; i < p.size(); ++i) f << "1 " << i << "\n";
  f << "POINT_DATA " << p.size() << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (size_t i = 0; i < p.size(); ++i) f << p.radius[i] << "\n";
  f << "SCALARS species int 1\nLOOKUP_TABLE default\n";
  for (size_t i = 0; i < p.size(); ++i) f << p.species[i] << "\n";
  f << "SCALARS id int 1\nLOOKUP_TABLE default\n";
  for (size_t i = 0; i < p.size(); ++i) f << (i < p.id.size() ? p.id[i] : i) << "\n";
  f << "VECTORS velocity double\n";
  for (size_t i = 0; i < p.size(); ++i) f << p.vx[i] << " " << p.vy[i] << " " << p.vz[i] << "\n";
}

}  // namespace dem
}  // namespace agri_machine_stack
