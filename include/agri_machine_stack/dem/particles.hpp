// Hot particle data in flat arrays (structure of arrays), as LIGGGHTS' atom vectors.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace agri_machine_stack {
namespace dem {

using Vec3 = Eigen::Vector3d;

struct Particles {
  std::vector<double> x, y, z;     ///< position (m)
  std::vector<double> vx, vy, vz;  ///< velocity (m/s)
  std::vector<double> wx, wy, wz;  ///< angular velocity (rad/s)
  std::vector<double> fx, fy, fz;  ///< force (N), this step
  std::vector<double> tx, ty, tz;  ///< torque (N m), this step
  std::vector<double> radius, mass, inv_mass, inv_inertia;
  std::vector<int32_t> species;
  /// The index the particle was added with: stable when the arrays are reordered by cell,
  /// so per-particle data kept outside the engine is looked up by id.
  std::vector<uint32_t> id;

  size_t size() const { return x.size(); }
  /// Adds a solid sphere of the given density; returns its index.
  size_t add(const Vec3& p, double r, double density, int species_id, const Vec3& v = Vec3::Zero());
  Vec3 position(size_t i) const { return {x[i], y[i], z[i]}; }
  Vec3 velocity(size_t i) const { return {vx[i], vy[i], vz[i]}; }
  Vec3 spin(size_t i) const { return {wx[i], wy[i], wz[i]}; }
  void setVelocity(size_t i, const Vec3& v) {
    vx[i] = v.x();
    vy[i] = v.y();
    vz[i] = v.z();
  }
  void setSpin(size_t i, const Vec3& w) {
    wx[i] = w.x();
    wy[i] = w.y();
    wz[i] = w.z();
  }
  void addForce(size_t i, const Vec3& f) {
    fx[i] += f.x();
    fy[i] += f.y();
    fz[i] += f.z();
  }
  void addTorque(size_t i, const Vec3& t) {
    tx[i] += t.x();
    ty[i] += t.y();
    tz[i] += t.z();
  }
  /// Reorders every array: the new particle k is the old order[k]. `order` may name a subset
  /// (each index at most once): the particles it leaves out are dropped, their ids with them.
  void permute(const std::vector<uint32_t>& order);
  /// Bytes of particle state per particle (for the benchmarks' memory figure).
  static constexpr size_t bytesPerParticle() {
    return 19 * sizeof(double) + sizeof(int32_t) + sizeof(uint32_t);
  }
};

}  // namespace dem
}  // namespace agri_machine_stack
