// A tool driven by poses sampled from outside (tf at the /clock steps): the twist from the
// last two samples, and the pose between them moved on from the earlier one with that twist,
// so that it runs through both samples and never jumps when the speed changes (the DEM
// steps up to the latest sample, not past it). Past the latest sample the same twist carries
// it on. Exact for a rotor that moves and turns at constant speeds. ROS-free.
#pragma once

#include <Eigen/Geometry>

#include "agri_machine_stack/dem/particles.hpp"

namespace agri_machine_stack {
namespace dem {

class ToolPoseFollower {
 public:
  /// The pose at time t (s); t must be later than the previous sample's (DemError).
  void add(double t, const Eigen::Isometry3d& pose);
  /// Two samples are in: the twist is known.
  bool ready() const { return count_ >= 2; }
  /// Velocity of the pose origin and angular velocity (world), from the last two samples.
  /// The turn between them must be under half a revolution (a faster tool aliases).
  const Vec3& linear() const { return linear_; }
  const Vec3& angular() const { return angular_; }
  double lastTime() const { return t_; }
  const Eigen::Isometry3d& lastPose() const { return pose_; }
  /// The previous sample's pose moved on to time t with the twist: the last pose at the last
  /// sample's time (DemError before ready()).
  Eigen::Isometry3d poseAt(double t) const;

 private:
  int count_ = 0;
  double t_ = 0.0;
  double t_prev_ = 0.0;
  Eigen::Isometry3d pose_ = Eigen::Isometry3d::Identity(), prev_ = Eigen::Isometry3d::Identity();
  Vec3 linear_ = Vec3::Zero(), angular_ = Vec3::Zero();
};

}  // namespace dem
}  // namespace agri_machine_stack
