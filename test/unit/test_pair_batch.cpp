// PairBatch (the pair loop's contacts in lanes): closed forms worked by hand, and the same
// bits as the one-pair path (PairKernel::contact) over contacts of every kind: resting,
// approaching, sticking, slipping, with a history to turn into the tangent plane, with and
// without rolling friction, and a particle that does not spin. The same for a particle on a
// plane wall (wall_kernel.hpp), against its one-contact path and a hand-worked case.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "agri_machine_stack/dem/pair_batch.hpp"
#include "agri_machine_stack/dem/pair_kernel.hpp"
#include "agri_machine_stack/dem/wall_kernel.hpp"

using namespace agri_machine_stack::dem;

namespace {

// Soil on soil: G = 6e7 Pa, nu = 0.38; e = 0.6, mu = 0.5, mu_r = 0.3 (or 0).
MaterialTable soil(double mu_r) {
  MaterialTable m;
  const int s = m.addSpecies({"soil", 1280.0, 6e7, 0.38});
  m.setInteraction(s, s, {0.6, 0.5, mu_r});
  m.finalise();
  return m;
}

void zeroLane(PairBatch& b, int l) {
  for (double* a : {b.nx,       b.ny,      b.nz,  b.overlap, b.r_eff,  b.m_eff, b.vx,
                    b.vy,       b.vz,      b.ri,  b.rj,      b.wix,    b.wiy,   b.wiz,
                    b.wjx,      b.wjy,     b.wjz, b.e_star,  b.g_star, b.beta,  b.sqrt_st_over_sn,
                    b.friction, b.rolling, b.xix, b.xiy,     b.xiz,    b.wall})
    a[l] = 0.0;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// Lane 0 of b: two 5 mm spheres of `pp`, 0.1 mm into each other along x, at rest, of
/// effective mass m_eff.
void restingContact(PairBatch& b, const PairParameters& pp, double m_eff) {
  zeroLane(b, 0);
  b.nx[0] = 1.0;
  b.overlap[0] = 1e-4;
  b.r_eff[0] = 2.5e-3;
  b.m_eff[0] = m_eff;
  b.ri[0] = b.rj[0] = 0.005;
  b.e_star[0] = pp.e_star;
  b.g_star[0] = pp.g_star;
  b.beta[0] = pp.beta;
  b.sqrt_st_over_sn[0] = pp.sqrt_st_over_sn;
  b.friction[0] = pp.friction;
}

}  // namespace

TEST(PairBatch, ARestingHertzContactPushesWithFourThirdsEStarRootRDToTheThreeHalves) {
  // Two 5 mm spheres 0.1 mm into each other, at rest. E* = E / (2 (1 - nu^2)) with
  // E = 2 G (1 + nu) = 1.656e8 Pa: E* = 1.656e8 / (2 x 0.8556) = 9.6774e7 Pa.
  // R* = 2.5 mm. F = 4/3 x 9.6774e7 x sqrt(2.5e-3 x 1e-4) x 1e-4 = 4/3 x 9.6774e7 x 5e-4 x
  // 1e-4 = 6.4516 N, along the normal; no tangential force, no torque.
  const MaterialTable m = soil(0.0);
  const PairParameters& pp = m.pair(0, 0);
  PairBatch b;
  restingContact(b, pp, 0.5 * 1280.0 * 4.0 / 3.0 * M_PI * std::pow(0.005, 3));
  computePairBatch(b, 1, 1e-5);
  EXPECT_NEAR(b.fx[0], 6.4516, 1e-3);
  EXPECT_EQ(b.fy[0], 0.0);
  EXPECT_EQ(b.fz[0], 0.0);
  EXPECT_EQ(b.tix[0], 0.0);
  EXPECT_EQ(b.tjz[0], 0.0);
}

TEST(PairBatch, ASlidingContactIsHeldAtMuNAndItsSpringAtWhatTheCapAllows) {
  // The same contact (N = 6.4516 N), its tangential spring stretched 1 mm along y: the
  // spring alone would pull 8 G* a x 1e-3 with a = 5e-4 m, G* = G / (2 (2 - nu)) = 6e7 / 3.24
  // = 1.8519e7 Pa: 74 N, far above mu N = 3.2258 N. So F_t = -3.2258 N along y, and the
  // history becomes F_t / (-8 G* a) = 3.2258 / 74074 = 4.355e-5 m.
  const MaterialTable m = soil(0.0);
  const PairParameters& pp = m.pair(0, 0);
  PairBatch b;
  restingContact(b, pp, 1e-3);
  b.xiy[0] = 1e-3;
  computePairBatch(b, 1, 1e-5);
  EXPECT_NEAR(b.fy[0], -3.2258, 1e-3);
  EXPECT_NEAR(b.xiy[0], 4.355e-5, 1e-7);
  // Torque on each: -r (n x F_t) = -0.005 x (x cross -3.2258 y) = -0.005 x (-3.2258 z).
  EXPECT_NEAR(b.tiz[0], 0.016129, 1e-5);
  EXPECT_NEAR(b.tjz[0], 0.016129, 1e-5);
}

TEST(PairBatch, EveryLaneGivesTheBitsOfTheOnePairPath) {
  // 400 random pairs of touching spheres, each through PairKernel::contact and through a lane;
  // the batches are filled 1 to 8 lanes deep.
  for (const double mu_r : {0.0, 0.3}) {
    const MaterialTable m = soil(mu_r);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const int n = 800;
    std::vector<PairPosition> pos(n);
    std::vector<PairMotion> motion(n);
    std::vector<int32_t> species(n, 0), clump(n, -1);
    for (int q = 0; q < n; q += 2) {
      const double ri = 0.0045 + 0.001 * (0.5 + 0.5 * u(rng));
      const double rj = 0.0045 + 0.001 * (0.5 + 0.5 * u(rng));
      Vec3 dir(u(rng), u(rng), u(rng));
      dir.normalize();
      const double gap = (ri + rj) * (1.0 - 0.02 * (0.5 + 0.5 * u(rng)));
      pos[q] = {0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng), ri};
      pos[q + 1] = {pos[q].x - gap * dir.x(), pos[q].y - gap * dir.y(), pos[q].z - gap * dir.z(),
                    rj};
      for (int s = 0; s < 2; ++s) {
        const double w = q % 10 == 0 && s == 1 ? 0.0 : 20.0;  // some do not spin
        motion[q + s] = {u(rng),
                         u(rng),
                         u(rng),
                         w * u(rng),
                         w * u(rng),
                         w * u(rng),
                         1280.0 * 4.0 / 3.0 * M_PI * std::pow(pos[q + s].r, 3),
                         0.0};
      }
    }
    std::vector<Vec3> shear_a(n / 2), shear_b(n / 2);
    std::vector<uint8_t> held(n / 2, 0);
    for (int k = 0; k < n / 2; ++k) {
      // No history, a small one (sticks) and a large one (slips), off the tangent plane.
      const double h = k % 3 == 0 ? 0.0 : (k % 3 == 1 ? 1e-6 : 1e-3);
      shear_a[k] = shear_b[k] = Vec3(h * u(rng), h * u(rng), h * u(rng));
    }
    PairKernel kernel{};
    kernel.pos = pos.data();
    kernel.motion = motion.data();
    kernel.species = species.data();
    kernel.clump_of = clump.data();
    kernel.table = m.pairTable();
    kernel.n_species = 1;
    kernel.held = held.data();
    kernel.dt = 1e-5;
    kernel.range = 0.0;
    int k = 0, fill = 1;
    while (k < n / 2) {
      PairBatch b;
      const int lanes = std::min(fill, n / 2 - k);
      for (int l = 0; l < lanes; ++l) {
        const uint32_t i = 2 * (k + l), j = i + 1;
        const double d2 = kernel.reachable(i, j);
        ASSERT_GT(d2, 0.0);
        kernel.shear = shear_b.data();
        kernel.gather(b, l, k + l, i, j, d2, kernel.params(i, j));
      }
      computePairBatch(b, lanes, kernel.dt);
      for (int l = 0; l < lanes; ++l) {
        const uint32_t i = 2 * (k + l), j = i + 1;
        Vec3 f, ti, tj;
        kernel.shear = shear_a.data();
        ASSERT_TRUE(kernel.contact(k + l, i, j, kernel.reachable(i, j), f, ti, tj));
        const double got[] = {b.fx[l],  b.fy[l],  b.fz[l],  b.tix[l], b.tiy[l], b.tiz[l],
                              b.tjx[l], b.tjy[l], b.tjz[l], b.xix[l], b.xiy[l], b.xiz[l]};
        const Vec3& xi = shear_a[k + l];
        const double want[] = {f.x(),  f.y(),  f.z(),  ti.x(), ti.y(), ti.z(),
                               tj.x(), tj.y(), tj.z(), xi.x(), xi.y(), xi.z()};
        for (int c = 0; c < 12; ++c)
          EXPECT_TRUE(sameBits(got[c], want[c]))
              << "mu_r " << mu_r << ", pair " << k + l << ", component " << c << ": " << got[c]
              << " against " << want[c];
      }
      k += lanes;
      fill = fill % PairBatch::kLanes + 1;
    }
  }
}

