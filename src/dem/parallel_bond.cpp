#include "agri_machine_stack/dem/parallel_bond.hpp"

#include <algorithm>
#include <cmath>

#include "agri_machine_stack/dem/species.hpp"

namespace agri_machine_stack {
namespace dem {

ParallelBond::ParallelBond(const BondParameters& p, double ri, double rj) : p_(p) {
  if (!(p.normal_stiffness > 0) || !(p.shear_stiffness > 0) || !(p.critical_normal > 0) ||
      !(p.critical_shear > 0) || !(p.radius_ratio > 0)) {
    throw DemError("bond parameters must all be > 0");
  }
  rb_ = p.radius_ratio * std::min(ri, rj);
  area_ = M_PI * rb_ * rb_;
  polar_ = 0.5 * M_PI * std::pow(rb_, 4);
  inertia_ = 0.5 * polar_;
}

double ParallelBond::normalStress(const BondState& s) const {
  return -s.normal_force / area_ + s.bend_moment.norm() * rb_ / inertia_;
}

double ParallelBond::shearStress(const BondState& s) const {
  return s.shear_force.norm() / area_ + std::abs(s.twist_moment) * rb_ / polar_;
}

bool ParallelBond::update(BondState& s, const BondKinematics& k, double dt) const {
  if (s.broken) return false;
  const Vec3& n = k.normal;
  const double vn = k.v_rel.dot(n);
  const Vec3 vt = k.v_rel - vn * n;
  const double wn = k.w_rel.dot(n);
  const Vec3 wt = k.w_rel - wn * n;
  // Keep the stored shear force and bending moment in the current tangent plane.
  s.shear_force -= s.shear_force.dot(n) * n;
  s.bend_moment -= s.bend_moment.dot(n) * n;
  s.normal_force += -p_.normal_stiffness * area_ * vn * dt;
  s.shear_force += -p_.shear_stiffness * area_ * vt * dt;
  s.twist_moment += -p_.shear_stiffness * polar_ * wn * dt;
  s.bend_moment += -p_.normal_stiffness * inertia_ * wt * dt;
  const bool tension = normalStress(s) > p_.critical_normal;
  const bool shear = shearStress(s) > p_.critical_shear;
  if (tension || shear) {
    s.broken = true;
    s.broke_in_tension = tension;
    s.normal_force = 0.0;
    s.shear_force.setZero();
    s.twist_moment = 0.0;
    s.bend_moment.setZero();
    return false;
  }
  return true;
}

}  // namespace dem
}  // namespace agri_machine_stack
