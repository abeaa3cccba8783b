#include "agri_machine_stack/dem/simulation.hpp"

#include <omp.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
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
  if (w.species < 0 || static_cast<size_t>(w.species) >= mat_.count())
    throw DemError("wall species unknown");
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
  c.placeMembers(p_);
  moves_dirty_ = true;
  return topo_.addClump(std::move(c), p_.size());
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
    for (auto& f : tool.part_force) f.setZero();
    for (auto& t : tool.part_torque) t.setZero();
    Vec3 lo, hi;
    tool.worldBounds(lo, hi);
    for (size_t i = 0; i < p_.size(); ++i) {
      if (region_.frozen_[i]) continue;  // the window holds the tools: frozen particles are far
      const double r = p_.radius[i];
      const Vec3 c = p_.position(i);
      if ((c.array() < lo.array() - r).any() || (c.array() > hi.array() + r).any()) continue;
      Vec3 n, point;
      double overlap = 0.0;
      int part = 0;
      Vec3& xi = tool_shear_[i * tools_.size() + k];
      if (!tool.contact(c, r, n, overlap, point, &part)) {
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
      p_.addTorque(i, ConstantTorqueRolling::torque(pp, f.normal_load, r, w));
      tool.force -= f.force;
      tool.torque += (point - tool.axis_point).cross(-f.force);
      tool.part_force[static_cast<size_t>(part)] -= f.force;
      tool.part_torque[static_cast<size_t>(part)] += (point - tool.axis_point).cross(-f.force);
      ++s.contacts;
    }
  }
}

