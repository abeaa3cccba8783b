// The PLOW study's buckling plough body as a triangle mesh (Liao et al. 2024, eqs 1-8): the ruled
// surface r(u, v) = a(u) + v b(u) over the guide curve (a straight share AB, then the arc
// BC-CD of radius R through (L1, H1) up to D = (L2, H2)) in a plane tilted by theta about Y,
// with the generatrix b(u) = (sqrt(cos^2 theta - cos^2 theta_x), cos theta_x, -sin theta).
// ROS-free.
//
// Reading of eq (8), which the study prints as cos theta1 = cos theta cos theta0,
// theta_x = z^2 / (2a), theta3 = theta1 - dtheta: theta_x is the element angle at height z of
// the guide curve, theta1 at the share (z = 0) and theta3 = theta1 - dtheta at the top
// (z = H2), falling with z^2: theta_x(z) = theta1 - z^2 / (2a) with a = H2^2 / (2 dtheta).
// The generatrices run from the guide curve (v = 0) to v = width / cos theta1, so that the
// share edge spans the working width across the travel.
//
// Frames. ploughSurfacePoint gives r(u, v) as the study prints it, with u along +y. In that
// frame the share point (the share edge's far, lowest end) leads at +y and the working face
// looks to -y: soil that meets the share slides along it towards -y and up, so the body turns
// its slice to -y. The mesh (ploughBodyMesh) mirrors y: x forward (the share point leads), y
// to the side the slice is turned to, z up, the share point at z = 0. The share point then
// leads on the land side (-y), and the body turns its slice into the furrow at +y, where a
// plough group's body ahead has worked (bin_rotor.cpp stands each further body one working
// width to -y). Before 2026-12-20 the mesh kept the study's y: every body turned its slice to
// -y, onto the strip of the body behind it, and the bodies pushed the soil on.
#pragma once

#include <utility>
#include <vector>

#include "agri_machine_stack/dem/tool_mesh.hpp"

namespace agri_machine_stack {
namespace dem {

struct PloughBodySpec {
  double theta_deg = 12.0;        ///< tilt of the guide-curve plane about Y (0-22.2 deg, eq 7)
  double delta_theta_deg = 11.0;  ///< element-angle fall share -> top (7-15 deg)
  double share_angle_deg = 45.0;  ///< theta0
  double alpha_deg = 25.0;        ///< share lift angle
  double share_length = 0.070;    ///< S (m)
  double l1 = 0.2355, h1 = 0.300, l2 = 0.1137, h2 = 0.540;  ///< guide-curve points (m)
  double working_width = 0.300;                             ///< m
  double scale = 1.0;  ///< every length times this (a reduced bin's body)
  int guide_samples = 24, generatrix_samples = 8;
};

/// Arc radius R of eq (4) (m, before scaling).
double ploughArcRadius(const PloughBodySpec& s);
/// Element angle theta_x (rad) at height z (m, before scaling) of the guide curve.
double ploughElementAngle(const PloughBodySpec& s, double z);
/// The surface point r(u, v): guide parameter k in [0, 1] (share start to D), v in [0, 1] of
/// the generatrix length. Scaled.
Vec3 ploughSurfacePoint(const PloughBodySpec& s, double k, double v);
/// The y range (mesh frame, scaled) the share edge cuts: [-working width, 0].
std::pair<double, double> ploughCutY(const PloughBodySpec& s);
/// The mesh, in the mirrored frame above: two triangles per grid cell. Throws DemError for angles
/// outside eq (7) and the Delta-theta range, or a generatrix that does not exist (cos theta_x > cos
/// theta).
std::vector<Triangle> ploughBodyMesh(const PloughBodySpec& s);

}  // namespace dem
}  // namespace agri_machine_stack
