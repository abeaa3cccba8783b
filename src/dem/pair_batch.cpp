// The lanes of PairBatch: Hertz normal force with restitution damping, Mindlin tangential
// spring with its history kept in the tangent plane and the Coulomb cap, and constant-torque
// rolling friction, written out per component in the order PairKernel::contact (through
// contact_models.hpp and Eigen's 3-vectors) evaluates them, so that each lane gives the same
// bits. Branches are selects, so the lanes run in the vector units. ROS-free.
#include "agri_machine_stack/dem/pair_batch.hpp"

#include <cmath>

namespace agri_machine_stack {
namespace dem {

namespace {
constexpr double kSqrt56 = 0.91287092917527685576;  // sqrt(5/6), as contact_models.hpp

/// ConstantTorqueRolling::torque added to t where `roll` (the pair has rolling friction):
/// q w / |w| with q = -mu_r N r, or zero (still added, as the one-pair path adds it) for a
/// spin under 1e-12 rad/s. Without rolling friction nothing is added, except on a wall
/// (`wall`), whose one-contact path adds a zero torque. Selects, not branches, so the lane
/// loop stays vectorised.
inline void addRolling(bool roll, bool wall, double w0, double w1, double w2, double q, double& t0,
                       double& t1, double& t2) {
  const double wn = std::sqrt((w0 * w0 + w1 * w1) + w2 * w2);
  const bool still = wn < 1e-12;
  const double a0 = t0 + (still ? 0.0 : q * w0 / wn), a1 = t1 + (still ? 0.0 : q * w1 / wn),
               a2 = t2 + (still ? 0.0 : q * w2 / wn);
  t0 = roll ? a0 : (wall ? t0 + 0.0 : t0);
  t1 = roll ? a1 : (wall ? t1 + 0.0 : t1);
  t2 = roll ? a2 : (wall ? t2 + 0.0 : t2);
}
}  // namespace

// Two builds of the same loop, picked once when the library loads: with AVX2 (4 lanes per
// instruction) where the CPU has it, else the baseline (2 lanes). Neither fuses a multiply
// and an add, so both give the same bits.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define AMS_DEM_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define AMS_DEM_VECTOR_CLONES
#endif

AMS_DEM_VECTOR_CLONES
void computePairBatch(PairBatch& b, int n, double dt) {
#pragma omp simd
  for (int l = 0; l < n; ++l) {
    const double n0 = b.nx[l], n1 = b.ny[l], n2 = b.nz[l];
    const double overlap = b.overlap[l], m_eff = b.m_eff[l], e = b.e_star[l];
    const double v0 = b.vx[l], v1 = b.vy[l], v2 = b.vz[l];
    // Hertz (HertzNormal::force): a = sqrt(R* d), S_n = 2 E* a.
    const double a = std::sqrt(b.r_eff[l] * overlap);
    const double sn = 2.0 * e * a;
    const double elastic = 4.0 / 3.0 * e * a * overlap;
    const double vn = (v0 * n0 + v1 * n1) + v2 * n2;
    const double damping = 2.0 * kSqrt56 * b.beta[l] * std::sqrt(sn * m_eff) * vn;
    const double s = elastic + damping;
    const double fn0 = s * n0, fn1 = s * n1, fn2 = s * n2;
    const double normal_magnitude = (fn0 * n0 + fn1 * n1) + fn2 * n2;
    const double load = std::abs(normal_magnitude);
    const double sqrt_sn_m = std::sqrt(sn * m_eff);
    // Mindlin (MindlinTangential::force).
    const double vt0 = v0 - vn * n0, vt1 = v1 - vn * n1, vt2 = v2 - vn * n2;
    double x0 = b.xix[l], x1 = b.xiy[l], x2 = b.xiz[l];
    const double len2_before = (x0 * x0 + x1 * x1) + x2 * x2;
    {
      const double xn = (x0 * n0 + x1 * n1) + x2 * n2;
      const double p0 = x0 - xn * n0, p1 = x1 - xn * n1, p2 = x2 - xn * n2;
      const double len2 = (p0 * p0 + p1 * p1) + p2 * p2;
      const double k = std::sqrt(len2_before / len2);
      const bool rotate = len2_before > 0.0, rescale = rotate & (len2 > 0.0);
      x0 = rescale ? p0 * k : (rotate ? p0 : x0);
      x1 = rescale ? p1 * k : (rotate ? p1 : x1);
      x2 = rescale ? p2 * k : (rotate ? p2 : x2);
    }
    x0 = x0 + vt0 * dt;
    x1 = x1 + vt1 * dt;
    x2 = x2 + vt2 * dt;
    const double st = 8.0 * b.g_star[l] * a;
    const double dk = 2.0 * kSqrt56 * b.beta[l] * b.sqrt_st_over_sn[l] * sqrt_sn_m;
    const double d0 = dk * vt0, d1 = dk * vt1, d2 = dk * vt2;
    double ft0 = -st * x0 + d0, ft1 = -st * x1 + d1, ft2 = -st * x2 + d2;
    const double cap = b.friction[l] * load;
    const double mag2 = (ft0 * ft0 + ft1 * ft1) + ft2 * ft2;
    const bool slip = mag2 > cap * cap;
    const double shrink = cap / std::sqrt(mag2);
    ft0 = slip ? ft0 * shrink : ft0;
    ft1 = slip ? ft1 * shrink : ft1;
    ft2 = slip ? ft2 * shrink : ft2;
    const double inv_st = 1.0 / st;
    x0 = slip ? (d0 - ft0) * inv_st : x0;
    x1 = slip ? (d1 - ft1) * inv_st : x1;
    x2 = slip ? (d2 - ft2) * inv_st : x2;
    b.xix[l] = x0;
    b.xiy[l] = x1;
    b.xiz[l] = x2;
    b.fx[l] = fn0 + ft0;
    b.fy[l] = fn1 + ft1;
    b.fz[l] = fn2 + ft2;
    // Torques: -r (n x F_t) on each, plus rolling (ConstantTorqueRolling::torque). On a wall,
    // (-r n) x F_t, as wallContact writes it.
    const double c0 = n1 * ft2 - n2 * ft1, c1 = n2 * ft0 - n0 * ft2, c2 = n0 * ft1 - n1 * ft0;
    const double ri = b.ri[l], rj = b.rj[l];
    const bool wall = b.wall[l] > 0.0;
    const double a0 = -ri * n0, a1 = -ri * n1, a2 = -ri * n2;
    double ti0 = wall ? a1 * ft2 - a2 * ft1 : -ri * c0, ti1 = wall ? a2 * ft0 - a0 * ft2 : -ri * c1,
           ti2 = wall ? a0 * ft1 - a1 * ft0 : -ri * c2;
    double tj0 = -rj * c0, tj1 = -rj * c1, tj2 = -rj * c2;
    const double mu_r = b.rolling[l];
    const bool roll = mu_r > 0.0;
    addRolling(roll, wall, b.wix[l], b.wiy[l], b.wiz[l], -mu_r * load * ri, ti0, ti1, ti2);
    addRolling(roll, false, b.wjx[l], b.wjy[l], b.wjz[l], -mu_r * load * rj, tj0, tj1, tj2);
    b.tix[l] = ti0;
    b.tiy[l] = ti1;
    b.tiz[l] = ti2;
    b.tjx[l] = tj0;
    b.tjy[l] = tj1;
    b.tjz[l] = tj2;
  }
}

}  // namespace dem
}  // namespace agri_machine_stack
