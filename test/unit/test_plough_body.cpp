// The PLOW plough body (Liao et al. 2024): the guide curve through the study's points, eq (4)'s
// radius, the generatrix of eq (6) and the element angle of eq (8) as read in plough_body.hpp.
#include <gtest/gtest.h>

#include <cmath>

#include "agri_machine_stack/dem/plough_body.hpp"
#include "agri_machine_stack/dem/species.hpp"

using namespace agri_machine_stack::dem;

namespace {
double rad(double d) { return d * M_PI / 180.0; }
// The guide curve in 3-D at v = 0 (eq 5): (z sin theta, u, z cos theta).
void planeCoords(const Vec3& p, double theta, double& u, double& z) {
  u = p.y();
  z = p.z() / std::cos(theta);
  EXPECT_NEAR(p.x(), z * std::sin(theta), 1e-12);
}
}  // namespace

TEST(PloughBody, ArcRadiusOfEq4) {
  const PloughBodySpec s;
  // (H1^2 + H2^2 + L2^2 + L1^2 - 2 L2 L1 - 2 H2 H1) / (2 (L1 - L2)) with the study's mm values.
  const double r = (300.0 * 300 + 540.0 * 540 + 113.7 * 113.7 + 235.5 * 235.5 - 2 * 113.7 * 235.5 -
                    2 * 540.0 * 300) /
                   (2 * (235.5 - 113.7));
  EXPECT_NEAR(ploughArcRadius(s), r / 1000.0, 1e-12);
  EXPECT_NEAR(r, 298.0, 1.0);  // the study's R ~ 298 mm
}

TEST(PloughBody, GuideCurveThroughTheSpecPoints) {
  const PloughBodySpec s;
  const double th = rad(12.0);
  double u = 0, z = 0;
  planeCoords(ploughSurfacePoint(s, 0.0, 0.0), th, u, z);  // A: the share's start
  EXPECT_NEAR(u, 0.0, 1e-12);
  EXPECT_NEAR(z, 0.0, 1e-12);
  planeCoords(ploughSurfacePoint(s, 0.15, 0.0), th, u, z);  // B: S = 70 mm at alpha = 25 deg
  EXPECT_NEAR(u, 0.070 * std::cos(rad(25)), 1e-9);
  EXPECT_NEAR(z, 0.070 * std::sin(rad(25)), 1e-9);
  EXPECT_NEAR(z / u, 0.466, 0.001);                        // eq (5): z = 0.466 u on AB
  planeCoords(ploughSurfacePoint(s, 1.0, 0.0), th, u, z);  // D = (L2, H2)
  EXPECT_NEAR(u, 0.1137, 1e-9);
  EXPECT_NEAR(z, 0.540, 1e-9);
  // The arc reaches out to (L1, H1) on its way from B to D: the largest u on the curve.
  double umax = 0, zat = 0;
  for (int k = 150; k <= 1000; ++k) {
    planeCoords(ploughSurfacePoint(s, k / 1000.0, 0.0), th, u, z);
    if (u > umax) umax = u, zat = z;
  }
  EXPECT_NEAR(umax, 0.2355, 2e-4);
  EXPECT_NEAR(zat, 0.300, 0.005);
}

TEST(PloughBody, GeneratrixAndElementAngle) {
  const PloughBodySpec s;
  // eq (8): cos theta1 = cos theta cos theta0 -> theta1 = 46.24 deg at the share; theta3 =
  // theta1 - 11 deg at the top.
  const double t1 = std::acos(std::cos(rad(12)) * std::cos(rad(45)));
  EXPECT_NEAR(ploughElementAngle(s, 0.0), t1, 1e-12);
  EXPECT_NEAR(ploughElementAngle(s, 0.540), t1 - rad(11), 1e-12);
  // The share edge (the generatrix at z = 0) runs at theta0 = 45 deg to the travel in plan and
  // falls at theta: b = (cos theta1, cos theta1, -sin theta), a unit vector.
  const Vec3 e = ploughSurfacePoint(s, 0.0, 1.0) - ploughSurfacePoint(s, 0.0, 0.0);
  EXPECT_NEAR(std::atan2(e.y(), e.x()), rad(45), 1e-9);
  EXPECT_NEAR(e.z() / e.norm(), -std::sin(rad(12)), 1e-9);
  // It spans the 300 mm working width across the travel.
  EXPECT_NEAR(e.y(), 0.300, 1e-9);
}

