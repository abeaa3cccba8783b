// Hertz-Mindlin contacts of the pair loop in lanes: up to kLanes particle-pair contacts are
// gathered into arrays (one per quantity), computed together so that the compiler can use
// the CPU's vector units (AVX2 where the CPU has it, picked at load time), and their loads
// are then added to the particles in pair order. Each lane does exactly the operations of
// PairKernel::contact, in the same order (no fused multiply-add), so the results are the
// same bits as the one-pair-at-a-time path, on any CPU. Plain Hertz only: a pair with JKR
// cohesion takes the one-pair path. A lane may also hold a particle's contact with a plane
// wall (wall_kernel.hpp), with the same bits as the one-contact path there. ROS-free.
#pragma once

#include <cstddef>

namespace agri_machine_stack {
namespace dem {

struct PairBatch {
  static constexpr int kLanes = 8;
  // In, per lane: the unit normal (j -> i), overlap, R*, m*, the contact point's velocity
  // relative to j's (v_rel), the radii, the spins, the pair's parameters and the tangential
  // history (updated in place).
  alignas(64) double nx[kLanes], ny[kLanes], nz[kLanes];
  alignas(64) double overlap[kLanes], r_eff[kLanes], m_eff[kLanes];
  alignas(64) double vx[kLanes], vy[kLanes], vz[kLanes];
  alignas(64) double ri[kLanes], rj[kLanes];
  alignas(64) double wix[kLanes], wiy[kLanes], wiz[kLanes];
  alignas(64) double wjx[kLanes], wjy[kLanes], wjz[kLanes];
  alignas(64) double e_star[kLanes], g_star[kLanes], beta[kLanes], sqrt_st_over_sn[kLanes];
  alignas(64) double friction[kLanes], rolling[kLanes];
  alignas(64) double xix[kLanes], xiy[kLanes], xiz[kLanes];
  // 1 where the lane is a particle on a wall (j is the wall: r_j and w_j are 0, and the torque
  // on i is computed as wallContact computes it), 0 for a particle pair.
  alignas(64) double wall[kLanes];
  // Out: the force on i (-f on j) and the torques on i and j.
  alignas(64) double fx[kLanes], fy[kLanes], fz[kLanes];
  alignas(64) double tix[kLanes], tiy[kLanes], tiz[kLanes];
  alignas(64) double tjx[kLanes], tjy[kLanes], tjz[kLanes];
};

/// Computes lanes [0, n) of b (n <= kLanes) for a step of dt.
void computePairBatch(PairBatch& b, int n, double dt);

}  // namespace dem
}  // namespace agri_machine_stack
