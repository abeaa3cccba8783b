// Blade-tip states of every rotor of an implement from the rigid-body chain
// (implement twist + omega x r, in 3-D). ROS-free.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "agri_machine_stack/blades/cycloid.hpp"
#include "agri_machine_stack/machine/machine_description.hpp"

namespace agri_machine_stack {
namespace blades {

enum class SoilContact { kNever = 0, kArc = 1, kAlways = 2 };

struct JointMotion {
  double angle = 0.0;  ///< rad, about the URDF joint axis
  double rate = 0.0;   ///< rad/s, signed about the URDF joint axis
};

struct ImplementState {
  Eigen::Isometry3d odom_to_implement = Eigen::Isometry3d::Identity();
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();   ///< velocity of the implement origin
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();  ///< odom axes
  double ground_z = 0.0;                              ///< soil surface height in odom (m)
};

struct BladeTipState {
  std::string blade;
  std::string rotor;
  double radius = 0.0;
  double phase = 0.0;
  double position_angle = 0.0;  ///< wrapped [0, 2 pi)
  Eigen::Vector3d position_odom = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_odom = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_implement = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_implement = Eigen::Vector3d::Zero();  ///< absolute, implement axes
  double tip_speed = 0.0;
  double depth = 0.0;  ///< below the surface (m); negative above
  bool in_soil = false;
  SoilContact contact = SoilContact::kNever;
  double entry_angle = 0.0;  ///< blade angle where the tip enters the soil (kArc only)
  double exit_angle = 0.0;
};

struct RotorFigures {
  std::string rotor;
  machine::AxisKind axis_kind = machine::AxisKind::kVertical;
  Sense sense = Sense::kDownCut;
  double radius = 0.0;
  int blades_per_disc = 0;
  double angle = 0.0;
  double omega = 0.0;          ///< |rate| (rad/s)
  double forward_speed = 0.0;  ///< speed of the axis point in the rotor plane (m/s)
  double speed_ratio = 0.0;
  double cutting_pitch = 0.0;
  double ridge_height = 0.0;
  double tip_speed_min = 0.0;
  double tip_speed_max = 0.0;
};

struct BladeStates {
  std::vector<RotorFigures> rotors;
  std::vector<BladeTipState> blades;
};

/// Computes every blade's state. `joints` maps rotor joint names to their motion; a rotor
/// missing from it is taken at angle 0, standing still.
BladeStates computeBladeStates(const machine::ImplementDescription& implement,
                               const ImplementState& state,
                               const std::map<std::string, JointMotion>& joints);

/// Odom pose of a rotor link at the given joint angle.
Eigen::Isometry3d rotorPose(const machine::RotorGeometry& rotor,
                            const Eigen::Isometry3d& odom_to_implement, double angle);

/// Wrap an angle to [0, 2 pi).
double wrapTwoPi(double a);

}  // namespace blades
}  // namespace agri_machine_stack
