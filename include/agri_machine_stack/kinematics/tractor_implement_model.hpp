// Tractor (kinematic bicycle or external pose stream) with a mounted or trailed implement.
// ROS-free: time is a double in seconds.
#pragma once

#include <Eigen/Geometry>
#include <string>

namespace agri_machine_stack {
namespace kinematics {

enum class Mount { kMounted, kTrailed };

/// Parse "mounted" / "trailed"; throws std::invalid_argument naming the value.
Mount parseMount(const std::string& s);

struct PlanarPose {
  double x = 0.0;    ///< m, odom
  double y = 0.0;    ///< m, odom
  double yaw = 0.0;  ///< rad, REP-103 (counter-clockwise from x)
};

/// Tractor motion held constant over one step: body-frame velocity of base_link and yaw rate.
struct TractorMotion {
  double vx = 0.0;        ///< m/s forward
  double vy = 0.0;        ///< m/s left (0 for the bicycle model)
  double yaw_rate = 0.0;  ///< rad/s
};

struct HitchGeometry {
  Mount mount = Mount::kMounted;
  /// base_link -> tractor coupling point (three-point hitch, or drawbar pin when trailed).
  Eigen::Isometry3d base_to_hitch = Eigen::Isometry3d::Identity();
  /// implement -> the implement's own coupling point (implement_hitch).
  Eigen::Isometry3d implement_to_hitch = Eigen::Isometry3d::Identity();
  double jackknife_limit = 1.2;  ///< rad, |articulation| beyond this is reported

  /// d_h: distance of the coupling point behind the rear axle (m).
  double hitchOffset() const { return -base_to_hitch.translation().x(); }
  /// L2: distance from the coupling point to the implement's control point (m).
  double tongueLength() const { return implement_to_hitch.translation().x(); }
};

struct ImplementTwist {
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();   ///< of the implement origin, odom axes
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();  ///< odom axes
};

class TractorImplementModel {
 public:
  /// Throws std::invalid_argument for a non-positive wheelbase, a trailed implement whose
  /// tongue is not ahead of its control point, or a bad substep.
  TractorImplementModel(double wheelbase, const HitchGeometry& hitch, double max_substep = 0.01);

  /// Sets the state; articulation phi = tractor yaw - implement yaw.
  void reset(double t, const PlanarPose& pose, double articulation = 0.0);

  /// Kinematic bicycle: rear-axle wheel speed (m/s), front steering angle (rad), longitudinal
  /// slip s (ground speed = (1 - s) * wheel speed). Integrates pose and articulation by RK4.
  /// A step with t_new <= time() does nothing.
  void stepBicycle(double t_new, double wheel_speed, double steering, double slip = 0.0);

  /// External pose stream (guidance stack / GNSS): the tractor pose is set; the articulation
  /// is integrated by RK4 with the given motion held over the interval.
  void stepToPose(double t_new, const PlanarPose& pose, const TractorMotion& motion);

  /// Working depth of the implement (m, positive into the soil, negative = raised).
  void setDepth(double depth) { depth_ = depth; }
  double depth() const { return depth_; }

  double time() const { return t_; }
  const PlanarPose& tractorPose() const { return pose_; }
  const TractorMotion& motion() const { return motion_; }
  double articulation() const { return phi_; }
  double articulationRate() const { return phi_rate_; }
  bool jackknifed() const { return std::abs(phi_) > hitch_.jackknife_limit; }
  const HitchGeometry& hitch() const { return hitch_; }
  double wheelbase() const { return wheelbase_; }

  Eigen::Isometry3d odomToBase() const;
  Eigen::Isometry3d hitchToImplement() const;
  Eigen::Isometry3d odomToImplement() const;
  ImplementTwist implementTwist() const;
  /// Twist of base_link (odom axes), for wheel spin and tractor odometry.
  ImplementTwist baseTwist() const;

  /// phi_dot = yaw_rate (1 + (d_h/L2) cos phi) - (v/L2) sin phi  (trailed; 0 when mounted).
  double articulationDerivative(double phi, double v, double yaw_rate) const;

  /// Closed-form steady articulation in a turn of rear-axle radius R (signed: > 0 left):
  /// R sin(phi) - d_h cos(phi) = L2. Throws std::domain_error when no steady state exists.
  static double steadyArticulation(double turn_radius, double hitch_offset, double tongue);

 private:
  double wheelbase_;
  HitchGeometry hitch_;
  double max_substep_;
  double t_ = 0.0;
  PlanarPose pose_;
  TractorMotion motion_;
  double phi_ = 0.0;
  double phi_rate_ = 0.0;
  double depth_ = 0.0;
};

}  // namespace kinematics
}  // namespace agri_machine_stack
