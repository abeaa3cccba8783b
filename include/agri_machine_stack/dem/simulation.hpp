// The DEM time step, written out in one function (LIGGGHTS verlet.cpp, MercuryDPM
// computeOneTimeStep): velocity-Verlet half kick and drift, neighbour check, forces
// (gravity, particle pairs, walls), second half kick, blow-up check. ROS-free.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "agri_machine_stack/dem/active_region.hpp"
#include "agri_machine_stack/dem/clump.hpp"
#include "agri_machine_stack/dem/contact_models.hpp"
#include "agri_machine_stack/dem/lost_particles.hpp"
#include "agri_machine_stack/dem/neighbor_list.hpp"
#include "agri_machine_stack/dem/pair_kernel.hpp"
#include "agri_machine_stack/dem/parallel_bond.hpp"
#include "agri_machine_stack/dem/particles.hpp"
#include "agri_machine_stack/dem/species.hpp"
#include "agri_machine_stack/dem/tool_mesh.hpp"
#include "agri_machine_stack/dem/topology.hpp"

namespace agri_machine_stack {
namespace dem {

/// An infinite plane wall (bin floor and sides): particles on the side `normal` points to.
struct PlaneWall {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  int species = 0;
  Vec3 velocity = Vec3::Zero();
};

struct SimulationOptions {
  double dt = 0.0;  ///< s; 0: rayleigh_fraction of the smallest Rayleigh time
  double rayleigh_fraction = 0.2;
  double skin = 0.0;  ///< m; 0: 0.5 x the smallest radius
  Vec3 gravity = Vec3(0, 0, -9.81);
  double max_speed = 100.0;   ///< m/s; faster means a blow-up
  long reorder_every = 1000;  ///< steps between sorting the particles by cell (locality); 0: never
  ActiveRegionOptions active_region;
  bool profile = false;  ///< time the step's phases (StepProfile); a few clock reads per step
};

/// Where the steps' time went (s of wall time, summed since the start or the last reset),
/// when SimulationOptions::profile is on.
struct StepProfile {
  double integration = 0.0;  ///< the half kicks and the drift, clumps included
  double neighbours = 0.0;   ///< list builds, sorting, the active region, lost particles
  double pairs = 0.0;        ///< particle-particle contacts
  double bonds = 0.0;
  double walls = 0.0;
  double tools = 0.0;
  long steps = 0;
  double total() const { return integration + neighbours + pairs + bonds + walls + tools; }
};

struct StepStats {
  long contacts = 0;
  bool rebuilt = false;
};

/// A clump's motion, as a checkpoint keeps it.
struct ClumpMotion {
  Vec3 x = Vec3::Zero(), v = Vec3::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Vec3 angular_momentum = Vec3::Zero(), force = Vec3::Zero(), torque = Vec3::Zero();
};

class Simulation {
 public:
  /// The material table is finalised here. Throws DemError for bad options.
  Simulation(MaterialTable materials, const SimulationOptions& opt);

  Particles& particles() { return p_; }
  const Particles& particles() const { return p_; }
  void addWall(const PlaneWall& w);
  const std::vector<PlaneWall>& walls() const { return walls_; }
  /// Moves wall k to pass through `point`, moving at `velocity` (m/s) from now on. Throws
  /// DemError for a wall that does not exist.
  void moveWall(size_t k, const Vec3& point, const Vec3& velocity);
  /// Keeps the first n walls and removes the others from a running simulation: every wall
  /// contact starts afresh, without tangential history.
  void keepWalls(size_t n);

  /// Adds a rigid clump of spheres (a straw): member particles are created at the given
  /// world centres; mass and inertia come from the union of the spheres. Member particles
  /// carry the clump's mass for their contacts. Returns the clump index.
  size_t addClump(const std::vector<Vec3>& centres, const std::vector<double>& radii,
                  double density, int species, const Vec3& v = Vec3::Zero(),
                  const Vec3& omega = Vec3::Zero());
  const std::vector<Clump>& clumps() const { return topo_.clumps(); }
  /// Holds clump k: from now on it moves at `velocity` (m/s) without turning, whatever the
  /// forces on it, which are still summed into its force and torque (a soil test's grip).
  /// Throws DemError for a clump that does not exist.
  void holdClump(size_t k, const Vec3& velocity);

  /// Adds a free sphere while the run goes on (a seed dropped into the bin): the next step
  /// rebuilds the neighbour list with it. Returns its index; its id is the count of particles
  /// before it. Throws DemError for an unknown species, r <= 0 or density <= 0.
  size_t addParticle(const Vec3& p, double r, double density, int species,
                     const Vec3& v = Vec3::Zero());
  /// Changes the time step from the next step on (velocity Verlet takes a new step between
  /// steps). Throws DemError for dt <= 0 or not finite.
  void setTimeStep(double dt);
  /// Changes the blow-up speed limit (options().max_speed) from the next step on: a bed
  /// builder lets poured particles fall faster than a pass allows. Throws DemError for v <= 0.
  void setMaxSpeed(double v);
  /// rayleigh_fraction (options) x the Rayleigh time of a sphere of `species` and `radius`.
  double rayleighStep(int species, double radius) const;