TEST(PairBatch, AParticleSlidingOnAWallIsHeldAtMuNAndTurnedByItAndByRollingFriction) {
  // A 5 mm sphere of the soil 0.1 mm into a floor (n = +z) of the same soil, at rest, its
  // tangential spring stretched 1 mm along +x, spinning at 10 rad/s about +y. R* = r = 5 mm,
  // m* = m. N = 4/3 E* sqrt(r d) d = 4/3 x 9.6774e7 x 7.0711e-4 x 1e-4 = 9.1239 N. The spring
  // alone would pull far beyond mu N, so F_t = -mu N x = -4.5620 N along x. Torque:
  // (-r n) x F_t = (-0.005 z) x (-4.5620 x) = +0.022810 y; rolling: -mu_r N r w/|w| =
  // -0.3 x 9.1239 x 0.005 y = -0.013686 y. In all +0.009124 N m about y.
  const MaterialTable m = soil(0.3);
  const PairParameters& pp = m.pair(0, 0);
  const PairPosition q{0.0, 0.0, 0.0049, 0.005};
  const PairMotion mo{0.0, 0.0, 0.0, 0.0, 10.0, 0.0, 1e-3, 0.0};
  PairBatch b;
  zeroLane(b, 0);
  gatherWall(b, 0, pp, Vec3::UnitZ(), Vec3::Zero(), q, mo, 1e-4, Vec3(1e-3, 0.0, 0.0));
  computePairBatch(b, 1, 1e-5);
  EXPECT_NEAR(b.fz[0], 9.1239, 1e-3);
  EXPECT_NEAR(b.fx[0], -4.5620, 1e-3);
  EXPECT_NEAR(b.fy[0], 0.0, 1e-12);
  EXPECT_NEAR(b.tiy[0], 0.009124, 1e-5);
  EXPECT_NEAR(b.tix[0], 0.0, 1e-12);
  EXPECT_NEAR(b.tiz[0], 0.0, 1e-12);
}

