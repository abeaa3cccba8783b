// Angles of continuous joints: powered rotors at a set speed, rolling wheels from the
// ground speed of their centres. ROS-free.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "agri_machine_stack/blades/blade_kinematics.hpp"
#include "agri_machine_stack/machine/machine_description.hpp"

namespace agri_machine_stack {
namespace kinematics {

class JointIntegrator {
 public:
  /// Adds a powered joint turning at `rate` rad/s about its URDF axis.
  void addPowered(const std::string& joint, double rate);
  /// Adds a ground-rolling wheel of the given geometry (the wheel turns so that its contact
  /// point does not slip along the root frame's x axis).
  void addWheel(const machine::WheelGeometry& wheel);
  void setRate(const std::string& joint, double rate);  ///< throws std::out_of_range

  /// Restarts at time t: powered joints take angle rate * t (so a constant-speed rotor has
  /// the same angle at a given stamp however the run was started); wheels take 0.
  void reset(double t);

  /// Advances to t_new. root_linear / root_angular: the twist of the frame the wheels hang
  /// from (odom axes), root_rotation: its orientation. Does nothing if t_new <= time().
  void advance(double t_new, const Eigen::Matrix3d& root_rotation,
               const Eigen::Vector3d& root_linear, const Eigen::Vector3d& root_angular);

  /// Wheel spin rates for the given root twist, without advancing.
  void updateWheelRates(const Eigen::Matrix3d& root_rotation, const Eigen::Vector3d& root_linear,
                        const Eigen::Vector3d& root_angular);

  double time() const { return t_; }
  const std::map<std::string, blades::JointMotion>& joints() const { return joints_; }

 private:
  struct Wheel {
    machine::WheelGeometry geometry;
  };
  /// Powered joints: angle = ref_angle + rate (t - ref_t), re-referenced on a rate change,
  /// so that the angle at a stamp does not depend on where a run started.
  struct Powered {
    double ref_t = 0.0;
    double ref_angle = 0.0;
  };
  std::map<std::string, blades::JointMotion> joints_;
  std::map<std::string, Powered> powered_;
  std::vector<Wheel> wheels_;
  double t_ = 0.0;
};

}  // namespace kinematics
}  // namespace agri_machine_stack
