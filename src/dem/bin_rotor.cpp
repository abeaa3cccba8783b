#include "agri_machine_stack/dem/bin_rotor.hpp"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "agri_machine_stack/dem/plough_body.hpp"
#include "agri_machine_stack/dem/urdf_tool.hpp"
#include "agri_machine_stack/machine/machine_description.hpp"

namespace agri_machine_stack {
namespace dem {
namespace {

double num(const YAML::Node& n, const char* key, double def, const std::string& file) {
  if (!n || !n[key]) return def;
  try {
    return n[key].as<double>();
  } catch (const YAML::Exception&) {
    throw DemError(file + ": tool." + key + " must be a number");
  }
}

}  // namespace

void finishRotor(BinRotor& r, const std::vector<Triangle>& tris, int species,
                 std::vector<std::string> names = {});

void BinRotor::place(double t) const {
  const Vec3 a_world = orientation * axis;
  if (t > lift_after) {  // out of the bin, at rest
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(omega * lift_after, a_world).toRotationMatrix() * orientation;
    pose.translation() = Vec3(x0 + speed * lift_after, y, z_bottom - bottom + 1.0);
    mesh->setMotion(pose, Vec3::Zero(), Vec3::Zero());
    mesh->setAxis(pose.translation(), a_world);
    return;
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(omega * t, a_world).toRotationMatrix() * orientation;
  pose.translation() = Vec3(x0 + speed * t, y, z_bottom - bottom);
  mesh->setMotion(pose, Vec3(speed, 0, 0), omega * a_world);
  mesh->setAxis(pose.translation(), a_world);
}

void BinRotor::setPose(const Eigen::Isometry3d& pose, const Vec3& v, const Vec3& w) const {
  mesh->setMotion(pose, v, w);
  mesh->setAxis(pose.translation(), pose.linear() * axis);
}

void BinRotor::lift() const {
  Eigen::Isometry3d pose = mesh->pose();
  pose.translation().z() += 1.0;
  mesh->setMotion(pose, Vec3::Zero(), Vec3::Zero());
  mesh->setAxis(pose.translation(), pose.linear() * axis);
}

BinRotor makeBinRotor(const YAML::Node& tl, const std::string& file, const std::string& folder,
                      double bed_width, int species) {
  BinRotor r;
  r.omega = num(tl, "rpm", 240.0, file) * M_PI / 30.0;
  r.speed = num(tl, "speed", 1.2, file);
  r.x0 = num(tl, "start_x", 0.0, file);
  r.y = num(tl, "y", 0.5 * bed_width, file);
  std::vector<Triangle> tris;
  if (tl && tl["urdf"]) {
    for (const char* typed :
         {"radius", "blades", "blade_height", "blade_thickness", "blade_width"}) {
      if (tl[typed]) {
        throw DemError(file + ": tool." + typed + " is given by the URDF (tool.urdf); remove it");
      }
    }
    std::string path = tl["urdf"].as<std::string>();
    if (path[0] != '/') path = folder + "/" + path;
    const std::string link = tl["rotor"] ? tl["rotor"].as<std::string>() : "rotor_1";
    std::ifstream in(path);
    if (!in) throw DemError(file + ": tool.urdf " + path + " cannot be read");
    std::stringstream xml;
    xml << in.rdbuf();
    // <package>/urdf/x.urdf: package:// mesh URLs resolve two folders up.
    BinRotor u =
        makeBinRotorFromUrdf(xml.str(), path, link, path.substr(0, path.find_last_of('/')) + "/..",
                             species, file + ": tool.rotor");
    u.omega = r.omega;
    u.speed = r.speed;
    u.x0 = r.x0;
    u.y = r.y;
    r = u;
    if (!(r.speed > 0)) throw DemError(file + ": tool.speed must be > 0 m/s");
    return r;
  } else if (tl && tl["plough"]) {
    // The PLOW study's plough body from its ruled-surface equations: a tool that does not turn.
    for (const char* typed :
         {"radius", "blades", "blade_height", "blade_thickness", "blade_width", "rpm"}) {
      if (tl[typed])
        throw DemError(file + ": tool." + typed + " does not apply to tool.plough; remove it");
    }
    const YAML::Node pl = tl["plough"];
    PloughBodySpec ps;
    for (const auto& kv : pl) {
      const std::string k = kv.first.as<std::string>();
      if (k != "theta" && k != "delta_theta" && k != "scale" && k != "width" && k != "bodies" &&
          k != "spacing") {
        throw DemError(file + ": unknown key \"tool.plough." + k +
                       "\" (theta, delta_theta, scale, width, bodies, spacing)");
      }
    }
    auto pnum = [&](const char* key, double def) {
      try {
        return pl[key] ? pl[key].as<double>() : def;
      } catch (const YAML::Exception&) {
        throw DemError(file + ": tool.plough." + key + " must be a number");
      }
    };
    ps.theta_deg = pnum("theta", ps.theta_deg);
    ps.delta_theta_deg = pnum("delta_theta", ps.delta_theta_deg);
    ps.scale = pnum("scale", ps.scale);
    ps.working_width = pnum("width", ps.working_width);
    // A plough group (Liao et al. 2024, eq 10): each further body one working width to -y and
    // `spacing` behind (Ls cos theta0 = 0.5 m x cos 45 deg by default), so that it turns its slice
    // into the furrow of the body ahead. Each body is one part of the tool.
    const double bodies = pnum("bodies", 1.0);
    const double spacing = pnum("spacing", 0.5 * std::cos(ps.share_angle_deg * M_PI / 180.0));
    if (!(bodies >= 1 && bodies <= 8 && bodies == std::floor(bodies)) || !(spacing > 0)) {
      throw DemError(file +
                     ": tool.plough needs 1 <= bodies <= 8 (a whole number) and spacing > 0 m");
    }
    try {
      const std::vector<Triangle> one = ploughBodyMesh(ps);
      const auto cut = ploughCutY(ps);
      for (int b = 0; b < static_cast<int>(bodies); ++b) {
        const Vec3 shift = -b * ps.scale * Vec3(spacing, ps.working_width, 0.0);
        r.cut_y.emplace_back(cut.first + shift.y(), cut.second + shift.y());
        for (Triangle t : one) {
          for (Vec3* v : {&t.a, &t.b, &t.c}) *v += shift;
          t.part = b;
          tris.push_back(t);
        }
      }
    } catch (const DemError& e) {
      throw DemError(file + ": tool.plough: " + e.what());
    }
    r.omega = 0.0;
    // The group's reach ahead of and behind its frame origin (the first body's share point),
    // for the worked length: soil is worked once the last body has passed it.
    r.radius = 0.0;
    r.reach_back = 0.0;
    for (const auto& t : tris) {
      for (const Vec3* v : {&t.a, &t.b, &t.c}) {
        r.radius = std::max(r.radius, v->x());
        r.reach_back = std::max(r.reach_back, -v->x());
      }
    }
    r.source = (bodies > 1 ? std::to_string(static_cast<int>(bodies)) + " plough bodies"
                           : std::string("plough body")) +
               " theta " + std::to_string(ps.theta_deg) + " deg, delta_theta " +
               std::to_string(ps.delta_theta_deg) + " deg, scale " + std::to_string(ps.scale);
  } else {
    // Typed-in plates: `blades` opposed plates, outer edge on the tip radius.
    r.radius = num(tl, "radius", 0.10, file);
    const int n = static_cast<int>(num(tl, "blades", 2, file));
    const double h = num(tl, "blade_height", 0.23, file),
                 th = num(tl, "blade_thickness", 0.02, file),
                 bw = num(tl, "blade_width", 0.06, file);
    if (n < 1 || !(r.radius > 0) || !(h > 0) || !(th > 0) || !(bw > 0) || bw > r.radius) {
      throw DemError(
          file + ": tool needs blades >= 1 and radius, blade sizes > 0 (blade_width <= radius)");
    }
    for (int k = 0; k < n; ++k) {
      const Eigen::AngleAxisd turn(2 * M_PI * k / n, Vec3::UnitZ());
      for (Triangle t : boxMesh(Vec3(bw, th, h))) {
        for (Vec3* v : {&t.a, &t.b, &t.c}) *v = turn * (*v + Vec3(r.radius - 0.5 * bw, 0, 0.5 * h));
        t.part = k;
        tris.push_back(t);
      }
    }
    r.source = "typed-in plates (" + std::to_string(n) + ")";
  }
  if (!(r.speed > 0)) throw DemError(file + ": tool.speed must be > 0 m/s");
  finishRotor(r, tris, species);
  return r;
}

BinRotor makeBinRotorFromUrdf(const std::string& xml, const std::string& source,
                              const std::string& link, const std::string& package_root, int species,
                              const std::string& what) {
  BinRotor r;
  const machine::ImplementDescription impl = machine::parseImplement(xml, source);
  const machine::RotorGeometry* rg = nullptr;
  for (const auto& g : impl.rotors) {
    if (g.link == link) rg = &g;
  }
  if (!rg) throw DemError(what + " \"" + link + "\" is not a rotor link of " + source);
  UrdfMeshOptions mo;
  mo.package_root = package_root;
  mo.fixed_children = true;
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) throw DemError(source + ": urdfdom could not parse the URDF");
  std::vector<std::string> names;
  const std::vector<Triangle> tris = urdfCollisionMesh(*model, link, mo, source, &names);
  r.axis = rg->axis;
  r.orientation = rg->implement_to_rotor.linear();
  r.radius = rg->radius;
  r.source = source + " " + link + " (" + std::to_string(rg->blades.size()) + " blades)";
  finishRotor(r, tris, species, names);
  return r;
}

void finishRotor(BinRotor& r, const std::vector<Triangle>& tris, int species,
                 std::vector<std::string> names) {
  // The blades' lowest point below the rotor frame origin (on the axis): for a vertical axis
  // the mesh's lowest point, which turning keeps; otherwise the tip circle's, -radius.
  const bool vertical = std::abs((r.orientation * r.axis).z()) > 0.9;
  r.bottom = vertical ? 1e9 : -r.radius;
  for (const auto& t : tris) {
    for (const Vec3* v : {&t.a, &t.b, &t.c}) {
      if (vertical) r.bottom = std::min(r.bottom, (r.orientation * *v).z());
    }
  }
  r.mesh = std::make_shared<ToolMesh>("rotor", tris, species, std::move(names));
}

}  // namespace dem
}  // namespace agri_machine_stack