TEST(PairBatch, EveryWallLaneGivesTheBitsOfTheOneContactPath) {
  // 300 random particles on walls of random normal and velocity, each through wallContact
  // and through a lane, the batches filled 1 to 8 lanes deep, with some pairs between them.
  for (const double mu_r : {0.0, 0.3}) {
    const MaterialTable m = soil(mu_r);
    const PairParameters& pp = m.pair(0, 0);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int fill = 1;
    for (int k = 0; k < 300;) {
      PairBatch b;
      const int lanes = std::min(fill, 300 - k);
      struct Case {
        Vec3 n, vw, xi;
        PairPosition q;
        PairMotion mo;
        double overlap;
      };
      std::vector<Case> cases(static_cast<size_t>(lanes));
      for (int l = 0; l < lanes; ++l) {
        Case& c = cases[static_cast<size_t>(l)];
        c.n = Vec3(u(rng), u(rng), u(rng)).normalized();
        c.vw = (k + l) % 4 == 0 ? Vec3::Zero() : Vec3(u(rng), u(rng), u(rng));
        const double r = 0.0045 + 0.001 * (0.5 + 0.5 * u(rng));
        c.q = {0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng), r};
        const double w = (k + l) % 10 == 0 ? 0.0 : 20.0;  // some do not spin
        c.mo = {u(rng),
                u(rng),
                u(rng),
                w * u(rng),
                w * u(rng),
                w * u(rng),
                1280.0 * 4.0 / 3.0 * M_PI * r * r * r,
                0.0};
        c.overlap = 0.02 * r * (0.5 + 0.5 * u(rng)) + 1e-9;
        const double h = (k + l) % 3 == 0 ? 0.0 : ((k + l) % 3 == 1 ? 1e-6 : 1e-3);
        c.xi = Vec3(h * u(rng), h * u(rng), h * u(rng));
        gatherWall(b, l, pp, c.n, c.vw, c.q, c.mo, c.overlap, c.xi);
      }
      computePairBatch(b, lanes, 1e-5);
      for (int l = 0; l < lanes; ++l) {
        Case& c = cases[static_cast<size_t>(l)];
        Vec3 f, t;
        wallContact(pp, c.n, c.vw, c.q, c.mo, c.overlap, 1e-5, c.xi, f, t);
        const double got[] = {b.fx[l],  b.fy[l],  b.fz[l],  b.tix[l], b.tiy[l],
                              b.tiz[l], b.xix[l], b.xiy[l], b.xiz[l]};
        const double want[] = {f.x(), f.y(),    f.z(),    t.x(),   t.y(),
                               t.z(), c.xi.x(), c.xi.y(), c.xi.z()};
        for (int q = 0; q < 9; ++q)
          EXPECT_TRUE(sameBits(got[q], want[q]))
              << "mu_r " << mu_r << ", contact " << k + l << ", component " << q << ": " << got[q]
              << " against " << want[q];
      }
      k += lanes;
      fill = fill % PairBatch::kLanes + 1;
    }
  }
}