  /// The region particles may be in: a particle or a whole clump that leaves it is lost,
  /// checked every step (lost_particles.hpp). Throws DemError when lo is not below hi.
  void setDomain(const Vec3& lo, const Vec3& hi) { lost_.setDomain(lo, hi); }
  /// The particles lost so far: count, mass and per-particle flags.
  const LostParticles& lostParticles() const { return lost_; }

  /// Adds a kinematic tool; move it with ToolMesh::setMotion before each step.
  size_t addTool(std::shared_ptr<ToolMesh> tool);
  const std::vector<std::shared_ptr<ToolMesh>>& tools() const { return tools_; }

  /// Bonds i and j (EDEM bond formation). Throws DemError for unknown indices.
  void addBond(uint32_t i, uint32_t j, const BondParameters& p);
  /// Bonds every pair of the given species whose gap is below `gap` (m); returns the count.
  size_t bondTouching(int species, const BondParameters& p, double gap);
  /// Bonds every touching pair whose species pair the material table bonds
  /// (MaterialTable::setBond), each with its pair's parameters and gap; returns the count.
  size_t bondTouching();
  /// The clumps and bonds, with each particle's clump: broken bonds, clusters, bond periods.
  const Topology& topology() const { return topo_; }
  /// Bytes an intact bond takes in the step, on top of Topology::bytesPerBond(): its loads and
  /// its three entries in Topology::intactBonds (its index, and one for each end).
  static constexpr size_t bytesPerBondLoad() { return sizeof(BondLoad) + 3 * sizeof(uint32_t); }

  /// Call after adding particles: fixes dt and the skin and builds the neighbour list.
  void initialise();
  /// One step; throws DemError on a blow-up (NaN or a speed above max_speed), naming the
  /// particle, the step and the time.
  StepStats step();
  void run(long steps);

  double time() const { return t_; }
  long stepCount() const { return step_; }
  double dt() const { return dt_; }
  const MaterialTable& materials() const { return mat_; }
  const NeighborList& neighbors() const { return *nl_; }
  /// The phases' times (all zero unless options().profile).
  const StepProfile& profile() const { return profile_; }
  void resetProfile() { profile_ = StepProfile(); }

  /// Contact history (tangential displacement) keyed by pair, as checkpoints store it; walls
  /// use key (i, 2^31 + w), tools (i, 3 * 2^30 + t). Built from the flat arrays on demand.
  using History = std::unordered_map<uint64_t, Vec3>;
  History history() const;
  /// A saved state to continue from (a checkpoint's, or a bed poured in another simulation).
  struct SavedState {
    Particles particles;  ///< with forces, so the next half kick is the interrupted run's
    History history;
    double time = 0.0, dt = 0.0;
    long step = 0;
    std::vector<uint8_t> frozen;  ///< the moving active region's flags; empty for none
    /// Per bond of this simulation, in the saved run's particle order: its ends and state
    /// (both empty: the bonds keep theirs).
    std::vector<std::pair<uint32_t, uint32_t>> bond_ends;
    std::vector<BondState> bond_states;
    std::vector<ClumpMotion> clumps;  ///< per clump; empty: the clumps keep theirs
  };
  /// Continues from a saved state; builds the neighbour list from the positions. The saved
  /// run may have sorted its particles: clumps and bonds follow by id. Throws DemError when
  /// the state does not fit this simulation (counts, ids, bond ends, history pairs).
  void restore(SavedState s);
  /// Per particle: 1 while the moving active region freezes it (empty when never used).
  const std::vector<uint8_t>& frozen() const { return region_.frozen(); }
  size_t activeCount() const;
  const SimulationOptions& options() const { return opt_; }
  /// Sorts the particles by neighbour cell for memory locality (ids stay; clumps, bonds and
  /// contact histories follow). step() does it every options().reorder_every steps.
  void reorderByCell();
  /// Switches the moving active region on or off mid-run (e.g. after settling the bed).
  void setActiveRegion(const ActiveRegionOptions& a);

