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

/// The part of the rotation r that turns about the unit axis (the "twist" of the swing-twist
/// split): r = swing * spinAbout(r, axis), with the swing turning axis away and not about it.
/// The rotor's spin phase in a sampled pose, whatever the tilt of its frame. Identity where
/// r turns the axis by half a revolution (no spin part is defined).
Eigen::Matrix3d spinAbout(const Eigen::Matrix3d& r, const Vec3& axis);

/// The pose on a fixed grid: the position to kPoseGridM, the unit quaternion (w >= 0) to
/// kQuatGrid per component, normalised again. Poses sampled from tf carry rounding that
/// depends on the absolute clock and odom values (ω t for a blade joint at t = 8 s rounds
/// differently from t = 1 s); the DEM amplifies such 1e-16 differences into different passes,
/// so the samples are snapped first and a pass repeats whatever clock it started at.
/// The grid is far below anything physical (10 nm; 2e-8 rad, 5 nm at a 0.25 m blade tip)
/// and coarse enough that tf rounding (~1e-14) rarely straddles a grid line.
Eigen::Isometry3d quantisedPose(const Eigen::Isometry3d& pose);
constexpr double kPoseGridM = 1e-8;
constexpr double kQuatGrid = 1e-8;

}  // namespace dem
}  // namespace agri_machine_stack
