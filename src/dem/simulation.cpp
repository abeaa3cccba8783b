#include "agri_machine_stack/dem/simulation.hpp"

#include <omp.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace agri_machine_stack {
namespace dem {

Simulation::Simulation(MaterialTable materials, const SimulationOptions& opt)
    : mat_(std::move(materials)), opt_(opt) {
  if (!mat_.finalised()) mat_.finalise();
  if (opt.dt < 0 || !(opt.rayleigh_fraction > 0 && opt.rayleigh_fraction <= 1)) {
    throw DemError("dt must be >= 0 and rayleigh_fraction in (0, 1]");
  }
}

void Simulation::addWall(const PlaneWall& w) {
  if (w.species < 0 || static_cast<size_t>(w.species) >= mat_.count()) throw DemError("wall species unknown");
  PlaneWall n = w;
  n.normal.normalize();
  walls_.push_back(n);
}

size_t Simulation::addClump(const std::vector<Vec3>& centres, const std::vector<double>& radii,
                            double density, int species, const Vec3& v, const Vec3& omega) {
  const MassProperties mp = unionMassProperties(centres, radii, density);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(mp.inertia);
  Eigen::Matrix3d axes = es.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  Clump c;
  c.mass = mp.mass;
  c.inertia_principal = es.eigenvalues();
  c.x = mp.centre;
  c.v = v;
  c.q = Eigen::Quaterniond(axes);
  c.angular_momentum = axes * c.inertia_principal.asDiagonal() * axes.transpose() * omega;
  for (size_t k = 0; k < centres.size(); ++k) {
    const size_t i = p_.add(centres[k], radii[k], density, species);
    p_.mass[i] = mp.mass;  // contacts see the body's mass (LIGGGHTS multisphere)
    p_.inv_mass[i] = 1.0 / mp.mass;
    c.members.push_back(static_cast<uint32_t>(i));
    c.body_offsets.push_back(axes.transpose() * (centres[k] - mp.centre));
  }
  clump_of_.resize(p_.size(), -1);
  for (uint32_t i : c.members) clump_of_[i] = static_cast<int32_t>(clumps_.size());
  c.placeMembers(p_);
  clumps_.push_back(c);
  return clumps_.size() - 1;
}

size_t Simulation::addTool(std::shared_ptr<ToolMesh> tool) {
  if (!tool || tool->species() < 0 || static_cast<size_t>(tool->species()) >= mat_.count()) {
    throw DemError("tool species unknown");
  }
  tools_.push_back(std::move(tool));
  return tools_.size() - 1;
}

void Simulation::toolForces(StepStats& s) {
  for (size_t k = 0; k < tools_.size(); ++k) {
    ToolMesh& tool = *tools_[k];
    tool.force.setZero();
    tool.torque.setZero();
    Vec3 lo, hi;
    tool.worldBounds(lo, hi);
    for (size_t i = 0; i < p_.size(); ++i) {
      const double r = p_.radius[i];
      const Vec3 c = p_.position(i);
      if ((c.array() < lo.array() - r).any() || (c.array() > hi.array() + r).any()) continue;
      Vec3 n, point;
      double overlap = 0.0;
      Vec3& xi = tool_shear_[i * tools_.size() + k];
      if (!tool.contact(c, r, n, overlap, point)) {
        xi.setZero();  // the contact ended: its history goes
        continue;
      }
      ContactInput in;
      in.normal = n;
      in.overlap = overlap;
      in.r_eff = r;
      in.m_eff = p_.mass[i];
      const Vec3 w = p_.spin(i);
      in.v_rel = p_.velocity(i) + w.cross(-r * n) - tool.velocityAt(point);
      const PairParameters& pp = mat_.pair(p_.species[i], tool.species());
      const ContactForce f = hertzMindlin(pp, in, dt_, xi);
      p_.addForce(i, f.force);
      p_.addTorque(i, (-r * n).cross(f.tangential));
      p_.addTorque(i, ConstantTorqueRolling::torque(pp, f.normal_magnitude, r, w));
      tool.force -= f.force;
      tool.torque += (point - tool.axis_point).cross(-f.force);
      ++s.contacts;
    }
  }
}

void Simulation::addBond(uint32_t i, uint32_t j, const BondParameters& bp) {
  if (i >= p_.size() || j >= p_.size() || i == j) throw DemError("a bond needs two distinct existing particles");
  bonds_.push_back(Bond{std::min(i, j), std::max(i, j), ParallelBond(bp, p_.radius[i], p_.radius[j]), BondState{}});
}

size_t Simulation::bondTouching(int species, const BondParameters& bp, double gap) {
  NeighborList nl(std::max(gap, 1e-9));
  nl.build(p_);
  size_t n = 0;
  for (const auto& pr : nl.pairs()) {
    const uint32_t i = pr.first, j = pr.second;
    if (p_.species[i] != species || p_.species[j] != species) continue;
    const double d = (p_.position(i) - p_.position(j)).norm();
    if (d - p_.radius[i] - p_.radius[j] < gap) {
      addBond(i, j, bp);
      ++n;
    }
  }
  return n;
}

size_t Simulation::brokenBonds() const {
  size_t n = 0;
  for (const auto& b : bonds_) n += b.state.broken ? 1 : 0;
  return n;
}

std::vector<uint32_t> Simulation::clusters() const {
  std::vector<uint32_t> parent(p_.size());
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<uint32_t>(i);
  auto find = [&](uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (const auto& b : bonds_) {
    if (b.state.broken) continue;
    const uint32_t a = find(b.i), c = find(b.j);
    if (a != c) parent[std::max(a, c)] = std::min(a, c);
  }
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = find(static_cast<uint32_t>(i));
  return parent;
}

void Simulation::bondForce(Bond& b) {
  if (b.state.broken) return;
  const uint32_t i = b.i, j = b.j;
  const Vec3 d = p_.position(i) - p_.position(j);
  const double dist = d.norm();
  if (dist <= 0.0) return;
  const Vec3 n = d / dist;
  const double ri = p_.radius[i], rj = p_.radius[j];
  const Vec3 wi = p_.spin(i), wj = p_.spin(j);
  BondKinematics k;
  k.normal = n;
  k.v_rel = p_.velocity(i) - p_.velocity(j) + wi.cross(-ri * n) - wj.cross(rj * n);
  k.w_rel = wi - wj;
  if (!b.model.update(b.state, k, dt_)) return;
  const Vec3 f = b.state.normal_force * n + b.state.shear_force;
  const Vec3 m = b.state.twist_moment * n + b.state.bend_moment;
  p_.addForce(i, f);
  p_.addForce(j, -f);
  p_.addTorque(i, (-ri * n).cross(b.state.shear_force) + m);
  p_.addTorque(j, (rj * n).cross(-b.state.shear_force) - m);
}

void Simulation::initialise() {
  if (p_.size() == 0) throw DemError("no particles to simulate");
  double rmin = 1e300, tr = 1e300;
  for (size_t i = 0; i < p_.size(); ++i) {
    rmin = std::min(rmin, p_.radius[i]);
    tr = std::min(tr, rayleighTime(mat_.species(p_.species[i]), p_.radius[i]));
  }
  dt_ = opt_.dt > 0 ? opt_.dt : opt_.rayleigh_fraction * tr;
  nl_ = std::make_unique<NeighborList>(opt_.skin > 0 ? opt_.skin : 0.5 * rmin);
  nl_->build(p_);
  wall_shear_.assign(p_.size() * walls_.size(), Vec3::Zero());
  tool_shear_.assign(p_.size() * tools_.size(), Vec3::Zero());
  StepStats s;
  computeForces(s);  // forces at t = 0 for the first half kick
}

void Simulation::restore(Particles p, History h, double t, long step, double dt) {
  if (p.size() == 0) throw DemError("restore: no particles");
  p_ = std::move(p);
  t_ = t;
  step_ = step;
  dt_ = dt;
  double rmin = 1e300;
  for (double r : p_.radius) rmin = std::min(rmin, r);
  nl_ = std::make_unique<NeighborList>(opt_.skin > 0 ? opt_.skin : 0.5 * rmin);
  nl_->build(p_);
  sizeHistory();
  const size_t nw = walls_.size(), nt = tools_.size();
  for (const auto& kv : h) {
    const uint32_t i = static_cast<uint32_t>(kv.first >> 32), j = static_cast<uint32_t>(kv.first & 0xffffffffu);
    if (j >= 0xC0000000u) {
      if (i < p_.size() && j - 0xC0000000u < nt) tool_shear_[i * nt + (j - 0xC0000000u)] = kv.second;
    } else if (j >= 0x80000000u) {
      if (i < p_.size() && j - 0x80000000u < nw) wall_shear_[i * nw + (j - 0x80000000u)] = kv.second;
    } else {
      const long k = nl_->find(i, j);
      if (k < 0) throw DemError("restore: a contact in the history is not a neighbour pair");
      nl_->shear(static_cast<size_t>(k)) = kv.second;
    }
  }
}

void Simulation::sizeHistory() {
  wall_shear_.resize(p_.size() * walls_.size(), Vec3::Zero());
  tool_shear_.resize(p_.size() * tools_.size(), Vec3::Zero());
}

Simulation::History Simulation::history() const {
  History h;
  const auto& pairs = nl_->pairs();
  for (size_t k = 0; k < pairs.size(); ++k) {
    if (!nl_->shears()[k].isZero(0.0)) h[pairKey(pairs[k].first, pairs[k].second)] = nl_->shears()[k];
  }
  const size_t nw = walls_.size(), nt = tools_.size();
  for (size_t i = 0; i < p_.size(); ++i) {
    for (size_t w = 0; w < nw; ++w) {
      const Vec3& v = wall_shear_[i * nw + w];
      if (!v.isZero(0.0)) h[pairKey(static_cast<uint32_t>(i), 0x80000000u + static_cast<uint32_t>(w))] = v;
    }
    for (size_t t = 0; t < nt; ++t) {
      const Vec3& v = tool_shear_[i * nt + t];
      if (!v.isZero(0.0)) h[pairKey(static_cast<uint32_t>(i), 0xC0000000u + static_cast<uint32_t>(t))] = v;
    }
  }
  return h;
}

void Simulation::halfKick() {
  const double h = 0.5 * dt_;
  const size_t n = p_.size();
  clump_of_.resize(n, -1);
  for (auto& c : clumps_) c.halfKick(dt_);
#pragma omp parallel for schedule(static)
  for (long ii = 0; ii < static_cast<long>(n); ++ii) {
    const size_t i = static_cast<size_t>(ii);
    if (clump_of_[i] >= 0) continue;
    const double a = h * p_.inv_mass[i], b = h * p_.inv_inertia[i];
    p_.vx[i] += a * p_.fx[i];
    p_.vy[i] += a * p_.fy[i];
    p_.vz[i] += a * p_.fz[i];
    p_.wx[i] += b * p_.tx[i];
    p_.wy[i] += b * p_.ty[i];
    p_.wz[i] += b * p_.tz[i];
  }
}

void Simulation::drift() {
  const size_t n = p_.size();
  for (auto& c : clumps_) {
    c.drift(dt_);
    c.placeMembers(p_);
  }
#pragma omp parallel for schedule(static)
  for (long ii = 0; ii < static_cast<long>(n); ++ii) {
    const size_t i = static_cast<size_t>(ii);
    if (clump_of_[i] >= 0) continue;
    p_.x[i] += dt_ * p_.vx[i];
    p_.y[i] += dt_ * p_.vy[i];
    p_.z[i] += dt_ * p_.vz[i];
  }
}

int Simulation::pairForce(size_t k, double* out) {
  for (int q = 0; q < 9; ++q) out[q] = 0.0;
  const uint32_t i = nl_->pairs()[k].first, j = nl_->pairs()[k].second;
  if (i < clump_of_.size() && clump_of_[i] >= 0 && clump_of_[i] == clump_of_[j]) return 0;  // same body
  const double dx = p_.x[i] - p_.x[j], dy = p_.y[i] - p_.y[j], dz = p_.z[i] - p_.z[j];
  const double ri = p_.radius[i], rj = p_.radius[j];
  const double d2 = dx * dx + dy * dy + dz * dz;
  Vec3& xi = nl_->shear(k);
  if (d2 >= (ri + rj) * (ri + rj) || d2 <= 0.0) {
    xi.setZero();  // not touching: no history
    return 0;
  }
  const Vec3 d(dx, dy, dz);
  const double dist = std::sqrt(d2);
  const double overlap = ri + rj - dist;
  ContactInput c;
  c.normal = d / dist;
  c.overlap = overlap;
  c.r_eff = ri * rj / (ri + rj);
  c.m_eff = p_.mass[i] * p_.mass[j] / (p_.mass[i] + p_.mass[j]);
  const Vec3 wi = p_.spin(i), wj = p_.spin(j);
  c.v_rel = p_.velocity(i) - p_.velocity(j) + wi.cross(-ri * c.normal) - wj.cross(rj * c.normal);
  const PairParameters& pp = mat_.pair(p_.species[i], p_.species[j]);
  const ContactForce f = hertzMindlin(pp, c, dt_, xi);
  const Vec3 ti = (-ri * c.normal).cross(f.tangential) + ConstantTorqueRolling::torque(pp, f.normal_magnitude, ri, wi);
  const Vec3 tj = (rj * c.normal).cross(-f.tangential) + ConstantTorqueRolling::torque(pp, f.normal_magnitude, rj, wj);
  for (int q = 0; q < 3; ++q) {
    out[q] = f.force[q];
    out[3 + q] = ti[q];
    out[6 + q] = tj[q];
  }
  return 1;
}

void Simulation::wallForce(uint32_t i, size_t w, StepStats& s) {
  const PlaneWall& wall = walls_[w];
  const double r = p_.radius[i];
  const double dist = (p_.position(i) - wall.point).dot(wall.normal);
  const double overlap = r - dist;
  Vec3& xi = wall_shear_[i * walls_.size() + w];
  if (overlap <= 0.0) {
    xi.setZero();
    return;
  }
  ContactInput c;
  c.normal = wall.normal;
  c.overlap = overlap;
  c.r_eff = r;
  c.m_eff = p_.mass[i];
  const Vec3 wi = p_.spin(i);
  c.v_rel = p_.velocity(i) - wall.velocity + wi.cross(-r * c.normal);
  const PairParameters& pp = mat_.pair(p_.species[i], wall.species);
  const ContactForce f = hertzMindlin(pp, c, dt_, xi);
  p_.addForce(i, f.force);
  p_.addTorque(i, (-r * c.normal).cross(f.tangential));
  p_.addTorque(i, ConstantTorqueRolling::torque(pp, f.normal_magnitude, r, wi));
  ++s.contacts;
}

void Simulation::computeForces(StepStats& s) {
  const size_t n = p_.size();
  for (size_t i = 0; i < n; ++i) {
    p_.fx[i] = p_.mass[i] * opt_.gravity.x();
    p_.fy[i] = p_.mass[i] * opt_.gravity.y();
    p_.fz[i] = p_.mass[i] * opt_.gravity.z();
    p_.tx[i] = p_.ty[i] = p_.tz[i] = 0.0;
  }
  sizeHistory();
  // Pairs in parallel, each into its own slot; each particle then sums its pairs in
  // ascending pair order (a pair that does not touch adds exact zeros), so the result does
  // not depend on the thread count or on when the neighbour list was last rebuilt.
  const long npairs = static_cast<long>(nl_->pairs().size());
  pair_out_.resize(static_cast<size_t>(npairs) * 9);
  long contacts = 0;
#pragma omp parallel for schedule(static) reduction(+ : contacts)
  for (long k = 0; k < npairs; ++k) contacts += pairForce(static_cast<size_t>(k), pair_out_.data() + 9 * k);
  s.contacts += contacts;
  const auto& start = nl_->pairStart();
  const auto& of = nl_->pairOf();
  const auto& pairs = nl_->pairs();
#pragma omp parallel for schedule(static)
  for (long ii = 0; ii < static_cast<long>(n); ++ii) {
    const uint32_t i = static_cast<uint32_t>(ii);
    for (uint32_t a = start[i]; a < start[i + 1]; ++a) {
      const uint32_t k = of[a];
      const double* o = pair_out_.data() + 9 * static_cast<size_t>(k);
      const bool first = pairs[k].first == i;
      const double sign = first ? 1.0 : -1.0;
      const double* t = first ? o + 3 : o + 6;
      p_.fx[i] += sign * o[0];
      p_.fy[i] += sign * o[1];
      p_.fz[i] += sign * o[2];
      p_.tx[i] += t[0];
      p_.ty[i] += t[1];
      p_.tz[i] += t[2];
    }
  }
  for (auto& b : bonds_) bondForce(b);
  long wall_contacts = 0;
#pragma omp parallel for schedule(static) reduction(+ : wall_contacts)
  for (long i = 0; i < static_cast<long>(n); ++i) {
    StepStats local;
    for (size_t w = 0; w < walls_.size(); ++w) wallForce(static_cast<uint32_t>(i), w, local);
    wall_contacts += local.contacts;
  }
  s.contacts += wall_contacts;
  toolForces(s);
  // Clumps gather their members' forces and torques (members carry no own gravity).
  for (auto& c : clumps_) {
    c.force = c.mass * opt_.gravity;
    c.torque.setZero();
    for (uint32_t i : c.members) {
      const Vec3 f(p_.fx[i] - p_.mass[i] * opt_.gravity.x(), p_.fy[i] - p_.mass[i] * opt_.gravity.y(),
                   p_.fz[i] - p_.mass[i] * opt_.gravity.z());
      c.force += f;
      c.torque += (p_.position(i) - c.x).cross(f) + Vec3(p_.tx[i], p_.ty[i], p_.tz[i]);
    }
  }
}

void Simulation::checkBlowUp() const {
  const double vmax2 = opt_.max_speed * opt_.max_speed;
  for (size_t i = 0; i < p_.size(); ++i) {
    const double v2 = p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i] + p_.vz[i] * p_.vz[i];
    if (!std::isfinite(v2) || !std::isfinite(p_.x[i] + p_.y[i] + p_.z[i]) || v2 > vmax2) {
      std::ostringstream s;
      s << "blow-up at step " << step_ << " (t = " << t_ << " s): particle " << i << " has speed "
        << std::sqrt(v2) << " m/s (limit " << opt_.max_speed << "); reduce dt (now " << dt_ << " s)";
      throw DemError(s.str());
    }
  }
}

StepStats Simulation::step() {
  StepStats s;
  halfKick();
  drift();
  if (nl_->needsRebuild(p_)) {
    nl_->build(p_);
    s.rebuilt = true;
  }
  computeForces(s);
  halfKick();
  t_ += dt_;
  ++step_;
  checkBlowUp();
  return s;
}

void Simulation::run(long steps) {
  for (long k = 0; k < steps; ++k) step();
}

double Simulation::kineticEnergy() const {
  double e = 0.0;
  for (const auto& c : clumps_) e += 0.5 * c.mass * c.v.squaredNorm() + c.rotationalEnergy();
  for (size_t i = 0; i < p_.size(); ++i) {
    if (i < clump_of_.size() && clump_of_[i] >= 0) continue;
    e += 0.5 * p_.mass[i] * (p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i] + p_.vz[i] * p_.vz[i]);
    e += 0.5 / p_.inv_inertia[i] * (p_.wx[i] * p_.wx[i] + p_.wy[i] * p_.wy[i] + p_.wz[i] * p_.wz[i]);
  }
  return e;
}

double Simulation::totalEnergy() const {
  double e = kineticEnergy();
  for (const auto& c : clumps_) e -= c.mass * opt_.gravity.dot(c.x);
  for (size_t i = 0; i < p_.size(); ++i) {
    if (i < clump_of_.size() && clump_of_[i] >= 0) continue;
    e -= p_.mass[i] * opt_.gravity.dot(p_.position(i));
  }
  for (const auto& pr : nl_->pairs()) {
    const uint32_t i = pr.first, j = pr.second;
    const double ov = p_.radius[i] + p_.radius[j] - (p_.position(i) - p_.position(j)).norm();
    if (ov > 0) {
      const double re = p_.radius[i] * p_.radius[j] / (p_.radius[i] + p_.radius[j]);
      e += hertzEnergy(mat_.pair(p_.species[i], p_.species[j]), re, ov);
    }
  }
  for (size_t i = 0; i < p_.size(); ++i) {
    for (const auto& w : walls_) {
      const double ov = p_.radius[i] - (p_.position(i) - w.point).dot(w.normal);
      if (ov > 0) e += hertzEnergy(mat_.pair(p_.species[i], w.species), p_.radius[i], ov);
    }
  }
  return e;
}

}  // namespace dem
}  // namespace agri_machine_stack
