// History of implement poses, from which the tip path (trochoid) of any blade over its last
// N revolutions is rebuilt at any resolution. ROS-free.
#pragma once

#include <Eigen/Geometry>
#include <deque>
#include <vector>

#include "agri_machine_stack/machine/machine_description.hpp"

namespace agri_machine_stack {
namespace blades {

class TrochoidTrail {
 public:
  explicit TrochoidTrail(double max_age = 10.0) : max_age_(max_age) {}

  /// Adds a pose at time t; a t older than the last one clears the history first.
  void add(double t, const Eigen::Isometry3d& odom_to_implement);
  void clear() { poses_.clear(); }
  bool empty() const { return poses_.empty(); }

  /// Implement pose at t, interpolated (linear position, slerp orientation) and clamped to
  /// the stored span. Requires !empty().
  Eigen::Isometry3d poseAt(double t) const;

  /// Tip positions (odom) of `blade` over the last `revolutions` turns ending at t_now, where
  /// the rotor has `angle_now` and turns at `rate` (rad/s). A standing rotor gives the tip
  /// path over the stored span instead. `samples_per_rev` points per turn.
  std::vector<Eigen::Vector3d> tipPath(const machine::RotorGeometry& rotor,
                                       const machine::BladeGeometry& blade, double t_now,
                                       double angle_now, double rate, double revolutions,
                                       int samples_per_rev) const;

 private:
  struct Stamped {
    double t;
    Eigen::Vector3d p;
    Eigen::Quaterniond q;
  };
  std::deque<Stamped> poses_;
  double max_age_;
};

}  // namespace blades
}  // namespace agri_machine_stack