TEST(PloughBody, MeshAndScale) {
  PloughBodySpec s;
  s.scale = 0.5;
  const auto t = ploughBodyMesh(s);
  EXPECT_EQ(t.size(), 2u * 24 * 8);
  double zmin = 1e9, zmax = -1e9, ymin = 1e9;
  for (const auto& tr : t) {
    for (const Vec3* v : {&tr.a, &tr.b, &tr.c}) {
      zmin = std::min(zmin, v->z());
      zmax = std::max(zmax, v->z());
      ymin = std::min(ymin, v->y());
    }
  }
  EXPECT_NEAR(zmin, 0.0, 1e-12);                    // the share point on z = 0
  EXPECT_GT(zmax, 0.5 * 0.54 * std::cos(rad(12)));  // the top of the body, half scale
  EXPECT_LT(ymin, -0.5 * 0.2355);                   // the study's y, mirrored
}

TEST(PloughBody, TheShareLeadsOnTheLandSideAndTheSliceGoesToTheFurrowSide) {
  // A plough's share point leads, on the land side; the soil it cuts slides along the share
  // and up the mouldboard towards the other side, where it is turned over. The mesh turns its
  // slice to +y (the side of a plough group's body ahead), so its share point must lead at -y.
  PloughBodySpec s;
  s.scale = 0.5;
  const auto t = ploughBodyMesh(s);
  Vec3 nose(0, 0, 1e9);
  const Triangle* low = nullptr;
  double low_z = 1e9;
  for (const auto& tr : t) {
    for (const Vec3* v : {&tr.a, &tr.b, &tr.c}) {
      if (v->z() < nose.z()) nose = *v;
    }
    const double zc = (tr.a.z() + tr.b.z() + tr.c.z()) / 3.0;
    if (zc < low_z) low_z = zc, low = &tr;
  }
  // The share edge spans one working width (150 mm at half scale) at 45 deg to the travel:
  // the share point is its end that leads, 150 mm to -y of the other.
  const auto cut = ploughCutY(s);
  EXPECT_NEAR(cut.first, -0.15, 1e-9);
  EXPECT_NEAR(cut.second, 0.0, 1e-9);
  EXPECT_NEAR(nose.y(), -0.15, 1e-9);
  // It leads: 150 mm ahead of the edge's other end, which stands at x = 0, y = 0.
  EXPECT_NEAR(nose.x(), 0.15, 0.005);
  const Vec3 heel = t.front().a;  // the guide curve's first point (k = 0, v = 0)
  EXPECT_NEAR(heel.x(), 0.0, 1e-12);
  EXPECT_NEAR(heel.y(), 0.0, 1e-12);
  // Soil meeting the share moves at -x relative to the body: along the share's plane it
  // slides to +y, and up.
  ASSERT_NE(low, nullptr);
  const Vec3 n = (low->b - low->a).cross(low->c - low->a).normalized();
  const Vec3 d(-1, 0, 0);
  const Vec3 slide = d - d.dot(n) * n;
  EXPECT_GT(slide.y(), 0.1);
  EXPECT_GT(slide.z(), 0.1);
}

TEST(PloughBody, OutOfRangeAngles) {
  PloughBodySpec s;
  s.theta_deg = 25.0;  // eq (7): theta <= 22.2 deg
  EXPECT_THROW(ploughBodyMesh(s), DemError);
  s = PloughBodySpec();
  s.delta_theta_deg = 5.0;  // the study's range is 7-15 deg
  EXPECT_THROW(ploughBodyMesh(s), DemError);
  s = PloughBodySpec();
  s.scale = 0.0;
  EXPECT_THROW(ploughBodyMesh(s), DemError);
}
