// Composable contact parts (LIGGGHTS pair styles, EDEM physics): a normal part (Hertz with
// restitution damping, or JKR cohesion), Mindlin no-slip tangential spring with history and
// a Coulomb cap, and EDEM's constant directional torque rolling friction ("type A").
// ROS-free.
//
// Hertz:    F_n = 4/3 E* sqrt(R* d) d,  S_n = 2 E* sqrt(R* d)
// JKR (EDEM "Hertz-Mindlin with JKR cohesion", gamma = surface energy, J/m^2):
//           F_n = 4 E* a^3 / (3 R*) - 4 sqrt(pi gamma E*) a^(3/2),
//           d   = a^2 / R* - sqrt(4 pi gamma a / E*),
//           the same curve on loading and unloading, attracting down to the gap
//           d_c = -3/4 (4 pi^2 gamma^2 R* / E*^2)^(1/3) (the end of the stable branch);
//           largest pull F = -3 pi gamma R*; at rest the overlap is d_0 with a_0^3 = 9 pi gamma
//           R*^2 / E*. S_n = 2 E* a. Friction and rolling use the repulsive part
//           4 E* a^3 / (3 R*) as the normal load. gamma = 0 is Hertz exactly.
// Mindlin:  S_t = 8 G* a, F_t = -S_t xi, |F_t| <= mu N (N = |F_n| for Hertz)
// Damping:  F_d = 2 sqrt(5/6) beta sqrt(S m*) v_rel (beta = ln e / sqrt(ln^2 e + pi^2) < 0)
// Rolling:  M_r = -mu_r N R_i w_i / |w_i| on each particle (own radius and spin)
#pragma once

#include <cmath>

#include "agri_machine_stack/dem/particles.hpp"
#include "agri_machine_stack/dem/species.hpp"

// The pair loop's parts are inlined into it even where the compiler would judge them too big.
#if defined(__GNUC__)
#define AMS_DEM_INLINE inline __attribute__((always_inline))
#else
#define AMS_DEM_INLINE inline
#endif

namespace agri_machine_stack {
namespace dem {

/// Geometry and kinematics of one contact, from particle i's side.
struct ContactInput {
  Vec3 normal;     ///< unit, from j (or the wall) towards i
  double overlap;  ///< > 0 (JKR: > the cut-off gap d_c, which is < 0)
  double r_eff;    ///< R*
  double m_eff;    ///< m*
  Vec3 v_rel;      ///< velocity of i's contact point relative to j's
};

struct ContactForce {
  Vec3 force = Vec3::Zero();  ///< on i (normal + tangential); -force on j
  Vec3 tangential = Vec3::Zero();
  double normal_magnitude = 0.0;  ///< F_n . normal, elastic + damping (< 0 when JKR pulls)
  double normal_load = 0.0;       ///< N, the load friction and rolling resistance see (>= 0)
};

struct HertzNormal {
  /// a = sqrt(R* d), the contact radius; returns the force and sets the stiffness S_n.
  static Vec3 force(const PairParameters& p, const ContactInput& c, double a, double& stiffness);
};

struct JkrNormal {
  /// Contact radius a on the stable branch for overlap d (> d_c), by Newton on a^(1/2).
  static double contactRadius(const PairParameters& p, double r_eff, double overlap);
  /// Elastic JKR force at contact radius a (positive pushes apart).
  static double elasticForce(const PairParameters& p, double r_eff, double a);
  /// Overlap at contact radius a.
  static double overlapAt(const PairParameters& p, double r_eff, double a);
  /// The cut-off overlap d_c (< 0): beyond this gap the pair does not interact.
  static double cutoffOverlap(const PairParameters& p, double r_eff);
  static Vec3 force(const PairParameters& p, const ContactInput& c, double a, double& stiffness);
};

struct MindlinTangential {
  /// Updates the history `xi` (tangential displacement, rotated into the current tangent
  /// plane) by v_t dt and returns the capped tangential force. sqrt_sn_m = sqrt(S_n m*).
  static Vec3 force(const PairParameters& p, const ContactInput& c, double a, double sqrt_sn_m,
                    double normal_load, double dt, Vec3& xi);
};

struct ConstantTorqueRolling {
  /// Rolling resistance torque on a particle of radius r spinning at w.
  static Vec3 torque(const PairParameters& p, double normal_load, double r, const Vec3& w);
};

/// Hertz-Mindlin (no slip), or Hertz-Mindlin with JKR where the pair has a surface energy:
/// normal then tangential.
ContactForce hertzMindlin(const PairParameters& p, const ContactInput& c, double dt, Vec3& xi);

/// Elastic energy stored in a Hertz contact: 8/15 E* sqrt(R*) d^(5/2).
double hertzEnergy(const PairParameters& p, double r_eff, double overlap);

// The hot parts are defined here, inline, so the pair loop can inline them.
namespace detail {
constexpr double kSqrt56 = 0.91287092917527685576;  // sqrt(5/6)
}

AMS_DEM_INLINE Vec3 HertzNormal::force(const PairParameters& p, const ContactInput& c, double a,
                                       double& sn) {
  sn = 2.0 * p.e_star * a;
  const double elastic = 4.0 / 3.0 * p.e_star * a * c.overlap;
  const double vn = c.v_rel.dot(c.normal);
  const double damping = 2.0 * detail::kSqrt56 * p.beta * std::sqrt(sn * c.m_eff) * vn;
  return (elastic + damping) * c.normal;
}

AMS_DEM_INLINE Vec3 MindlinTangential::force(const PairParameters& p, const ContactInput& c,
                                             double a, double sqrt_sn_m, double load, double dt,
                                             Vec3& xi) {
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
  const Vec3 damping = 2.0 * detail::kSqrt56 * p.beta * p.sqrt_st_over_sn * sqrt_sn_m * vt;
  Vec3 ft = -st * xi + damping;
  const double cap = p.friction * load;
  const double mag2 = ft.squaredNorm();
  if (mag2 > cap * cap) {
    ft *= cap / std::sqrt(mag2);
    xi = (damping - ft) * (1.0 / st);  // the spring holds what the cap allows (LIGGGHTS)
  }
  return ft;
}

inline Vec3 ConstantTorqueRolling::torque(const PairParameters& p, double load, double r,
                                          const Vec3& w) {
  if (p.rolling_friction <= 0.0) return Vec3::Zero();
  const double wn = w.norm();
  if (wn < 1e-12) return Vec3::Zero();
  return -p.rolling_friction * load * r * w / wn;
}

AMS_DEM_INLINE ContactForce hertzMindlin(const PairParameters& p, const ContactInput& c, double dt,
                                         Vec3& xi) {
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
  out.tangential =
      MindlinTangential::force(p, c, a, std::sqrt(sn * c.m_eff), out.normal_load, dt, xi);
  out.force = fn + out.tangential;
  return out;
}

}  // namespace dem
}  // namespace agri_machine_stack
