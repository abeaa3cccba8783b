// Potyondy-Cundall parallel bond (EDEM "Hertz-Mindlin with bonding"): a cylinder of cement
// of radius R_b between two particles carries normal and shear force and twisting and
// bending moment, built up incrementally from the relative motion with stiffness per area;
// it breaks, for good, when the largest normal or shear stress passes its critical value.
// ROS-free.
//
//   A = pi R_b^2, J = pi R_b^4 / 2, I = J / 2
//   dF_n = -k_n A v_n dt  (n: unit normal, j -> i; a separating pair goes into tension)
//   dF_t = -k_s A v_t dt,   dM_n = -k_s J w_n dt,   dM_t = -k_n I w_t dt
//   sigma = F_tension / A + |M_t| R_b / I,   tau = |F_t| / A + |M_n| R_b / J
#pragma once

#include <cmath>

#include "agri_machine_stack/dem/particles.hpp"
#include "agri_machine_stack/dem/species.hpp"  // BondParameters

namespace agri_machine_stack {
namespace dem {

struct BondState {
  double normal_force = 0.0;  ///< along n; > 0 pushes the particles apart (compression)
  Vec3 shear_force = Vec3::Zero();
  double twist_moment = 0.0;  ///< about n
  Vec3 bend_moment = Vec3::Zero();
  bool broken = false;
  bool broke_in_tension = false;  ///< which criterion broke it
};

struct BondKinematics {
  Vec3 normal;  ///< unit, j -> i
  Vec3 v_rel;   ///< velocity of i's contact point relative to j's
  Vec3 w_rel;   ///< angular velocity of i relative to j
};

class ParallelBond {
 public:
  /// Throws DemError for non-positive stiffnesses, strengths or radius ratio.
  ParallelBond(const BondParameters& p, double ri, double rj);

  /// Advances the bond by dt; returns false (and marks it broken) when it breaks now.
  bool update(BondState& s, const BondKinematics& k, double dt) const;
  /// Largest tensile and shear stress the bond carries in state s (Pa).
  double normalStress(const BondState& s) const;
  double shearStress(const BondState& s) const;
  double area() const { return area_; }
  double radius() const { return rb_; }
  double normalStiffness() const { return p_.normal_stiffness; }  ///< k_n (N/m^3)
  const BondParameters& parameters() const { return p_; }

 private:
  BondParameters p_;
  double rb_, area_;
  // What the update multiplies by (it runs for every bond every step; no division in it):
  // k_n A, k_s A, k_s J, k_n I, 1 / A, R_b / I and R_b / J.
  double kn_area_, ks_area_, ks_polar_, kn_inertia_, inv_area_, rb_over_inertia_, rb_over_polar_;
};

inline bool ParallelBond::update(BondState& s, const BondKinematics& k, double dt) const {
  if (s.broken) return false;
  const Vec3& n = k.normal;
  const double vn = k.v_rel.dot(n);
  const Vec3 vt = k.v_rel - vn * n;
  const double wn = k.w_rel.dot(n);
  const Vec3 wt = k.w_rel - wn * n;
  // Keep the stored shear force and bending moment in the current tangent plane.
  s.shear_force -= s.shear_force.dot(n) * n;
  s.bend_moment -= s.bend_moment.dot(n) * n;
  s.normal_force += -kn_area_ * vn * dt;
  s.shear_force += -ks_area_ * vt * dt;
  s.twist_moment += -ks_polar_ * wn * dt;
  s.bend_moment += -kn_inertia_ * wt * dt;
  // sigma > sigma_c and tau > tau_c without a square root: |M_t| R_b / I > sigma_c + F_n / A
  // and |F_t| / A > tau_c - |M_n| R_b / J, squared where the right side is >= 0.
  const double t_left = p_.critical_normal + s.normal_force * inv_area_;
  const bool tension =
      t_left < 0.0 ||
      s.bend_moment.squaredNorm() * (rb_over_inertia_ * rb_over_inertia_) > t_left * t_left;
  const double s_left = p_.critical_shear - std::abs(s.twist_moment) * rb_over_polar_;
  const bool shear =
      s_left < 0.0 || s.shear_force.squaredNorm() * (inv_area_ * inv_area_) > s_left * s_left;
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
