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
  const double polar = 0.5 * M_PI * std::pow(rb_, 4), inertia = 0.5 * polar;
  kn_area_ = p.normal_stiffness * area_;
  ks_area_ = p.shear_stiffness * area_;
  ks_polar_ = p.shear_stiffness * polar;
  kn_inertia_ = p.normal_stiffness * inertia;
  inv_area_ = 1.0 / area_;
  rb_over_inertia_ = rb_ / inertia;
  rb_over_polar_ = rb_ / polar;
}

double ParallelBond::normalStress(const BondState& s) const {
  return -s.normal_force * inv_area_ + s.bend_moment.norm() * rb_over_inertia_;
}

double ParallelBond::shearStress(const BondState& s) const {
  return s.shear_force.norm() * inv_area_ + std::abs(s.twist_moment) * rb_over_polar_;
}

}  // namespace dem
}  // namespace agri_machine_stack
