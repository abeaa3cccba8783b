#include "agri_machine_stack/dem/energy.hpp"

#include <vector>

#include "agri_machine_stack/dem/contact_models.hpp"

namespace agri_machine_stack {
namespace dem {

double EnergyAccount::kineticOf(const Simulation& sim) {
  const Particles& p = sim.particles();
  double e = 0.0;
  for (const Clump& c : sim.clumps()) e += 0.5 * c.mass * c.v.squaredNorm() + c.rotationalEnergy();
  for (size_t i = 0; i < p.size(); ++i) {
    if (sim.topology().clumpOf(i) >= 0) continue;  // its body counts, not the sphere
    e += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
    e += 0.5 / p.inv_inertia[i] * (p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]);
  }
  return e;
}

EnergyAccount EnergyAccount::of(const Simulation& sim) {
  const Particles& p = sim.particles();
  const MaterialTable& mat = sim.materials();
  const Vec3& g = sim.options().gravity;
  EnergyAccount a;
  a.kinetic = kineticOf(sim);
  for (const Clump& c : sim.clumps()) a.gravitational -= c.mass * g.dot(c.x);
  for (size_t i = 0; i < p.size(); ++i) {
    if (sim.topology().clumpOf(i) < 0) a.gravitational -= p.mass[i] * g.dot(p.position(i));
  }
  for (const auto& pr : sim.neighbors().pairs()) {
    const uint32_t i = pr.first, j = pr.second;
    const double ov = p.radius[i] + p.radius[j] - (p.position(i) - p.position(j)).norm();
    if (ov > 0) {
      const double re = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
      a.elastic += hertzEnergy(mat.pair(p.species[i], p.species[j]), re, ov);
    }
  }
  for (size_t i = 0; i < p.size(); ++i) {
    for (const PlaneWall& w : sim.walls()) {
      const double ov = p.radius[i] - (p.position(i) - w.point).dot(w.normal);
      if (ov > 0) a.elastic += hertzEnergy(mat.pair(p.species[i], w.species), p.radius[i], ov);
    }
  }
  return a;
}

}  // namespace dem
}  // namespace agri_machine_stack
