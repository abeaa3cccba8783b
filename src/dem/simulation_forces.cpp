// The force parts of the step (Simulation::computeForces runs them in this order): particle
// pairs in thread ranges, bonds, walls and tools. Every particle's sum runs in the same order
// on any thread count. ROS-free.
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "agri_machine_stack/dem/simulation.hpp"
#include "agri_machine_stack/dem/wall_kernel.hpp"

namespace agri_machine_stack {
namespace dem {

void packPairData(const Particles& p, std::vector<PairPosition>& pos,
                  std::vector<PairMotion>& motion) {
  const long n = static_cast<long>(p.size());
  pos.resize(p.size());
  motion.resize(p.size());
  PairPosition* __restrict a = pos.data();
  PairMotion* __restrict b = motion.data();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    a[i] = {p.x[i], p.y[i], p.z[i], p.radius[i]};
    b[i] = {p.vx[i], p.vy[i], p.vz[i], p.wx[i], p.wy[i], p.wz[i], p.mass[i], 0.0};
  }
}

void Simulation::toolForces(StepStats& s) {
  // Each particle's contact is its own (in parallel, in chunks of a fixed size); the tool's
  // sums are then added in particle order, so they are the same on any thread count.
  constexpr size_t kChunk = 2048;
  const size_t n = p_.size(), chunks = (n + kChunk - 1) / kChunk;
  tool_hits_.resize(chunks);
  for (size_t k = 0; k < tools_.size(); ++k) {
    ToolMesh& tool = *tools_[k];
    tool.force.setZero();
    tool.torque.setZero();
    for (auto& f : tool.part_force) f.setZero();
    for (auto& t : tool.part_torque) t.setZero();
    Vec3 lo, hi;
    tool.worldBounds(lo, hi);
    const size_t nt = tools_.size();
#pragma omp parallel for schedule(static)
    for (long c = 0; c < static_cast<long>(chunks); ++c) {
      std::vector<ToolHit>& hits = tool_hits_[static_cast<size_t>(c)];
      hits.clear();
      const size_t end = std::min(n, (static_cast<size_t>(c) + 1) * kChunk);
      for (size_t i = static_cast<size_t>(c) * kChunk; i < end; ++i) {
        if (region_.frozen_[i]) continue;  // the window holds the tools: frozen ones are far
        const double r = p_.radius[i];
        const Vec3 x = p_.position(i);
        if ((x.array() < lo.array() - r).any() || (x.array() > hi.array() + r).any()) continue;
        Vec3 nrm, point;
        double overlap = 0.0;
        int part = 0;
        Vec3& xi = tool_shear_[i * nt + k];
        if (!tool.contact(x, r, nrm, overlap, point, &part)) {
          xi.setZero();  // the contact ended: its history goes
          continue;
        }
        ContactInput in;
        in.normal = nrm;
        in.overlap = overlap;
        in.r_eff = r;
        in.m_eff = p_.mass[i];
        const Vec3 w = p_.spin(i);
        in.v_rel = p_.velocity(i) + w.cross(-r * nrm) - tool.velocityAt(point);
        const PairParameters& pp = mat_.pair(p_.species[i], tool.species());
        const ContactForce f = hertzMindlin(pp, in, dt_, xi);
        p_.addForce(i, f.force);
        p_.addTorque(i, (-r * nrm).cross(f.tangential));
        p_.addTorque(i, ConstantTorqueRolling::torque(pp, f.normal_load, r, w));
        hits.push_back({f.force, point, part});
      }
    }
    for (const auto& hits : tool_hits_) {
      for (const ToolHit& h : hits) {
        const Vec3 arm = h.point - tool.axis_point;
        tool.force -= h.force;
        tool.torque += arm.cross(-h.force);
        tool.part_force[static_cast<size_t>(h.part)] -= h.force;
        tool.part_torque[static_cast<size_t>(h.part)] += arm.cross(-h.force);
        ++s.contacts;
      }
    }
  }
}

void Simulation::bondForces() {
  // Each bond's update is its own (in parallel); the forces are then added in bond order, so
  // every particle's sum is the same on any thread count.
  // A bond's ends, its state and its cylinder are three arrays (topology.hpp): the step reads
  // 8 + 72 + 24 bytes a bond and writes back its 72-byte state; its constants are made here.
  // It runs over the intact bonds only (Topology::intactBonds), listed anew at the first
  // neighbour build after bonds broke. A broken bond added nothing to any sum, so leaving it
  // out changes no bit.
  if (topo_.ends_.empty()) return;
  if (bonds_broke_ && bonds_listed_at_ != nl_->builds()) {
    topo_.noteBroken();
    bonds_broke_ = false;
  }
  const Topology::IntactBonds& intact = topo_.intactBonds(p_.size());
  bonds_listed_at_ = nl_->builds();
  const uint32_t* __restrict live = intact.bonds.data();
  const BondEnds* __restrict ends = topo_.ends_.data();
  BondState* __restrict states = topo_.states_.data();
  const Topology::BondShape* __restrict shapes = topo_.shapes_.data();
  const BondParameters* __restrict params = topo_.params_.data();
  const long nb = static_cast<long>(intact.bonds.size());
  bond_out_.resize(static_cast<size_t>(nb));
  const PairPosition* __restrict pos = pair_pos_.data();
  const PairMotion* __restrict motion = pair_motion_.data();
  const double dt = dt_;
  // j's rows are far from i's (i's come in order): ask for them a few bonds ahead.
  constexpr long kAhead = 8;
  long broke = 0;
#pragma omp parallel for schedule(static) reduction(+ : broke)
  for (long r = 0; r < nb; ++r) {
    if (r + kAhead < nb) {
      const uint32_t ja = ends[live[r + kAhead]].j;
      __builtin_prefetch(pos + ja);
      __builtin_prefetch(motion + ja);
    }
    const uint32_t q = live[r];
    const BondEnds b = ends[q];
    BondState& st = states[q];
    BondLoad& out = bond_out_[static_cast<size_t>(r)];
    out.active = false;
    if (st.broken) continue;
    const PairPosition &a = pos[b.i], &c = pos[b.j];
    const Vec3 d(a.x - c.x, a.y - c.y, a.z - c.z);
    const double dist2 = d.squaredNorm();
    if (!(dist2 > 0.0)) continue;
    const Vec3 n = d * (1.0 / std::sqrt(dist2));
    const PairMotion &mi = motion[b.i], &mj = motion[b.j];
    const Vec3 wi(mi.wx, mi.wy, mi.wz), wj(mj.wx, mj.wy, mj.wz);
    BondKinematics k;
    k.normal = n;
    // v_i - v_j + w_i x (-r_i n) - w_j x (r_j n) = v_i - v_j - (r_i w_i + r_j w_j) x n
    k.v_rel = Vec3(mi.vx - mj.vx, mi.vy - mj.vy, mi.vz - mj.vz) - (a.r * wi + c.r * wj).cross(n);
    k.w_rel = wi - wj;
    const Topology::BondShape& sh = shapes[q];
    if (!updateBond(BondConstants::make(params[sh.params], sh.rb, sh.polar), st, k, dt)) {
      ++broke;
      continue;
    }
    const Vec3 m = st.twist_moment * n + st.bend_moment;
    out.active = true;
    out.force = st.normal_force * n + st.shear_force;
    out.torque_i = (-a.r * n).cross(st.shear_force) + m;
    out.torque_j = (c.r * n).cross(-st.shear_force) - m;
  }
  bonds_broke_ = bonds_broke_ || broke > 0;
  // Each particle gathers its bonds' loads in bond order: the same sums, in the same order,
  // as adding them bond by bond, on any thread count.
  const BondLoad* __restrict loads = bond_out_.data();
  const long n = static_cast<long>(p_.size());
  const uint32_t* __restrict list = intact.list.data();
  const uint32_t n_list = static_cast<uint32_t>(intact.list.size());
  // The loads of a particle's bonds lie all over the array (a bond is stored once, for both
  // its ends): ask for the one a few entries ahead while this one is added.
  constexpr uint32_t kAheadLoads = 8;
#pragma omp parallel for schedule(static)
  for (long k = 0; k < n; ++k) {
    const size_t i = static_cast<size_t>(k);
    for (uint32_t e = intact.start[i]; e < intact.start[i + 1]; ++e) {
      if (e + kAheadLoads < n_list) {
        const char* ahead = reinterpret_cast<const char*>(loads + (list[e + kAheadLoads] >> 1));
        __builtin_prefetch(ahead);  // a load is 80 bytes: both its cache lines
        __builtin_prefetch(ahead + sizeof(BondLoad) - 1);
      }
      const BondLoad& out = loads[list[e] >> 1];
      if (!out.active) continue;
      if ((list[e] & 1u) == 0) {
        p_.addForce(i, out.force);
        p_.addTorque(i, out.torque_i);
      } else {
        p_.addForce(i, -out.force);
        p_.addTorque(i, out.torque_j);
      }
    }
  }
}

PairKernel Simulation::pairKernel() {
  PairKernel k;
  k.pos = pair_pos_.data();
  k.motion = pair_motion_.data();
  k.species = p_.species.data();
  k.clump_of = topo_.clump_of_.data();
  k.table = mat_.pairTable();
  k.n_species = mat_.count();
  k.shear = nl_->shearData();
  k.held = nl_->held().data();
  k.dt = dt_;
  k.range = nl_->range();
  return k;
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
  // The candidates near a wall (prepareWallCandidates), from the pair loop's packed copies,
  // in two passes over each chunk as the pair loop: the overlaps (without a branch), then the
  // touching ones in lanes (PairBatch), their loads added in candidate order. A wall with
  // JKR cohesion is computed on its own, in its place.
  const PairPosition* __restrict pos = pair_pos_.data();
  const PairMotion* __restrict motion = pair_motion_.data();
  const int32_t* __restrict species = p_.species.data();
  double* __restrict fx = p_.fx.data();
  double* __restrict fy = p_.fy.data();
  double* __restrict fz = p_.fz.data();
  double* __restrict tx = p_.tx.data();
  double* __restrict ty = p_.ty.data();
  double* __restrict tz = p_.tz.data();
  Vec3* __restrict shear = wall_shear_.data();
  uint8_t* __restrict held = wall_held_.data();
  const PlaneWall* walls = walls_.data();
  const std::pair<uint32_t, uint32_t>* cand = part_.walls.data();
  const size_t nw = walls_.size();
  const double dt = dt_;
  constexpr size_t kChunk = 256;
  constexpr int kLanes = PairBatch::kLanes;
  uint32_t kept[kChunk];
  double overlap_of[kChunk];
  PairBatch batch;
  // One batch's entries, in candidate order: a lane of the batch, or a contact computed on
  // its own (JKR).
  struct Entry {
    size_t slot;
    uint32_t i;
    int lane;  ///< -1: on its own
  };
  constexpr int kEntries = 2 * kLanes;
  Entry entry[kEntries];
  Vec3 alone_f[kEntries], alone_t[kEntries];
  long contacts = 0;
  for (size_t a0 = part_.wall_block[t]; a0 < part_.wall_block[t + 1]; a0 += kChunk) {
    const size_t a1 = std::min(part_.wall_block[t + 1], a0 + kChunk);
    size_t m = 0;
    for (size_t a = a0; a < a1; ++a) {
      const PairPosition& q = pos[cand[a].first];
      const PlaneWall& wall = walls[cand[a].second];
      const double dist = (q.x - wall.point.x()) * wall.normal.x() +
                          (q.y - wall.point.y()) * wall.normal.y() +
                          (q.z - wall.point.z()) * wall.normal.z();
      const double overlap = q.r - dist;
      const bool touching = !(overlap <= 0.0);
      kept[m] = static_cast<uint32_t>(a - a0);
      overlap_of[m] = overlap;
      m += touching;
      const size_t slot = cand[a].first * nw + cand[a].second;
      if (held[slot] & !touching) {
        shear[slot].setZero();
        held[slot] = 0;
      }
    }
    contacts += static_cast<long>(m);
    for (size_t e = 0; e < m;) {
      int lanes = 0, entries = 0;
      for (; e < m && lanes < kLanes && entries < kEntries; ++e, ++entries) {
        Entry& en = entry[entries];
        const std::pair<uint32_t, uint32_t>& cw = cand[a0 + kept[e]];
        en.i = cw.first;
        const PlaneWall& wall = walls[cw.second];
        en.slot = en.i * nw + cw.second;
        held[en.slot] = 1;
        const PairParameters& pp = mat_.pair(species[en.i], wall.species);
        if (pp.surface_energy > 0.0) {
          en.lane = -1;
          wallContact(pp, wall.normal, wall.velocity, pos[en.i], motion[en.i], overlap_of[e], dt,
                      shear[en.slot], alone_f[entries], alone_t[entries]);
        } else {
          en.lane = lanes;
          gatherWall(batch, lanes++, pp, wall.normal, wall.velocity, pos[en.i], motion[en.i],
                     overlap_of[e], shear[en.slot]);
        }
      }
      computePairBatch(batch, lanes, dt);
      for (int q = 0; q < entries; ++q) {
        const Entry& en = entry[q];
        const int l = en.lane;
        Vec3 f, torque;
        if (l >= 0) {
          shear[en.slot] = Vec3(batch.xix[l], batch.xiy[l], batch.xiz[l]);
          f = Vec3(batch.fx[l], batch.fy[l], batch.fz[l]);
          torque = Vec3(batch.tix[l], batch.tiy[l], batch.tiz[l]);
        } else {
          f = alone_f[q];
          torque = alone_t[q];
        }
        fx[en.i] += f.x();
        fy[en.i] += f.y();
        fz[en.i] += f.z();
        tx[en.i] += torque.x();
        ty[en.i] += torque.y();
        tz[en.i] += torque.z();
      }
    }
  }
  return contacts;
}

long Simulation::forcesOfRange(int t) {
  const ForcePartition& fp = part_;
  const std::pair<uint32_t, uint32_t>* pairs = nl_->pairs().data();
  const PairKernel kernel = pairKernel();
  // The sums go into one packed row per particle (a cache line, where the six arrays would
  // need six), and into the particle arrays at the end.
  PairLoad* __restrict load = pair_load_.data();
  const double* __restrict mass = p_.mass.data();
  const double gx = opt_.gravity.x(), gy = opt_.gravity.y(), gz = opt_.gravity.z();
  long contacts = 0;
  for (uint32_t i = fp.bound[t]; i < fp.bound[t + 1]; ++i) {
    load[i] = {mass[i] * gx, mass[i] * gy, mass[i] * gz, 0.0, 0.0, 0.0, 0.0, 0.0};
  }
  for (size_t a = fp.lower_block[t]; a < fp.lower_block[t + 1]; ++a) {
    PairLoad& l = load[fp.lower[a].first];
    const double* o = fp.out.data() + 9 * static_cast<size_t>(fp.lower[a].second);
    l.fx += -o[0];
    l.fy += -o[1];
    l.fz += -o[2];
    l.tx += o[6];
    l.ty += o[7];
    l.tz += o[8];
  }
  // Two passes over each chunk of pairs (LIGGGHTS' pair loop does one): first the distance
  // test, keeping the pairs in reach (about half) and the cross slots in pair order; then the
  // contacts, without a branch that goes either way at random. A chunk's list stays in L1.
  constexpr size_t kChunk = 512;
  uint32_t nk[kChunk + 1];
  double nd[kChunk + 1];
  uint8_t* __restrict held = kernel.held;
  size_t c = fp.cross_block[t];
  const size_t c_end = fp.cross_block[t + 1];
  size_t next_cross = c < c_end ? fp.cross[c] : static_cast<size_t>(-1);
  size_t oc = c;  // the cross slot the contacts pass reads next
  Vec3 f, ti, tj;
  // One batch's entries, in pair order: a cross slot, a lane of the batch, or a pair computed
  // on its own (JKR).
  struct Entry {
    enum Kind : uint8_t { kCross, kLane, kAlone } kind;
    uint32_t i, j, k, slot;
  };
  constexpr int kEntries = 2 * PairBatch::kLanes;
  Entry entry[kEntries];
  PairBatch batch;
  Vec3 alone_f[kEntries], alone_ti[kEntries], alone_tj[kEntries];
  const size_t k_end = fp.block[t + 1];
  for (size_t k0 = fp.block[t]; k0 < k_end; k0 += kChunk) {
    const size_t k1 = std::min(k_end, k0 + kChunk);
    size_t m = 0;
    for (size_t k = k0; k < k1; ++k) {
      if (k == next_cross) {
        nk[m] = static_cast<uint32_t>(k);
        nd[m++] = -1.0;  // a cross slot: its forces are in fp.out
        ++c;
        next_cross = c < c_end ? fp.cross[c] : static_cast<size_t>(-1);
        continue;
      }
      // Branch-free: each pair is written and kept when in reach; one whose history is held
      // and that is now out of reach (rare) lets it go.
      double d2;
      const uint32_t j = pairs[k].second;
      const bool in_reach = kernel.inReach(pairs[k].first, j, d2);
      nk[m] = static_cast<uint32_t>(k);
      nd[m] = d2;
      m += in_reach;
      // j's motion and sums are read by the contacts pass below: ask for them now, so they
      // arrive while the distance test goes on (i's rows are read in order).
      __builtin_prefetch(kernel.motion + j);
      __builtin_prefetch(load + j, 1);
      if (held[k] & !in_reach) kernel.forget(k);
    }
    // The contacts in lanes (PairBatch): each batch gathers up to kLanes plain-Hertz
    // contacts, computes them together, and adds every entry's loads in pair order. A cross
    // slot adds what the cross pass computed; a JKR pair is computed on its own.
    size_t e = 0;
    while (e < m) {
      int lanes = 0, entries = 0;
      for (; e < m && lanes < PairBatch::kLanes && entries < kEntries; ++e) {
        const size_t k = nk[e];
        const uint32_t i = pairs[k].first, j = pairs[k].second;
        Entry& en = entry[entries];
        en.i = i;
        en.j = j;
        if (nd[e] < 0.0) {
          en.kind = Entry::kCross;
          en.slot = static_cast<uint32_t>(oc++);
          ++entries;
          continue;
        }
        const PairParameters& pp = kernel.params(i, j);
        if (!kernel.touches(k, i, j, nd[e], pp)) continue;
        ++contacts;
        en.k = static_cast<uint32_t>(k);
        if (pp.surface_energy > 0.0) {
          en.kind = Entry::kAlone;
          en.slot = static_cast<uint32_t>(entries);
          kernel.compute(k, i, j, nd[e], pp, alone_f[entries], alone_ti[entries],
                         alone_tj[entries]);
        } else {
          en.kind = Entry::kLane;
          en.slot = static_cast<uint32_t>(lanes);
          kernel.gather(batch, lanes++, k, i, j, nd[e], pp);
        }
        ++entries;
      }
      computePairBatch(batch, lanes, kernel.dt);
      for (int q = 0; q < entries; ++q) {
        const Entry& en = entry[q];
        PairLoad& li = load[en.i];
        if (en.kind == Entry::kCross) {
          const double* o = fp.out.data() + 9 * static_cast<size_t>(en.slot);
          li.fx += o[0];
          li.fy += o[1];
          li.fz += o[2];
          li.tx += o[3];
          li.ty += o[4];
          li.tz += o[5];
          continue;
        }
        if (en.kind == Entry::kLane) {
          const int l = static_cast<int>(en.slot);
          kernel.shear[en.k] = Vec3(batch.xix[l], batch.xiy[l], batch.xiz[l]);
          f = Vec3(batch.fx[l], batch.fy[l], batch.fz[l]);
          ti = Vec3(batch.tix[l], batch.tiy[l], batch.tiz[l]);
          tj = Vec3(batch.tjx[l], batch.tjy[l], batch.tjz[l]);
        } else {
          f = alone_f[en.slot];
          ti = alone_ti[en.slot];
          tj = alone_tj[en.slot];
        }
        PairLoad& lj = load[en.j];
        li.fx += f.x();
        li.fy += f.y();
        li.fz += f.z();
        li.tx += ti.x();
        li.ty += ti.y();
        li.tz += ti.z();
        lj.fx += -f.x();
        lj.fy += -f.y();
        lj.fz += -f.z();
        lj.tx += tj.x();
        lj.ty += tj.y();
        lj.tz += tj.z();
      }
    }
  }
  for (uint32_t i = fp.bound[t]; i < fp.bound[t + 1]; ++i) {
    const PairLoad& l = load[i];
    p_.fx[i] = l.fx;
    p_.fy[i] = l.fy;
    p_.fz[i] = l.fz;
    p_.tx[i] = l.tx;
    p_.ty[i] = l.ty;
    p_.tz[i] = l.tz;
  }
  return contacts;
}

}  // namespace dem
}  // namespace agri_machine_stack
