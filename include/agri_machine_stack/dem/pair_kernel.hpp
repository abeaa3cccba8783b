// The particle-pair contact as the pair loop runs it (LIGGGHTS pair_gran_hertz_history's
// compute()): the particle arrays as plain pointers that alias nothing else, so the compiler
// keeps them, dt and the range in registers while the loop writes forces; the pair's
// parameters from the species table; the Hertz-Mindlin parts of contact_models.hpp. ROS-free.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "agri_machine_stack/dem/contact_models.hpp"
#include "agri_machine_stack/dem/pair_batch.hpp"
#include "agri_machine_stack/dem/particles.hpp"
#include "agri_machine_stack/dem/species.hpp"

namespace agri_machine_stack {
namespace dem {

/// What the pair loop reads of particle i, packed (one load brings all of it, where the
/// particle arrays would need a cache line each): position and radius ...
struct alignas(32) PairPosition {
  double x, y, z, r;
};
/// ... and velocity, spin and mass, one cache line.
struct alignas(64) PairMotion {
  double vx, vy, vz, wx, wy, wz, mass, unused;
};

/// ... and what it sums on particle i: force and torque, one cache line.
struct alignas(64) PairLoad {
  double fx, fy, fz, tx, ty, tz, unused0, unused1;
};

/// Fills the packed copies from the particle arrays (before the forces of a step).
void packPairData(const Particles& p, std::vector<PairPosition>& pos,
                  std::vector<PairMotion>& motion);

/// Lane l of bt gets a contact's parameters (pair or wall).
AMS_DEM_INLINE void setLaneParameters(PairBatch& bt, int l, const PairParameters& pp) {
  bt.e_star[l] = pp.e_star;
  bt.g_star[l] = pp.g_star;
  bt.beta[l] = pp.beta;
  bt.sqrt_st_over_sn[l] = pp.sqrt_st_over_sn;
  bt.friction[l] = pp.friction;
  bt.rolling[l] = pp.rolling_friction;
}

struct PairKernel {
  const PairPosition* __restrict pos;
  const PairMotion* __restrict motion;
  const int32_t* __restrict species;
  const int32_t* __restrict clump_of;  ///< per particle: clump or -1
  const PairParameters* table;         ///< [species a * n_species + species b]
  size_t n_species;
  Vec3* __restrict shear;    ///< per pair: tangential history
  uint8_t* __restrict held;  ///< per pair: 1 while the history may be non-zero
  double dt;
  double range;  ///< how far beyond touching any pair still interacts (the JKR gap)

  /// Pair k = (i, j) at squared distance d2 (> 0, within r_i + r_j + range): the force on i
  /// (f; -f on j) and the torques on i and j. False when the pair is apart after all (beyond
  /// the JKR reach of its species, or both are members of one clump): its history then goes.
  AMS_DEM_INLINE bool contact(size_t k, uint32_t i, uint32_t j, double d2, Vec3& f, Vec3& ti,
                              Vec3& tj) const {
    const PairParameters& pp = params(i, j);
    if (!touches(k, i, j, d2, pp)) return false;
    return compute(k, i, j, d2, pp, f, ti, tj);
  }

  const PairParameters& params(uint32_t i, uint32_t j) const {
    return table[static_cast<size_t>(species[i]) * n_species + species[j]];
  }

  /// Whether pair k = (i, j) at squared distance d2 touches (within the JKR reach of its
  /// species, and not two members of one clump). Its history is kept (held) when it does,
  /// and goes when it does not.
  AMS_DEM_INLINE bool touches(size_t k, uint32_t i, uint32_t j, double d2,
                              const PairParameters& pp) const {
    const double ri = pos[i].r, rj = pos[j].r;
    double reach = ri + rj;
    if (pp.surface_energy > 0.0) reach -= JkrNormal::cutoffOverlap(pp, ri * rj / (ri + rj));
    if (d2 >= reach * reach || (clump_of[i] >= 0 && clump_of[i] == clump_of[j])) {
      forget(k);
      return false;
    }
    held[k] = 1;
    return true;
  }

