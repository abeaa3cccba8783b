#include "agri_machine_stack/dem/particles.hpp"

#include <cmath>

namespace agri_machine_stack {
namespace dem {

size_t Particles::add(const Vec3& p, double r, double density, int sp, const Vec3& v) {
  x.push_back(p.x());
  y.push_back(p.y());
  z.push_back(p.z());
  vx.push_back(v.x());
  vy.push_back(v.y());
  vz.push_back(v.z());
  for (auto* a : {&wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz}) a->push_back(0.0);
  const double m = density * 4.0 / 3.0 * M_PI * r * r * r;
  radius.push_back(r);
  mass.push_back(m);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / (0.4 * m * r * r));
  species.push_back(sp);
  return x.size() - 1;
}

}  // namespace dem
}  // namespace agri_machine_stack
