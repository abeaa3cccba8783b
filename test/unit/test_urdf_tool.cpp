// DEM tools from URDF collision geometry (issue: DEM engine): boxes, cylinders and STL
// meshes with their origins; a rotor with its blades from the shipped VRT URDF, checked
// against the study's R = 0.10 m tip radius, 20 mm thickness and 230 mm edge at a 45 deg
// slide-cut angle; the CULT knives bent to alternate sides, against spec 1.2 and 1.4 by
// hand; the error paths.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>

#include "agri_machine_stack/dem/species.hpp"
#include "agri_machine_stack/dem/urdf_tool.hpp"
#include "test_dir.hpp"

using namespace agri_machine_stack::dem;

namespace {
void bounds(const std::vector<Triangle>& t, Vec3& lo, Vec3& hi) {
  lo = Vec3::Constant(1e9);
  hi = Vec3::Constant(-1e9);
  for (const auto& tri : t) {
    for (const Vec3* v : {&tri.a, &tri.b, &tri.c}) {
      lo = lo.cwiseMin(*v);
      hi = hi.cwiseMax(*v);
    }
  }
}

urdf::ModelInterfaceSharedPtr model(const std::string& links) {
  return urdf::parseURDF("<robot name=\"t\">" + links + "</robot>");
}
}  // namespace

TEST(UrdfTool, BoxWithOriginAndRotation) {
  // A 0.2 x 0.1 x 0.04 box at (1, 2, 3), turned 90 deg about z: x and y sizes swap.
  auto m = model(
      "<link name=\"plate\"><collision><origin xyz=\"1 2 3\" rpy=\"0 0 1.5707963267948966\"/>"
      "<geometry><box size=\"0.2 0.1 0.04\"/></geometry></collision></link>");
  const auto t = urdfCollisionMesh(*m, "plate", {}, "inline");
  ASSERT_EQ(t.size(), 12u);
  Vec3 lo, hi;
  bounds(t, lo, hi);
  EXPECT_NEAR(lo.x(), 0.95, 1e-12);
  EXPECT_NEAR(hi.x(), 1.05, 1e-12);
  EXPECT_NEAR(lo.y(), 1.9, 1e-12);
  EXPECT_NEAR(hi.y(), 2.1, 1e-12);
  EXPECT_NEAR(hi.z() - lo.z(), 0.04, 1e-12);
}

TEST(UrdfTool, CylinderVerticesLieOnItsRadius) {
  auto m = model(
      "<link name=\"hub\"><collision><geometry><cylinder radius=\"0.05\" "
      "length=\"0.3\"/></geometry>"
      "</collision></link>");
  UrdfMeshOptions o;
  o.cylinder_segments = 16;
  const auto t = urdfCollisionMesh(*m, "hub", o, "inline");
  for (const auto& tri : t) {
    for (const Vec3* v : {&tri.a, &tri.b, &tri.c}) {
      const double r = std::hypot(v->x(), v->y());
      EXPECT_TRUE(std::abs(r - 0.05) < 1e-12 || r < 1e-12);
      EXPECT_NEAR(std::abs(v->z()), 0.15, 1e-12);
    }
  }
}

TEST(UrdfTool, StlMeshThroughAPackageUrlWithScale) {
  const std::string dir = agri_test::tempDir();
  std::ofstream(dir + "/tri.stl")
      << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1000 0 0\n"
         "vertex 0 500 0\nendloop\nendfacet\nendsolid t\n";
  auto m = model(
      "<link name=\"knife\"><collision><geometry><mesh "
      "filename=\"package://agri_machine_stack/tri.stl\" "
      "scale=\"0.001 0.001 0.001\"/></geometry></collision></link>");
  UrdfMeshOptions o;
  o.package_root = dir;
  const auto t = urdfCollisionMesh(*m, "knife", o, "inline");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_NEAR(t[0].b.x(), 1.0, 1e-12);
  EXPECT_NEAR(t[0].c.y(), 0.5, 1e-12);
}