 private:
  /// First half kick and drift; returns the largest squared displacement since the last
  /// neighbour build (huge when the list does not match the particles).
  /// A half kick's arrays as plain pointers (none aliases another: kept in registers).
  struct Kick {
    double* __restrict vx;
    double* __restrict vy;
    double* __restrict vz;
    double* __restrict wx;
    double* __restrict wy;
    double* __restrict wz;
    const double* __restrict fx;
    const double* __restrict fy;
    const double* __restrict fz;
    const double* __restrict tx;
    const double* __restrict ty;
    const double* __restrict tz;
    const double* __restrict inv_mass;
    const double* __restrict inv_inertia;
    /// Half kick of particle i: v += a f, w += b T (a = dt / 2m, b = dt / 2I, or 0).
    void apply(size_t i, double a, double b) const {
      vx[i] += a * fx[i];
      vy[i] += a * fy[i];
      vz[i] += a * fz[i];
      wx[i] += b * tx[i];
      wy[i] += b * ty[i];
      wz[i] += b * tz[i];
    }
  };
  Kick kickArrays();
  double kickDrift();
  /// Second half kick; returns the first particle that blew up (NaN or too fast), or -1.
  long finalKick();
  void computeForces(StepStats& s);
  /// Force of pair k on i and the torques on i and j; false (and the history cleared) when
  /// the pair does not interact.
  PairKernel pairKernel();
  /// Gravity, then every pair force, of the particles of thread range t (see ForcePartition);
  /// walls too when `walls`. Returns the contacts.
  long forcesOfRange(int t);
  void preparePartition();
  void prepareWallCandidates();
  /// Range t's wall contacts (candidates only); returns the contacts.
  long wallsOfRange(int t);
  void makeNeighborList();
  /// Rebuilds the neighbour list (without pairs of two frozen particles).
  void buildNeighbors();
  /// Recomputes the frozen flags from the tools' positions (moving active region); true
  /// when any flag changed.
  bool updateActiveRegion();
  void applyHistory(const History& h);
  /// Moves the topology to new particle indices (Topology::remap) and marks moves_ stale.
  void remapTopology(const std::vector<uint32_t>& to_new);
  void bondForces();
  void toolForces(StepStats& s);
  /// Parks and freezes the particles and clumps outside the domain; true when any was.
  bool retireLeavers();
  void sizeHistory();
  [[noreturn]] void reportBlowUp(size_t i) const;

  MaterialTable mat_;
  SimulationOptions opt_;
  Particles p_;
  std::vector<PlaneWall> walls_;
  Topology topo_;
  std::vector<std::shared_ptr<ToolMesh>> tools_;
  std::unique_ptr<NeighborList> nl_;
  /// Pairs split for threads so that every particle sums its pair forces in ascending pair
  /// order whatever the thread count: thread t owns particles [bound[t], bound[t+1]) and
  /// the pairs whose i it owns; pairs whose j belongs to a later thread ("cross") are
  /// computed first into slots, and j adds them before its own pairs (they come first in
  /// its order), i when its turn comes. One thread: no cross pairs, no slots.
  struct ForcePartition {
    long built_for = -1;
    int threads = 0;
    std::vector<uint32_t> bound;
    std::vector<size_t> block;        ///< pair index bounds per thread
    std::vector<uint32_t> cross;      ///< cross pair indices, ascending
    std::vector<size_t> cross_block;  ///< bounds into cross per thread of i
    std::vector<std::pair<uint32_t, uint32_t>>
        lower;  ///< (j, slot), per thread of j, by j then slot
    std::vector<size_t> lower_block;
    std::vector<double> out;  ///< 9 doubles per cross slot
    /// Walls a particle can reach before the next rebuild (it moves < skin / 2): (i, w) by i.
    std::vector<std::pair<uint32_t, uint32_t>> walls;
    std::vector<size_t> wall_block;
    std::vector<double> wall_geometry;  ///< the walls the list was made for
  };
  ForcePartition part_;
  std::vector<Vec3> wall_shear_;    ///< [particle * walls + wall]
  std::vector<uint8_t> wall_held_;  ///< 1 while wall_shear_ may be non-zero
  ActiveRegion region_;             ///< per particle: frozen by the moving active region
  std::vector<double>
      moves_;  ///< per particle: 1 when integrated itself (free, not frozen), else 0
  bool rebuild_pending_ = false;
  LostParticles lost_;
  bool moves_dirty_ = true;  ///< clumps, frozen flags or the order changed
  void refreshMoves();
  std::vector<Vec3> tool_shear_;  ///< [particle * tools + tool]
  struct ToolHit {
    Vec3 force, point;  ///< on the particle, and where it touches the tool
    int part = 0;
  };
  std::vector<std::vector<ToolHit>> tool_hits_;  ///< per chunk of particles, this tool
  double dt_ = 0.0, t_ = 0.0;
  long step_ = 0;
  StepProfile profile_;
  std::vector<PairPosition> pair_pos_;  ///< the pair loop's packed copies, this step
  std::vector<PairMotion> pair_motion_;
  std::vector<PairLoad> pair_load_;  ///< the pair loop's sums, this step
  struct BondLoad {
    Vec3 force, torque_i, torque_j;  ///< on i (-force on j), this step
    bool active = false;
  };
  std::vector<BondLoad> bond_out_;  ///< per intact bond (Topology::intactBonds), this step
  bool bonds_broke_ = false;        ///< bonds broke since the intact ones were listed
  long bonds_listed_at_ = -1;       ///< the neighbour build they were listed at
  bool pair_data_packed_ = false;   ///< this step's drift wrote them, and nothing moved since
  /// Adds the time since the last call to `phase` (when profiling).
  void lap(double StepProfile::*phase);
  double lap_start_ = 0.0;
};

inline uint64_t pairKey(uint32_t i, uint32_t j) { return (static_cast<uint64_t>(i) << 32) | j; }

}  // namespace dem
}  // namespace agri_machine_stack