void Simulation::addBond(uint32_t i, uint32_t j, const BondParameters& bp) {
  topo_.addBond(i, j, bp, p_);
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

size_t Simulation::bondTouching() {
  if (!mat_.hasBonds()) return 0;
  double gap = 0.0;
  for (size_t a = 0; a < mat_.count(); ++a) {
    for (size_t b = 0; b < mat_.count(); ++b) {
      if (const BondSpec* s = mat_.bond(static_cast<int>(a), static_cast<int>(b)))
        gap = std::max(gap, s->gap);
    }
  }
  NeighborList nl(std::max(gap, 1e-9));
  nl.build(p_);
  size_t n = 0;
  for (const auto& pr : nl.pairs()) {
    const uint32_t i = pr.first, j = pr.second;
    const BondSpec* s = mat_.bond(p_.species[i], p_.species[j]);
    if (!s) continue;
    const double d = (p_.position(i) - p_.position(j)).norm();
    if (d - p_.radius[i] - p_.radius[j] < s->gap) {
      addBond(i, j, s->params);
      ++n;
    }
  }
  return n;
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

void Simulation::refreshMoves() {
  const size_t n = p_.size();
  if (!moves_dirty_ && moves_.size() == n) return;
  moves_dirty_ = false;
  topo_.clump_of_.resize(n, -1);
  region_.frozen_.resize(n, 0);
  moves_.resize(n);
  for (size_t i = 0; i < n; ++i)
    moves_[i] = topo_.clump_of_[i] < 0 && !region_.frozen_[i] ? 1.0 : 0.0;
}

void Simulation::makeNeighborList() {
  double rmin = 1e300, rmax = 0.0;
  for (double r : p_.radius) {
    rmin = std::min(rmin, r);
    rmax = std::max(rmax, r);
  }
  // JKR pairs attract across a gap up to -d_c, largest at the largest R* (rmax / 2).
  double range = 0.0;
  for (size_t a = 0; a < mat_.count(); ++a) {
    for (size_t b = 0; b < mat_.count(); ++b) {
      const PairParameters& pp = mat_.pair(static_cast<int>(a), static_cast<int>(b));
      if (pp.surface_energy > 0.0)
        range = std::max(range, -JkrNormal::cutoffOverlap(pp, 0.5 * rmax));
    }
  }
  nl_ = std::make_unique<NeighborList>(opt_.skin > 0 ? opt_.skin : 0.5 * rmin, range);
  part_.built_for = -1;  // a new list counts its builds from zero again
}

void Simulation::initialise() {
  if (p_.size() == 0) throw DemError("no particles to simulate");
  double tr = 1e300;
  for (size_t i = 0; i < p_.size(); ++i) {
    tr = std::min(tr, rayleighTime(mat_.species(p_.species[i]), p_.radius[i]));
  }
  dt_ = opt_.dt > 0 ? opt_.dt : opt_.rayleigh_fraction * tr;
  makeNeighborList();
  updateActiveRegion();
  buildNeighbors();
  wall_shear_.assign(p_.size() * walls_.size(), Vec3::Zero());
  wall_held_.assign(p_.size() * walls_.size(), 0);
  tool_shear_.assign(p_.size() * tools_.size(), Vec3::Zero());
  StepStats s;
  computeForces(s);  // forces at t = 0 for the first half kick
}

void Simulation::moveWall(size_t k, const Vec3& point, const Vec3& velocity) {
  if (k >= walls_.size())
    throw DemError("wall " + std::to_string(k) + " does not exist (" +
                   std::to_string(walls_.size()) + " walls)");
  walls_[k].point = point;
  walls_[k].velocity = velocity;
}

void Simulation::keepWalls(size_t n) {
  if (n < walls_.size()) walls_.resize(n);
  wall_shear_.assign(p_.size() * walls_.size(), Vec3::Zero());
  wall_held_.assign(p_.size() * walls_.size(), 0);
  part_.wall_geometry.clear();
}

void Simulation::sizeHistory() {
  wall_shear_.resize(p_.size() * walls_.size(), Vec3::Zero());
  wall_held_.resize(p_.size() * walls_.size(), 1);
  tool_shear_.resize(p_.size() * tools_.size(), Vec3::Zero());
  region_.frozen_.resize(p_.size(), 0);
}

double Simulation::kickDrift() {
  const double h = 0.5 * dt_;
  const size_t n = p_.size();
  topo_.clump_of_.resize(n, -1);
  region_.frozen_.resize(n, 0);
  for (auto& c : topo_.clumps_) {
    if (!c.members.empty() && region_.frozen_[c.members[0]]) continue;
    c.halfKick(dt_);
    c.drift(dt_);
    c.placeMembers(p_);
  }
  const auto& x0 = nl_->x0();
  const auto& y0 = nl_->y0();
  const auto& z0 = nl_->z0();
  const bool track = x0.size() == n;
  double m2 = track ? 0.0 : 1e300;
  refreshMoves();
  const double* mv = moves_.data();
  // Branch-free: clump members and frozen particles have mv = 0 and stay as they are.
#pragma omp parallel for schedule(static) reduction(max : m2)
  for (long ii = 0; ii < static_cast<long>(n); ++ii) {
    const size_t i = static_cast<size_t>(ii);
    const double a = h * p_.inv_mass[i] * mv[i], b = h * p_.inv_inertia[i] * mv[i], d = dt_ * mv[i];
    p_.kick(i, a, b);
    p_.x[i] += d * p_.vx[i];
    p_.y[i] += d * p_.vy[i];
    p_.z[i] += d * p_.vz[i];
    if (track) {
      const double dx = p_.x[i] - x0[i], dy = p_.y[i] - y0[i], dz = p_.z[i] - z0[i];
      m2 = std::max(m2, dx * dx + dy * dy + dz * dz);
    }
  }
  return m2;
}

long Simulation::finalKick() {
  const double h = 0.5 * dt_;
  const size_t n = p_.size();
  for (auto& c : topo_.clumps_) {
    if (c.members.empty() || !region_.frozen_[c.members[0]]) c.halfKick(dt_);
  }
  const double vmax2 = opt_.max_speed * opt_.max_speed;
  long bad = static_cast<long>(n);
  refreshMoves();
  const double* mv = moves_.data();
#pragma omp parallel for schedule(static) reduction(min : bad)
  for (long ii = 0; ii < static_cast<long>(n); ++ii) {
    const size_t i = static_cast<size_t>(ii);
    const double a = h * p_.inv_mass[i] * mv[i], b = h * p_.inv_inertia[i] * mv[i];
    p_.kick(i, a, b);
    if (region_.frozen_[i]) continue;
    const double v2 = p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i] + p_.vz[i] * p_.vz[i];
    if (!std::isfinite(v2) || !std::isfinite(p_.x[i] + p_.y[i] + p_.z[i]) || v2 > vmax2)
      bad = std::min(bad, ii);
  }
  return bad < static_cast<long>(n) ? bad : -1;
}

bool Simulation::pairContact(size_t k, Vec3& f, Vec3& ti, Vec3& tj) {
  const uint32_t i = nl_->pairs()[k].first, j = nl_->pairs()[k].second;
  const double dx = p_.x[i] - p_.x[j], dy = p_.y[i] - p_.y[j], dz = p_.z[i] - p_.z[j];
  const double ri = p_.radius[i], rj = p_.radius[j];
  const double d2 = dx * dx + dy * dy + dz * dz;
  uint8_t& held = nl_->held()[k];
  const double reach_max = ri + rj + nl_->range();        // no pair interacts beyond this
  bool apart = d2 >= reach_max * reach_max || d2 <= 0.0;  // most listed pairs end here
  const PairParameters* pp = nullptr;
  if (!apart) {
    pp = &mat_.pair(p_.species[i], p_.species[j]);
    double reach = ri + rj;
    if (pp->surface_energy > 0.0) reach -= JkrNormal::cutoffOverlap(*pp, ri * rj / (ri + rj));
    apart = d2 >= reach * reach ||
            (topo_.clump_of_[i] >= 0 && topo_.clump_of_[i] == topo_.clump_of_[j]);  // or one body
  }
  if (apart) {
    if (held) {
      nl_->shear(k).setZero();  // apart: the history goes
      held = 0;
    }
    return false;
  }
  held = 1;
  const Vec3 d(dx, dy, dz);
  const double dist = std::sqrt(d2);
  ContactInput c;
  c.normal = d / dist;
  c.overlap = ri + rj - dist;
  c.r_eff = ri * rj / (ri + rj);
  c.m_eff = p_.mass[i] * p_.mass[j] / (p_.mass[i] + p_.mass[j]);
  const Vec3 wi = p_.spin(i), wj = p_.spin(j);
  c.v_rel = p_.velocity(i) - p_.velocity(j) + wi.cross(-ri * c.normal) - wj.cross(rj * c.normal);
  const ContactForce cf = hertzMindlin(*pp, c, dt_, nl_->shear(k));
  f = cf.force;
  ti = (-ri * c.normal).cross(cf.tangential) +
       ConstantTorqueRolling::torque(*pp, cf.normal_load, ri, wi);
  tj = (rj * c.normal).cross(-cf.tangential) +
       ConstantTorqueRolling::torque(*pp, cf.normal_load, rj, wj);
  return true;
}

void Simulation::wallForce(uint32_t i, size_t w, StepStats& s) {
  const PlaneWall& wall = walls_[w];
  const double r = p_.radius[i];
  const double dist = (p_.x[i] - wall.point.x()) * wall.normal.x() +
                      (p_.y[i] - wall.point.y()) * wall.normal.y() +
                      (p_.z[i] - wall.point.z()) * wall.normal.z();
  const double overlap = r - dist;
  const size_t slot = i * walls_.size() + w;
  Vec3& xi = wall_shear_[slot];
  if (overlap <= 0.0) {
    if (wall_held_[slot]) {
      xi.setZero();
      wall_held_[slot] = 0;
    }
    return;
  }
  wall_held_[slot] = 1;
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
  p_.addTorque(i, ConstantTorqueRolling::torque(pp, f.normal_load, r, wi));
  ++s.contacts;
}

void Simulation::preparePartition() {
  ForcePartition& fp = part_;
  const int T = std::max(1, omp_get_max_threads());
  if (fp.built_for == nl_->builds() && fp.threads == T &&
      fp.bound.size() == static_cast<size_t>(T) + 1 && fp.bound.back() == p_.size()) {
    prepareWallCandidates();
    return;
  }
  fp.wall_geometry.clear();  // the candidates follow the new list
  const size_t n = p_.size();
  const auto& pairs = nl_->pairs();
  fp.built_for = nl_->builds();
  fp.threads = T;
  fp.bound.assign(T + 1, 0);
  fp.block.assign(T + 1, 0);
  // Split the pairs evenly (each thread's i range holds about as many pairs).
  for (int t = 1; t < T; ++t) {
    const size_t k = pairs.size() * static_cast<size_t>(t) / T;
    fp.bound[t] = k < pairs.size() ? pairs[k].first : static_cast<uint32_t>(n);
    fp.bound[t] = std::max(fp.bound[t], fp.bound[t - 1]);
  }
  fp.bound[T] = static_cast<uint32_t>(n);
  for (int t = 0; t <= T; ++t) fp.block[t] = t == T ? pairs.size() : nl_->firstPairOf(fp.bound[t]);
  auto owner = [&](uint32_t i) {
    return static_cast<int>(std::upper_bound(fp.bound.begin(), fp.bound.end(), i) -
                            fp.bound.begin()) -
           1;
  };
  fp.cross.clear();
  fp.cross_block.assign(T + 1, 0);
  std::vector<std::vector<std::pair<uint32_t, uint32_t>>> lower(T);
  for (int t = 0; t < T; ++t) {
    fp.cross_block[t] = fp.cross.size();
    for (size_t k = fp.block[t]; k < fp.block[t + 1]; ++k) {
      if (pairs[k].second < fp.bound[t + 1]) continue;
      lower[owner(pairs[k].second)].emplace_back(pairs[k].second,
                                                 static_cast<uint32_t>(fp.cross.size()));
      fp.cross.push_back(static_cast<uint32_t>(k));
    }
  }
  fp.cross_block[T] = fp.cross.size();
  fp.lower.clear();
  fp.lower_block.assign(T + 1, 0);
  for (int t = 0; t < T; ++t) {
    std::sort(lower[t].begin(), lower[t].end());  // by j, then slot (= ascending pair index)
    fp.lower_block[t] = fp.lower.size();
    fp.lower.insert(fp.lower.end(), lower[t].begin(), lower[t].end());
  }
  fp.lower_block[T] = fp.lower.size();
  fp.out.assign(9 * fp.cross.size(), 0.0);
  prepareWallCandidates();
}

void Simulation::prepareWallCandidates() {
  ForcePartition& fp = part_;
  std::vector<double> geometry;
  for (const auto& w : walls_) {
    for (int q = 0; q < 3; ++q) geometry.push_back(w.point[q]);
    for (int q = 0; q < 3; ++q) geometry.push_back(w.normal[q]);
  }
  if (!fp.wall_geometry.empty() && geometry == fp.wall_geometry) return;
  if (walls_.empty() && fp.wall_block.size() == fp.bound.size()) return;
  fp.wall_geometry = geometry;
  fp.walls.clear();
  const size_t nw = walls_.size();
  const double reach = nl_->skin();  // > the skin / 2 a particle may move before a rebuild
  for (uint32_t i = 0; i < p_.size(); ++i) {
    for (size_t w = 0; w < nw; ++w) {
      const PlaneWall& wall = walls_[w];
      const double dist = (p_.position(i) - wall.point).dot(wall.normal);
      if (dist < p_.radius[i] + reach && !region_.frozen_[i]) {
        fp.walls.emplace_back(i, static_cast<uint32_t>(w));
      } else if (wall_held_[i * nw + w]) {
        wall_shear_[i * nw + w].setZero();  // out of reach: its contact has ended
        wall_held_[i * nw + w] = 0;
      }
    }
  }
  fp.wall_block.assign(fp.bound.size(), 0);
  for (size_t t = 0; t < fp.bound.size(); ++t) {
    fp.wall_block[t] =
        static_cast<size_t>(std::lower_bound(fp.walls.begin(), fp.walls.end(),
                                             std::make_pair(fp.bound[t], uint32_t{0})) -
                            fp.walls.begin());
  }
}

long Simulation::wallsOfRange(int t) {
  StepStats local;
  for (size_t a = part_.wall_block[t]; a < part_.wall_block[t + 1]; ++a) {
    wallForce(part_.walls[a].first, part_.walls[a].second, local);
  }
  return local.contacts;
}

long Simulation::forcesOfRange(int t, bool walls) {
  const ForcePartition& fp = part_;
  const auto& pairs = nl_->pairs();
  const Vec3 g = opt_.gravity;
  long contacts = 0;
  for (uint32_t i = fp.bound[t]; i < fp.bound[t + 1]; ++i) {
    p_.fx[i] = p_.mass[i] * g.x();
    p_.fy[i] = p_.mass[i] * g.y();
    p_.fz[i] = p_.mass[i] * g.z();
    p_.tx[i] = p_.ty[i] = p_.tz[i] = 0.0;
  }
  for (size_t a = fp.lower_block[t]; a < fp.lower_block[t + 1]; ++a) {
    const uint32_t j = fp.lower[a].first;
    const double* o = fp.out.data() + 9 * static_cast<size_t>(fp.lower[a].second);
    p_.fx[j] += -o[0];
    p_.fy[j] += -o[1];
    p_.fz[j] += -o[2];
    p_.tx[j] += o[6];
    p_.ty[j] += o[7];
    p_.tz[j] += o[8];
  }
  size_t c = fp.cross_block[t];
  Vec3 f, ti, tj;
  for (size_t k = fp.block[t]; k < fp.block[t + 1]; ++k) {
    const uint32_t i = pairs[k].first, j = pairs[k].second;
    if (c < fp.cross_block[t + 1] && fp.cross[c] == k) {
      const double* o = fp.out.data() + 9 * c;
      p_.fx[i] += o[0];
      p_.fy[i] += o[1];
      p_.fz[i] += o[2];
      p_.tx[i] += o[3];
      p_.ty[i] += o[4];
      p_.tz[i] += o[5];
      ++c;
      continue;
    }
    if (!pairContact(k, f, ti, tj)) continue;
    ++contacts;
    p_.fx[i] += f.x();
    p_.fy[i] += f.y();
    p_.fz[i] += f.z();
    p_.tx[i] += ti.x();
    p_.ty[i] += ti.y();
    p_.tz[i] += ti.z();
    p_.fx[j] += -f.x();
    p_.fy[j] += -f.y();
    p_.fz[j] += -f.z();
    p_.tx[j] += tj.x();
    p_.ty[j] += tj.y();
    p_.tz[j] += tj.z();
  }
  if (walls) contacts += wallsOfRange(t);
  return contacts;
}

void Simulation::computeForces(StepStats& s) {
  const size_t n = p_.size();
  topo_.clump_of_.resize(n, -1);
  sizeHistory();
  preparePartition();
  // Every particle sums gravity, then its pair forces in ascending pair order, then bonds,
  // walls and tools: the same sum whatever the thread count or the last rebuild.
  const long ncross = static_cast<long>(part_.cross.size());
  long contacts = 0;
#pragma omp parallel for schedule(static) reduction(+ : contacts)
  for (long c = 0; c < ncross; ++c) {
    Vec3 f, ti, tj;
    double* o = part_.out.data() + 9 * c;
    if (pairContact(part_.cross[static_cast<size_t>(c)], f, ti, tj)) {
      ++contacts;
      for (int q = 0; q < 3; ++q) {
        o[q] = f[q];
        o[3 + q] = ti[q];
        o[6 + q] = tj[q];
      }
    } else {
      for (int q = 0; q < 9; ++q) o[q] = 0.0;
    }
  }
  const bool walls_with_pairs = topo_.bonds_.empty();  // bonds come between pairs and walls
  const int T = part_.threads;
#pragma omp parallel num_threads(T) reduction(+ : contacts)
  {
    const int nth = omp_get_num_threads(), me = omp_get_thread_num();
    for (int t = me; t < T; t += nth) contacts += forcesOfRange(t, walls_with_pairs);
  }
  for (auto& b : topo_.bonds_) bondForce(b);
  if (!walls_with_pairs) {
#pragma omp parallel num_threads(T) reduction(+ : contacts)
    {
      const int nth = omp_get_num_threads(), me = omp_get_thread_num();
      for (int t = me; t < T; t += nth) contacts += wallsOfRange(t);
    }
  }
  s.contacts += contacts;
  toolForces(s);
  // Clumps gather their members' forces and torques (members carry no own gravity).
  for (auto& c : topo_.clumps_) {
    c.force = c.mass * opt_.gravity;
    c.torque.setZero();
    for (uint32_t i : c.members) {
      const Vec3 f(p_.fx[i] - p_.mass[i] * opt_.gravity.x(),
                   p_.fy[i] - p_.mass[i] * opt_.gravity.y(),
                   p_.fz[i] - p_.mass[i] * opt_.gravity.z());
      c.force += f;
      c.torque += (p_.position(i) - c.x).cross(f) + Vec3(p_.tx[i], p_.ty[i], p_.tz[i]);
    }
  }
}

void Simulation::reportBlowUp(size_t i) const {
  const double v = std::sqrt(p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i] + p_.vz[i] * p_.vz[i]);
  std::ostringstream s;
  s << "blow-up at step " << step_ << " (t = " << t_ << " s): particle " << i << " (id "
    << (i < p_.id.size() ? p_.id[i] : i) << ", at " << p_.x[i] << ", " << p_.y[i] << ", " << p_.z[i]
    << " m) has speed " << v << " m/s (limit " << opt_.max_speed << "); reduce dt (now " << dt_
    << " s)";
  throw DemError(s.str());
}