TEST(UrdfTool, VrtRotorWithItsBladesFromTheShippedUrdf) {
  UrdfMeshOptions o;
  o.fixed_children = true;
  const auto t = urdfCollisionMesh(std::string(AMS_SOURCE_DIR) + "/urdf/vrt.urdf", "rotor_1", o);
  // Two opposed blades, each a band of 8 x 3 boxes of 12 triangles; the hub has none.
  ASSERT_EQ(t.size(), 2u * 24u * 12u);
  // Each blade link is one part, in the order the URDF gives them.
  EXPECT_EQ(t.front().part, 0);
  EXPECT_EQ(t[287].part, 0);
  EXPECT_EQ(t[288].part, 1);
  EXPECT_EQ(t.back().part, 1);
  // Spec 1.1: tip radius R = 0.10 m, 20 mm thick, a 230 mm edge at a 45 deg slide-cut angle.
  // By hand: the edge climbs 230 cos 45 = 162.6 mm and the 60 mm band behind it another
  // 60 sin 45 = 42.4 mm, so the blade reaches 205.1 mm above its tip (the rotor frame).
  const double R = 0.10, top = 0.23 * std::cos(M_PI / 4) + 0.06 * std::sin(M_PI / 4);
  Vec3 lo, hi;
  bounds(t, lo, hi);
  EXPECT_NEAR(lo.z(), -top, 1e-9);
  EXPECT_NEAR(hi.z(), 0.0, 1e-9);
  double rmax = 0, rmin = 1;
  // The leading edge, blade 0 (tip at phase 0, rotor turning about +z): s = R * phase is the
  // arc length round the tip cylinder, h the height above the tip.
  double ahead = -1, s_max = -1, h_at_s_max = 0;
  for (size_t k = 0; k < 288; ++k) {
    for (const Vec3* v : {&t[k].a, &t[k].b, &t[k].c}) {
      const double r = std::hypot(v->x(), v->y()), s = R * std::atan2(v->y(), v->x());
      const double h = v->z() + top;
      rmax = std::max(rmax, r);
      rmin = std::min(rmin, r);
      if (r < R - 0.005) continue;  // the outer face: the edge on the tip cylinder
      ahead = std::max(ahead, s - h);
      if (s > s_max) s_max = s, h_at_s_max = h;
    }
  }
  EXPECT_NEAR(rmax, R, 1e-9);         // no corner outside the tip circle
  EXPECT_GT(rmin, R - 0.02 - 0.003);  // 20 mm thick across the radius (pieces' chords < 3 mm)
  // On a 45 deg helix the arc length round the cylinder equals the height climbed: nothing lies
  // ahead of the line s = h, and the edge's top end, 230 sin 45 = 162.6 mm round and as high,
  // leads the blade (positive phase: it turns ahead of the tip).
  EXPECT_NEAR(ahead, 0.0, 0.003);
  EXPECT_NEAR(s_max, 0.23 * std::sin(M_PI / 4), 0.005);
  EXPECT_NEAR(h_at_s_max, 0.23 * std::cos(M_PI / 4), 0.005);
  // Rotor 2 turns the other way (axis -z) and is 90 deg out of phase: its tip lies on +y and
  // its top leads in its own sense of rotation, towards -x.
  const auto t2 = urdfCollisionMesh(std::string(AMS_SOURCE_DIR) + "/urdf/vrt.urdf", "rotor_2", o);
  bounds(t2, lo, hi);
  EXPECT_NEAR(lo.z(), -top, 1e-9);
  double top_x = 0;
  for (size_t k = 0; k < 288; ++k) {
    for (const Vec3* v : {&t2[k].a, &t2[k].b, &t2[k].c})
      if (v->z() > -0.01) top_x = std::min(top_x, v->x());
  }
  EXPECT_LT(top_x, -0.08);  // about 93 deg round from +y
}

