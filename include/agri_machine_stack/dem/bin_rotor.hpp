// The rotor a soil-bin run drives through the bin: its blades as one kinematic tool, either
// from the implement URDF's collision geometry (tool.urdf + tool.rotor: radius, blades and
// phases come from the URDF, nothing is typed twice) or, for experiments, typed-in plates.
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "agri_machine_stack/dem/simulation.hpp"

namespace agri_machine_stack {
namespace dem {

struct BinRotor {
  std::shared_ptr<ToolMesh> mesh;  ///< every blade, in the rotor frame
  Vec3 axis = Vec3::UnitZ();       ///< rotor axis in the rotor frame (URDF <axis>)
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();  ///< rotor frame in the bin
  double radius = 0.1;       ///< tip radius (m); a plough's forward reach from its frame origin
  double reach_back = -1.0;  ///< m the tool reaches behind its frame origin (< 0: radius)
  double back() const { return reach_back >= 0 ? reach_back : radius; }
  double bottom = 0.0;  ///< lowest mesh point in the rotor frame's vertical (m)
  double omega = 0.0, speed = 0.0, x0 = 0.0, y = 0.0, z_bottom = 0.0;
  std::string source;  ///< where the blades came from, for the summary
  /// A plough group, body by body: the y range its share edge cuts (rotor frame, m), and the
  /// side its slices are turned to (+1: +y, the side of the body ahead). Empty: not a plough.
  std::vector<std::pair<double, double>> cut_y;
  double turn_side = 1.0;
  double lift_after = 1e300;  ///< s into the pass: from then on the rotor stands lifted 1 m clear
  /// Pose and twist at time t of the pass: the axis at (x0 + speed t, y), the blades'
  /// lowest point at z_bottom, turned omega t about the axis.
  void place(double t) const;
  /// Pose of the rotor frame in the bin with its twist (linear velocity of the frame origin
  /// and angular velocity, both in the bin frame): a pose from outside (tf).
  void setPose(const Eigen::Isometry3d& pose, const Vec3& v, const Vec3& w) const;
  /// Stands the rotor 1 m above its current pose, at rest (out of the soil).
  void lift() const;
};

/// The rotor link `link` of an implement URDF (its XML; `source` names it in errors, `what`
/// names the setting that chose the link): axis, tip radius, orientation in the implement
/// and every blade's collision geometry below it on fixed joints. Speeds and start are left
/// for the caller.
BinRotor makeBinRotorFromUrdf(const std::string& xml, const std::string& source,
                              const std::string& link, const std::string& package_root,
                              int tool_species, const std::string& what);

/// Reads the scenario's `tool` map; `file` names errors, `folder` resolves tool.urdf.
BinRotor makeBinRotor(const YAML::Node& tool, const std::string& file, const std::string& folder,
                      double bed_width, int tool_species);

}  // namespace dem
}  // namespace agri_machine_stack
