// Composable contact parts (LIGGGHTS pair styles, EDEM physics): Hertz normal force with
// restitution damping, Mindlin no-slip tangential spring with history and a Coulomb cap,
// and EDEM's constant directional torque rolling friction ("type A"). ROS-free.
//
// Hertz:    F_n = 4/3 E* sqrt(R* d) d,  S_n = 2 E* sqrt(R* d)
// Mindlin:  S_t = 8 G* sqrt(R* d), F_t = -S_t xi, |F_t| <= mu |F_n|
// Damping:  F_d = 2 sqrt(5/6) beta sqrt(S m*) v_rel (beta = ln e / sqrt(ln^2 e + pi^2) < 0)
// Rolling:  M_r = -mu_r |F_n| R_i w_i / |w_i| on each particle (own radius and spin)
#pragma once

#include "agri_machine_stack/dem/particles.hpp"
#include "agri_machine_stack/dem/species.hpp"

namespace agri_machine_stack {
namespace dem {

/// Geometry and kinematics of one contact, from particle i's side.
struct ContactInput {
  Vec3 normal;         ///< unit, from j (or the wall) towards i
  double overlap;      ///< > 0
  double r_eff;        ///< R*
  double m_eff;        ///< m*
  Vec3 v_rel;          ///< velocity of i's contact point relative to j's
};

struct ContactForce {
  Vec3 force = Vec3::Zero();     ///< on i (normal + tangential); -force on j
  Vec3 tangential = Vec3::Zero();
  double normal_magnitude = 0.0; ///< |F_n| elastic + damping
};

struct HertzNormal {
  static Vec3 force(const PairParameters& p, const ContactInput& c, double& stiffness);
};

struct MindlinTangential {
  /// Updates the history `xi` (tangential displacement, rotated into the current tangent
  /// plane) by v_t dt and returns the capped tangential force.
  static Vec3 force(const PairParameters& p, const ContactInput& c, double normal_force, double dt,
                    Vec3& xi);
};

struct ConstantTorqueRolling {
  /// Rolling resistance torque on a particle of radius r spinning at w.
  static Vec3 torque(const PairParameters& p, double normal_force, double r, const Vec3& w);
};

/// Hertz-Mindlin (no slip) composed: normal, tangential.
ContactForce hertzMindlin(const PairParameters& p, const ContactInput& c, double dt, Vec3& xi);

/// Elastic energy stored in a Hertz contact: 8/15 E* sqrt(R*) d^(5/2).
double hertzEnergy(const PairParameters& p, double r_eff, double overlap);

}  // namespace dem
}  // namespace agri_machine_stack
