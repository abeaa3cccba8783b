#include "agri_machine_stack/dem/contact_models.hpp"

#include <cmath>

namespace agri_machine_stack {
namespace dem {
namespace {
const double kSqrt56 = std::sqrt(5.0 / 6.0);
}

Vec3 HertzNormal::force(const PairParameters& p, const ContactInput& c, double& sn) {
  const double root = std::sqrt(c.r_eff * c.overlap);
  sn = 2.0 * p.e_star * root;
  const double elastic = 4.0 / 3.0 * p.e_star * root * c.overlap;
  const double vn = c.v_rel.dot(c.normal);
  const double damping = 2.0 * kSqrt56 * p.beta * std::sqrt(sn * c.m_eff) * vn;
  return (elastic + damping) * c.normal;
}

Vec3 MindlinTangential::force(const PairParameters& p, const ContactInput& c, double fn, double dt,
                              Vec3& xi) {
  const Vec3 vt = c.v_rel - c.v_rel.dot(c.normal) * c.normal;
  // Keep the history in the tangent plane (rotate it with the contact, length preserved).
  const double len = xi.norm();
  xi -= xi.dot(c.normal) * c.normal;
  const double len2 = xi.norm();
  if (len2 > 0.0) xi *= len / len2;
  xi += vt * dt;
  const double st = 8.0 * p.g_star * std::sqrt(c.r_eff * c.overlap);
  const Vec3 damping = 2.0 * kSqrt56 * p.beta * std::sqrt(st * c.m_eff) * vt;
  Vec3 ft = -st * xi + damping;
  const double cap = p.friction * std::abs(fn);
  const double mag = ft.norm();
  if (mag > cap) {
    ft *= cap / mag;
    xi = -(ft - damping) / st;  // the spring holds what the cap allows (LIGGGHTS)
  }
  return ft;
}

Vec3 ConstantTorqueRolling::torque(const PairParameters& p, double fn, double r, const Vec3& w) {
  const double wn = w.norm();
  if (p.rolling_friction <= 0.0 || wn < 1e-12) return Vec3::Zero();
  return -p.rolling_friction * std::abs(fn) * r * w / wn;
}

ContactForce hertzMindlin(const PairParameters& p, const ContactInput& c, double dt, Vec3& xi) {
  ContactForce out;
  double sn = 0.0;
  const Vec3 fn = HertzNormal::force(p, c, sn);
  out.normal_magnitude = fn.dot(c.normal);
  out.tangential = MindlinTangential::force(p, c, out.normal_magnitude, dt, xi);
  out.force = fn + out.tangential;
  return out;
}

double hertzEnergy(const PairParameters& p, double r_eff, double d) {
  return 8.0 / 15.0 * p.e_star * std::sqrt(r_eff) * std::pow(d, 2.5);
}

}  // namespace dem
}  // namespace agri_machine_stack
