#include "agri_machine_stack/dem/contact_models.hpp"

#include <algorithm>
#include <cmath>

namespace agri_machine_stack {
namespace dem {

double JkrNormal::overlapAt(const PairParameters& p, double r, double a) {
  return a * a / r - std::sqrt(4.0 * M_PI * p.surface_energy * a / p.e_star);
}

double JkrNormal::elasticForce(const PairParameters& p, double r, double a) {
  return 4.0 * p.e_star * a * a * a / (3.0 * r) -
         4.0 * std::sqrt(M_PI * p.surface_energy * p.e_star) * a * std::sqrt(a);
}

double JkrNormal::cutoffOverlap(const PairParameters& p, double r) {
  const double x = M_PI * p.surface_energy / p.e_star;
  return -0.75 * std::cbrt(4.0 * x * x * r);
}

double JkrNormal::contactRadius(const PairParameters& p, double r, double d) {
  // With s = sqrt(a): g(s) = s^4 / R - c s - d, c = sqrt(4 pi gamma / E*). g is convex for
  // s > 0; Newton from a point right of the largest root falls onto it monotonically.
  const double c = std::sqrt(4.0 * M_PI * p.surface_energy / p.e_star);
  double s = std::max(std::cbrt(2.0 * c * r), std::sqrt(std::sqrt(2.0 * r * std::abs(d))));
  for (int it = 0; it < 60; ++it) {
    const double g = s * s * s * s / r - c * s - d;
    const double dg = 4.0 * s * s * s / r - c;
    if (dg <= 0.0) break;
    const double step = g / dg;
    s -= step;
    if (std::abs(step) <= 1e-15 * s) break;
  }
  return s * s;
}

Vec3 JkrNormal::force(const PairParameters& p, const ContactInput& c, double a, double& sn) {
  sn = 2.0 * p.e_star * a;
  const double elastic = elasticForce(p, c.r_eff, a);
  const double vn = c.v_rel.dot(c.normal);
  const double damping = 2.0 * detail::kSqrt56 * p.beta * std::sqrt(sn * c.m_eff) * vn;
  return (elastic + damping) * c.normal;
}

double hertzEnergy(const PairParameters& p, double r_eff, double d) {
  return 8.0 / 15.0 * p.e_star * std::sqrt(r_eff) * std::pow(d, 2.5);
}

}  // namespace dem
}  // namespace agri_machine_stack
