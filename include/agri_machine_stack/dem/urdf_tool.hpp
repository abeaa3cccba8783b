// DEM tools from URDF collision geometry (issue: DEM engine): the triangles of a link's
// <collision> elements - <box>, <cylinder> and <mesh> (STL; package:// and file:// URLs) -
// in that link's frame, optionally with every link hanging below it on fixed joints (a rotor
// with its blades). The URDF stays the one source of truth for tool shapes. ROS-free.
#pragma once

#include <string>
#include <vector>

#include "agri_machine_stack/dem/tool_mesh.hpp"

namespace urdf {
class ModelInterface;
}

namespace agri_machine_stack {
namespace dem {

struct UrdfMeshOptions {
  /// Folder package://agri_machine_stack/... (or any package://<name>/...) resolves to.
  std::string package_root = ".";
  int cylinder_segments = 24;
  /// Include links below `link` reached through fixed joints, in `link`'s frame.
  bool fixed_children = false;
};

/// Throws DemError naming `source`, the link and the element when the link is missing, has
/// no collision geometry, or uses a shape the DEM cannot mesh (sphere).
/// Each link that gives geometry is one part (Triangle::part, in the order met);
/// `part_names` (optional) gets their link names.
std::vector<Triangle> urdfCollisionMesh(const urdf::ModelInterface& model, const std::string& link,
                                        const UrdfMeshOptions& options, const std::string& source,
                                        std::vector<std::string>* part_names = nullptr);
/// Same, parsing the URDF file at `path` (mesh URLs resolve against options.package_root).
std::vector<Triangle> urdfCollisionMesh(const std::string& path, const std::string& link,
                                        const UrdfMeshOptions& options);

}  // namespace dem
}  // namespace agri_machine_stack