TEST(UrdfTool, ErrorsNameTheLinkAndTheProblem) {
  auto m = model(
      "<link name=\"bare\"/><link name=\"ball\"><collision><geometry><sphere radius=\"0.1\"/>"
      "</geometry></collision></link><link name=\"lost\"><collision><geometry>"
      "<mesh filename=\"package://agri_machine_stack/none.stl\"/></geometry></collision></link>"
      "<joint name=\"j1\" type=\"fixed\"><parent link=\"bare\"/><child link=\"ball\"/></joint>"
      "<joint name=\"j2\" type=\"fixed\"><parent link=\"bare\"/><child link=\"lost\"/></joint>");
  auto message = [&](const std::string& link) {
    try {
      urdfCollisionMesh(*m, link, {}, "test.urdf");
    } catch (const DemError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("nowhere").find("no <link name=\"nowhere\">"), std::string::npos);
  EXPECT_NE(message("bare").find("has no <collision>"), std::string::npos);
  EXPECT_NE(message("ball").find("sphere"), std::string::npos);
  EXPECT_NE(message("lost").find("none.stl"), std::string::npos);
  EXPECT_THROW(urdfCollisionMesh("/nonexistent.urdf", "x", {}), DemError);
}

TEST(UrdfTool, CultKnivesAreBent30DegToAlternateSidesAndWorkTheWidth) {
  UrdfMeshOptions o;
  o.fixed_children = true;
  std::vector<std::string> names;
  const urdf::ModelInterfaceSharedPtr m =
      urdf::parseURDFFile(std::string(AMS_SOURCE_DIR) + "/urdf/cult.urdf");
  ASSERT_TRUE(m);
  const auto t = urdfCollisionMesh(*m, "rotor_cult", o, "cult.urdf", &names);
  ASSERT_EQ(names.size(), 16u);       // 4 discs x 4 knives, one part each
  ASSERT_EQ(t.size(), 16u * 2 * 12);  // a shank and a bent edge part per knife
  // Spec 1.2 / 1.4 by hand: R = 227 mm, hub radius 35 mm, knives 10 mm thick (along the motion)
  // and 20 mm wide, edge l = 70 mm bent 180 - 150 = 30 deg out of the disc plane, shanks 6 mm
  // either side of it. A knife reaches 6 + 70 sin 30 + 10 cos 30 = 49.66 mm from its disc on
  // its side, and 6 - 10 = -4 mm (the shank's far face) on the other.
  const double reach = 0.006 + 0.07 * 0.5 + 0.01 * std::sqrt(3.0) / 2.0;
  std::vector<double> rmin(16, 1.0), rmax(16, 0.0), zlo(16, 1.0), zhi(16, -1.0);
  for (const auto& tri : t) {
    for (const Vec3* v : {&tri.a, &tri.b, &tri.c}) {
      const double r = std::hypot(v->x(), v->z());  // the rotor axis is y
      rmin[tri.part] = std::min(rmin[tri.part], r);
      rmax[tri.part] = std::max(rmax[tri.part], r);
      zlo[tri.part] = std::min(zlo[tri.part], v->y());
      zhi[tri.part] = std::max(zhi[tri.part], v->y());
    }
  }
  // Inner discs 110 mm apart; the outer ones where their outer knives end at 445 / 2 mm.
  const double discs[4] = {0.2225 - reach, 0.055, -0.055, -(0.2225 - reach)};
  std::vector<std::pair<double, double>> bands;
  for (int k = 0; k < 16; ++k) {
    EXPECT_NEAR(rmin[k], std::hypot(0.035, 0.005), 1e-9) << names[k];  // the shank's root
    EXPECT_NEAR(rmax[k], std::hypot(0.227, 0.005), 1e-9) << names[k];  // the edge's corners
    const int blade = std::stoi(names[k].substr(std::string("blade_cult_").size()));
    const double y = discs[blade / 4];
    const double side = (blade % 2 == 0) ? 1.0 : -1.0;  // a disc's knives alternate sides
    const double near = y - side * 0.004, far = y + side * reach;
    EXPECT_NEAR(zlo[k], std::min(near, far), 1e-9) << names[k];
    EXPECT_NEAR(zhi[k], std::max(near, far), 1e-9) << names[k];
    bands.emplace_back(zlo[k], zhi[k]);
  }
  // The knives work 8 x 49.66 = 397.3 mm of the 445 mm width: two gaps of 18.5 mm between
  // the inner and outer discs and one of 10.7 mm in the middle.
  std::sort(bands.begin(), bands.end());
  double covered = 0.0, end = -1.0;
  for (const auto& b : bands) {
    covered += std::max(0.0, b.second - std::max(b.first, end));
    end = std::max(end, b.second);
  }
  EXPECT_NEAR(covered, 8.0 * reach, 1e-9);
  EXPECT_NEAR(bands.back().second, 0.2225, 1e-9);
}
