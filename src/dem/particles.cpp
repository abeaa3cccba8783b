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
  id.push_back(static_cast<uint32_t>(x.size() - 1));
  return x.size() - 1;
}

namespace {
template <class T>
void gather(std::vector<T>& a, const std::vector<uint32_t>& order) {
  std::vector<T> b(order.size());
  for (size_t k = 0; k < order.size(); ++k) b[k] = a[order[k]];
  a.swap(b);
}
}  // namespace

void Particles::permute(const std::vector<uint32_t>& order) {
  const size_t n = x.size();
  if (id.size() != n) {  // arrays filled by hand, without add(): number them as they stand
    id.resize(n);
    for (size_t k = 0; k < n; ++k) id[k] = static_cast<uint32_t>(k);
  }
  for (auto* a : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &radius,
                  &mass, &inv_mass, &inv_inertia}) {
    gather(*a, order);
  }
  gather(species, order);
  gather(id, order);
}

}  // namespace dem
}  // namespace agri_machine_stack