  /// Lane l of a PairBatch gets touching pair k's contact, as compute() would see it (plain
  /// Hertz pairs only: pp.surface_energy == 0).
  AMS_DEM_INLINE void gather(PairBatch& bt, int l, size_t k, uint32_t i, uint32_t j, double d2,
                             const PairParameters& pp) const {
    const PairPosition& a = pos[i];
    const PairPosition& b = pos[j];
    const PairMotion& mi = motion[i];
    const PairMotion& mj = motion[j];
    const double ri = a.r, rj = b.r;
    const double dist = std::sqrt(d2);
    const Vec3 n = Vec3(a.x - b.x, a.y - b.y, a.z - b.z) * (1.0 / dist);
    const Vec3 wi(mi.wx, mi.wy, mi.wz), wj(mj.wx, mj.wy, mj.wz);
    const Vec3 v = Vec3(mi.vx - mj.vx, mi.vy - mj.vy, mi.vz - mj.vz) - (ri * wi + rj * wj).cross(n);
    bt.nx[l] = n.x();
    bt.ny[l] = n.y();
    bt.nz[l] = n.z();
    bt.overlap[l] = ri + rj - dist;
    bt.r_eff[l] = ri * rj / (ri + rj);
    bt.m_eff[l] = mi.mass * mj.mass / (mi.mass + mj.mass);
    bt.vx[l] = v.x();
    bt.vy[l] = v.y();
    bt.vz[l] = v.z();
    bt.ri[l] = ri;
    bt.rj[l] = rj;
    bt.wix[l] = wi.x();
    bt.wiy[l] = wi.y();
    bt.wiz[l] = wi.z();
    bt.wjx[l] = wj.x();
    bt.wjy[l] = wj.y();
    bt.wjz[l] = wj.z();
    setLaneParameters(bt, l, pp);
    const Vec3& xi = shear[k];
    bt.xix[l] = xi.x();
    bt.xiy[l] = xi.y();
    bt.xiz[l] = xi.z();
    bt.wall[l] = 0.0;
  }

  /// The contact of touching pair k (touches() said so), one pair at a time.
  AMS_DEM_INLINE bool compute(size_t k, uint32_t i, uint32_t j, double d2, const PairParameters& pp,
                              Vec3& f, Vec3& ti, Vec3& tj) const {
    const PairPosition& a = pos[i];
    const PairPosition& b = pos[j];
    const double ri = a.r, rj = b.r;
    const PairMotion& mi = motion[i];
    const PairMotion& mj = motion[j];
    const double dist = std::sqrt(d2);
    ContactInput c;
    c.normal = Vec3(a.x - b.x, a.y - b.y, a.z - b.z) * (1.0 / dist);
    c.overlap = ri + rj - dist;
    c.r_eff = ri * rj / (ri + rj);
    c.m_eff = mi.mass * mj.mass / (mi.mass + mj.mass);
    const Vec3 wi(mi.wx, mi.wy, mi.wz), wj(mj.wx, mj.wy, mj.wz);
    // v_i - v_j + w_i x (-r_i n) - w_j x (r_j n) = v_i - v_j - (r_i w_i + r_j w_j) x n
    c.v_rel =
        Vec3(mi.vx - mj.vx, mi.vy - mj.vy, mi.vz - mj.vz) - (ri * wi + rj * wj).cross(c.normal);
    const ContactForce cf = hertzMindlin(pp, c, dt, shear[k]);
    f = cf.force;
    // (-r_i n) x F_t and (r_j n) x (-F_t): both -r (n x F_t).
    const Vec3 nxt = c.normal.cross(cf.tangential);
    ti = -ri * nxt;
    tj = -rj * nxt;
    if (pp.rolling_friction > 0.0) {
      ti += ConstantTorqueRolling::torque(pp, cf.normal_load, ri, wi);
      tj += ConstantTorqueRolling::torque(pp, cf.normal_load, rj, wj);
    }
    return true;
  }

  /// Pair (i, j) may touch (its squared distance d2 is > 0 and within r_i + r_j + range).
  /// Without a branch: about half the listed pairs are in reach, in no order a predictor
  /// could learn.
  AMS_DEM_INLINE bool inReach(uint32_t i, uint32_t j, double& d2) const {
    const PairPosition& a = pos[i];
    const PairPosition& b = pos[j];
    const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
    d2 = dx * dx + dy * dy + dz * dz;
    const double reach = a.r + b.r + range;
    return (d2 < reach * reach) & (d2 > 0.0);
  }

  /// The squared distance of pair (i, j) when it may touch, else 0.
  AMS_DEM_INLINE double reachable(uint32_t i, uint32_t j) const {
    double d2;
    return inReach(i, j, d2) ? d2 : 0.0;
  }

  /// Pair k is apart: its history goes (one byte read while it stays apart).
  AMS_DEM_INLINE void forget(size_t k) const {
    if (held[k]) {
      shear[k].setZero();
      held[k] = 0;
    }
  }

  /// Both steps for one pair: false when apart.
  bool operator()(size_t k, uint32_t i, uint32_t j, Vec3& f, Vec3& ti, Vec3& tj) const {
    const double d2 = reachable(i, j);
    if (!(d2 > 0.0)) {
      forget(k);
      return false;
    }
    return contact(k, i, j, d2, f, ti, tj);
  }
};

}  // namespace dem
}  // namespace agri_machine_stack
