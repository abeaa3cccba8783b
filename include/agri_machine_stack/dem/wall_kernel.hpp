// A particle's contact with a plane wall (the bin's floor and sides), as the wall loop runs
// it: one contact at a time (wallContact), or gathered into a lane of a PairBatch
// (gatherWall), which gives the same bits. The wall is rigid and does not move under the
// load: R* = r and m* = m. ROS-free.
#pragma once

#include "agri_machine_stack/dem/contact_models.hpp"
#include "agri_machine_stack/dem/pair_batch.hpp"
#include "agri_machine_stack/dem/pair_kernel.hpp"

namespace agri_machine_stack {
namespace dem {

/// What the Hertz-Mindlin models see of particle (q, m) pressed `overlap` (> 0) into a wall
/// of unit normal n (pointing to the particle) moving at vw.
AMS_DEM_INLINE ContactInput wallContactInput(const Vec3& n, const Vec3& vw, const PairPosition& q,
                                             const PairMotion& m, double overlap) {
  ContactInput c;
  c.normal = n;
  c.overlap = overlap;
  c.r_eff = q.r;
  c.m_eff = m.mass;
  const Vec3 wi(m.wx, m.wy, m.wz);
  c.v_rel = Vec3(m.vx, m.vy, m.vz) - vw + wi.cross(-q.r * c.normal);
  return c;
}

/// The contact one at a time: the force f and torque t on the particle; xi, the tangential
/// history, is updated in place.
AMS_DEM_INLINE void wallContact(const PairParameters& pp, const Vec3& n, const Vec3& vw,
                                const PairPosition& q, const PairMotion& m, double overlap,
                                double dt, Vec3& xi, Vec3& f, Vec3& t) {
  const ContactInput c = wallContactInput(n, vw, q, m, overlap);
  const ContactForce cf = hertzMindlin(pp, c, dt, xi);
  f = cf.force;
  t = (-q.r * c.normal).cross(cf.tangential) +
      ConstantTorqueRolling::torque(pp, cf.normal_load, q.r, Vec3(m.wx, m.wy, m.wz));
}

/// Lane l of bt gets the contact, as wallContact would see it (plain Hertz walls only:
/// pp.surface_energy == 0). The lane's force and torque on i are the particle's.
AMS_DEM_INLINE void gatherWall(PairBatch& bt, int l, const PairParameters& pp, const Vec3& n,
                               const Vec3& vw, const PairPosition& q, const PairMotion& m,
                               double overlap, const Vec3& xi) {
  const ContactInput c = wallContactInput(n, vw, q, m, overlap);
  bt.nx[l] = n.x();
  bt.ny[l] = n.y();
  bt.nz[l] = n.z();
  bt.overlap[l] = overlap;
  bt.r_eff[l] = q.r;
  bt.m_eff[l] = m.mass;
  bt.vx[l] = c.v_rel.x();
  bt.vy[l] = c.v_rel.y();
  bt.vz[l] = c.v_rel.z();
  bt.ri[l] = q.r;
  bt.rj[l] = 0.0;
  bt.wix[l] = m.wx;
  bt.wiy[l] = m.wy;
  bt.wiz[l] = m.wz;
  bt.wjx[l] = bt.wjy[l] = bt.wjz[l] = 0.0;
  setLaneParameters(bt, l, pp);
  bt.xix[l] = xi.x();
  bt.xiy[l] = xi.y();
  bt.xiz[l] = xi.z();
  bt.wall[l] = 1.0;
}

}  // namespace dem
}  // namespace agri_machine_stack