StepStats Simulation::step() {
  // The step, in order (LIGGGHTS verlet.cpp): half kick and drift (with the largest
  // displacement since the last neighbour build), neighbour rebuild when a particle moved
  // more than half the skin (every reorder_every steps with the particles sorted by cell
  // first, LIGGGHTS atom_modify sort), forces, second half kick, blow-up check.
  StepStats s;
  const double moved2 = kickDrift();
  retireLeavers();
  const ActiveRegionOptions& ar = opt_.active_region;
  if (ar.enabled && ar.update_every > 0 && step_ % ar.update_every == 0 && updateActiveRegion()) {
    buildNeighbors();  // at fixed step numbers (like the sorting below), when the set changed
    s.rebuilt = true;
  }
  if (opt_.reorder_every > 0 && step_ > 0 && step_ % opt_.reorder_every == 0) {
    reorderByCell();  // at fixed step numbers, so a restart reorders where the run did
    s.rebuilt = true;
  } else if (rebuild_pending_ || moved2 > 0.25 * nl_->skin() * nl_->skin()) {
    buildNeighbors();
    s.rebuilt = true;
  }
  computeForces(s);
  const long bad = finalKick();
  t_ += dt_;
  ++step_;
  if (bad >= 0) reportBlowUp(static_cast<size_t>(bad));
  return s;
}

void Simulation::run(long steps) {
  for (long k = 0; k < steps; ++k) step();
}

}  // namespace dem
}  // namespace agri_machine_stack
