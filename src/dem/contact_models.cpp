#include "agri_machine_stack/dem/contact_models.hpp"

#include <cmath>

namespace agri_machine_stack {
namespace dem {
namespace {
const double kSqrt56 = std::sqrt(5.0 / 6.0);
}

Vec3 HertzNormal::force(const PairParameters& p, const ContactInput& c, double a, double& sn) {
  sn = 2.0 * p.e_star * a;
  const double elastic = 4.0 / 3.0 * p.e_star * a * c.overlap;
  const double vn = c.v_rel.dot(c.normal);
  const double damping = 2.0 * kSqrt56 * p.beta * std::sqrt(sn * c.m_eff) * vn;
  return (elastic + damping) * c.normal;
}

double JkrNormal::overlapAt(const PairParameters& p, double r, double a) {
  return a * a / r - std::sqrt(4.0 * M_PI * p.surface_energy * a / p.e_star);
}

double JkrNormal::elasticForce(const PairParameters& p, double r, double a) {
  return 4.0 * p.e_star * a * a * a / (3.0 * r) - 4.0 * std::sqrt(M_PI * p.surface_energy * p.e_star) * a * std::sqrt(a);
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
  const double damping = 2.0 * kSqrt56 * p.beta * std::sqrt(sn * c.m_eff) * vn;
  return (elastic + damping) * c.normal;
}

Vec3 MindlinTangential::force(const PairParameters& p, const ContactInput& c, double a, double sqrt_sn_m,
                              double load, double dt, Vec3& xi) {
  const Vec3 vt = c.v_rel - c.v_rel.dot(c.normal) * c.normal;
  // Keep the history in the tangent plane (rotate it with the contact, length preserved).
  const double len2_before = xi.squaredNorm();
  if (len2_before > 0.0) {
    xi -= xi.dot(c.normal) * c.normal;
    const double len2 = xi.squaredNorm();
    if (len2 > 0.0) xi *= std::sqrt(len2_before / len2);
  }
  xi += vt * dt;
  const double st = 8.0 * p.g_star * a;
  // sqrt(S_t m*) = sqrt(S_t / S_n) sqrt(S_n m*): one square root fewer per contact.
  const Vec3 damping = 2.0 * kSqrt56 * p.beta * p.sqrt_st_over_sn * sqrt_sn_m * vt;
  Vec3 ft = -st * xi + damping;
  const double cap = p.friction * load;
  const double mag2 = ft.squaredNorm();
  if (mag2 > cap * cap) {
    ft *= cap / std::sqrt(mag2);
    xi = -(ft - damping) / st;  // the spring holds what the cap allows (LIGGGHTS)
  }
  return ft;
}

Vec3 ConstantTorqueRolling::torque(const PairParameters& p, double load, double r, const Vec3& w) {
  if (p.rolling_friction <= 0.0) return Vec3::Zero();
  const double wn = w.norm();
  if (wn < 1e-12) return Vec3::Zero();
  return -p.rolling_friction * load * r * w / wn;
}

ContactForce hertzMindlin(const PairParameters& p, const ContactInput& c, double dt, Vec3& xi) {
  ContactForce out;
  double sn = 0.0;
  Vec3 fn;
  double a;
  if (p.surface_energy > 0.0) {
    a = JkrNormal::contactRadius(p, c.r_eff, c.overlap);
    fn = JkrNormal::force(p, c, a, sn);
    out.normal_load = 4.0 * p.e_star * a * a * a / (3.0 * c.r_eff);
    out.normal_magnitude = fn.dot(c.normal);
  } else {
    a = std::sqrt(c.r_eff * c.overlap);
    fn = HertzNormal::force(p, c, a, sn);
    out.normal_magnitude = fn.dot(c.normal);
    out.normal_load = std::abs(out.normal_magnitude);
  }
  out.tangential = MindlinTangential::force(p, c, a, std::sqrt(sn * c.m_eff), out.normal_load, dt, xi);
  out.force = fn + out.tangential;
  return out;
}

double hertzEnergy(const PairParameters& p, double r_eff, double d) {
  return 8.0 / 15.0 * p.e_star * std::sqrt(r_eff) * std::pow(d, 2.5);
}

}  // namespace dem
}  // namespace agri_machine_stack
