#include "agri_machine_stack/dem/plough_body.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "agri_machine_stack/dem/species.hpp"

namespace agri_machine_stack {
namespace dem {
namespace {

double rad(double d) { return d * M_PI / 180.0; }

/// Guide-curve point (lateral u, height z) in its plane at parameter k in [0, 1]: the first
/// part the straight share, the rest the arc from B over (L1, H1) to D, by angle.
void guidePoint(const PloughBodySpec& s, double k, double& u, double& z) {
  const double R = ploughArcRadius(s), a = rad(s.alpha_deg);
  const double y1 = s.share_length * std::cos(a), z1 = s.share_length * std::sin(a);
  const double cy = s.l1 - R, cz = s.h1;  // arc centre: (y + R - y2)^2 + (z - z2)^2 = R^2
  const double share_part = 0.15;
  if (k <= share_part) {
    const double f = k / share_part;
    u = f * y1;
    z = f * z1;
    return;
  }
  const double phi_b = std::atan2(z1 - cz, y1 - cy), phi_d = std::atan2(s.h2 - cz, s.l2 - cy);
  const double f = (k - share_part) / (1.0 - share_part);
  const double phi = phi_b + f * (phi_d - phi_b);
  u = cy + R * std::cos(phi);
  z = cz + R * std::sin(phi);
}

}  // namespace

double ploughArcRadius(const PloughBodySpec& s) {
  return (s.h1 * s.h1 + s.h2 * s.h2 + s.l2 * s.l2 + s.l1 * s.l1 - 2 * s.l2 * s.l1 -
          2 * s.h2 * s.h1) /
         (2.0 * (s.l1 - s.l2));
}

double ploughElementAngle(const PloughBodySpec& s, double z) {
  const double t1 = std::acos(std::cos(rad(s.theta_deg)) * std::cos(rad(s.share_angle_deg)));
  const double a = s.h2 * s.h2 / (2.0 * rad(s.delta_theta_deg));
  return t1 - z * z / (2.0 * a);
}

Vec3 ploughSurfacePoint(const PloughBodySpec& s, double k, double v) {
  double u = 0, z = 0;
  guidePoint(s, k, u, z);
  const double th = rad(s.theta_deg), tx = ploughElementAngle(s, z);
  const double bx2 = std::cos(th) * std::cos(th) - std::cos(tx) * std::cos(tx);
  if (bx2 < -1e-12) {
    throw DemError("plough body: no generatrix at z = " + std::to_string(z) + " m (theta_x " +
                   std::to_string(tx * 180 / M_PI) + " deg below theta " +
                   std::to_string(s.theta_deg) + " deg)");
  }
  const Vec3 b(std::sqrt(std::max(0.0, bx2)), std::cos(tx), -std::sin(th));
  const double t1 = ploughElementAngle(s, 0.0);
  const double length = s.working_width / std::cos(t1);
  const Vec3 a(z * std::sin(th), u, z * std::cos(th));  // eq (5): the plane tilted by theta about Y
  return s.scale * (a + v * length * b);
}

std::vector<Triangle> ploughBodyMesh(const PloughBodySpec& s) {
  if (!(s.theta_deg >= 0.0 && s.theta_deg <= 22.2)) {
    throw DemError("plough body: theta " + std::to_string(s.theta_deg) +
                   " deg outside 0-22.2 deg (eq 7)");
  }
  if (!(s.delta_theta_deg >= 7.0 && s.delta_theta_deg <= 15.0)) {
    throw DemError("plough body: delta_theta " + std::to_string(s.delta_theta_deg) +
                   " deg outside 7-15 deg");
  }
  if (!(s.scale > 0) || s.guide_samples < 2 || s.generatrix_samples < 1) {
    throw DemError("plough body: scale > 0, guide_samples >= 2 and generatrix_samples >= 1 needed");
  }
  // The lowest point of the surface (the share point, the far end of the share edge) sits at
  // z = 0; the guide curve starts above it by the generatrix's fall.
  std::vector<std::vector<Vec3>> g(s.guide_samples + 1,
                                   std::vector<Vec3>(s.generatrix_samples + 1));
  double zmin = 1e300;
  for (int i = 0; i <= s.guide_samples; ++i) {
    for (int j = 0; j <= s.generatrix_samples; ++j) {
      g[i][j] = ploughSurfacePoint(s, static_cast<double>(i) / s.guide_samples,
                                   static_cast<double>(j) / s.generatrix_samples);
      zmin = std::min(zmin, g[i][j].z());
    }
  }
  // The study's frame to the mesh's: y mirrored, so that the slice is turned to +y (see the
  // header); the vertex order is swapped with it, so that the winding stays the same.
  auto bin = [zmin](const Vec3& p) { return Vec3(p.x(), -p.y(), p.z() - zmin); };
  std::vector<Triangle> t;
  for (int i = 0; i < s.guide_samples; ++i) {
    for (int j = 0; j < s.generatrix_samples; ++j) {
      t.push_back({bin(g[i][j]), bin(g[i + 1][j + 1]), bin(g[i + 1][j])});
      t.push_back({bin(g[i][j]), bin(g[i][j + 1]), bin(g[i + 1][j + 1])});
    }
  }
  return t;
}

std::pair<double, double> ploughCutY(const PloughBodySpec& s) {
  // The share edge: the generatrix through the guide curve's first point, mirrored as the mesh.
  const double e0 = -ploughSurfacePoint(s, 0.0, 0.0).y(), e1 = -ploughSurfacePoint(s, 0.0, 1.0).y();
  return {std::min(e0, e1), std::max(e0, e1)};
}

}  // namespace dem
}  // namespace agri_machine_stack
