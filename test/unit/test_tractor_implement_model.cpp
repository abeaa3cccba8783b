// Tractor bicycle model with mounted and trailed implements against closed-form solutions.
#include <gtest/gtest.h>

#include <cmath>

#include "agri_machine_stack/kinematics/tractor_implement_model.hpp"

using namespace agri_machine_stack::kinematics;

namespace {
HitchGeometry geometry(Mount mount, double dh, double l2) {
  HitchGeometry h;
  h.mount = mount;
  h.base_to_hitch.translation() = Eigen::Vector3d(-dh, 0.0, 0.45);
  h.implement_to_hitch.translation() = Eigen::Vector3d(l2, 0.0, 0.45);
  return h;
}
}  // namespace

TEST(TractorImplementModel, StraightPass) {
  TractorImplementModel m(2.4, geometry(Mount::kMounted, 1.0, 0.6));
  m.reset(0.0, {1.0, 2.0, M_PI / 2});
  m.stepBicycle(10.0, 2.0, 0.0);
  EXPECT_NEAR(m.tractorPose().x, 1.0, 1e-9);
  EXPECT_NEAR(m.tractorPose().y, 22.0, 1e-9);
  // The mounted implement origin lies 1.6 m behind the rear axle.
  EXPECT_NEAR(m.odomToImplement().translation().y(), 22.0 - 1.6, 1e-9);
  EXPECT_NEAR(m.implementTwist().linear.y(), 2.0, 1e-12);
}

TEST(TractorImplementModel, SlipReducesGroundSpeed) {
  TractorImplementModel m(2.4, geometry(Mount::kMounted, 1.0, 0.6));
  m.reset(0.0, {});
  m.stepBicycle(5.0, 2.0, 0.0, 0.1);
  EXPECT_NEAR(m.tractorPose().x, 9.0, 1e-9);
}

TEST(TractorImplementModel, MountedToolRunsOnRadiusSqrtR2PlusD2InASteadyTurn) {
  const double L0 = 2.4, delta = 0.25, v = 1.5, d = 1.0 + 0.6;
  const double R = L0 / std::tan(delta);
  TractorImplementModel m(L0, geometry(Mount::kMounted, 1.0, 0.6));
  m.reset(0.0, {});
  for (int i = 1; i <= 300; ++i) {
    m.stepBicycle(0.1 * i, v, delta);
    const Eigen::Vector3d p = m.odomToImplement().translation();
    // Turn centre at (0, R) for a left turn starting at the origin heading +x.
    EXPECT_NEAR(std::hypot(p.x(), p.y() - R), std::sqrt(R * R + d * d), 1e-9);
    EXPECT_NEAR(m.implementTwist().linear.norm(), v / R * std::sqrt(R * R + d * d), 1e-9);
  }
}

TEST(TractorImplementModel, TrailedSteadyTurnMatchesClosedForm) {
  const double L0 = 2.4, dh = 0.6, l2 = 3.0, delta = 0.2;
  const double R = L0 / std::tan(delta);
  TractorImplementModel m(L0, geometry(Mount::kTrailed, dh, l2));
  m.reset(0.0, {});
  m.stepBicycle(200.0, 2.0, delta);
  // R sin(phi) - d_h cos(phi) = L2, solved by hand: phi = atan(dh/R) + asin(L2/sqrt(R^2+dh^2)).
  const double expected = std::atan(dh / R) + std::asin(l2 / std::sqrt(R * R + dh * dh));
  EXPECT_NEAR(m.articulation(), expected, 1e-9);
  EXPECT_NEAR(TractorImplementModel::steadyArticulation(R, dh, l2), expected, 1e-12);
  EXPECT_NEAR(R * std::sin(expected) - dh * std::cos(expected), l2, 1e-12);
  EXPECT_NEAR(m.articulationRate(), 0.0, 1e-9);
  // The implement axle runs on radius sqrt(R^2 + dh^2 - L2^2) about the turn centre.
  const Eigen::Vector3d p = m.odomToImplement().translation();
  const double xc = -R * std::sin(m.tractorPose().yaw) + m.tractorPose().x;
  const double yc = R * std::cos(m.tractorPose().yaw) + m.tractorPose().y;
  EXPECT_NEAR(std::hypot(p.x() - xc, p.y() - yc), std::sqrt(R * R + dh * dh - l2 * l2), 1e-6);
  // A right turn mirrors it.
  TractorImplementModel r(L0, geometry(Mount::kTrailed, dh, l2));
  r.reset(0.0, {});
  r.stepBicycle(200.0, 2.0, -delta);
  EXPECT_NEAR(r.articulation(), -expected, 1e-9);
}

TEST(TractorImplementModel, Rk4IsAccurateAtAnyStepSize) {
  // Straight driving: phi' = -(v/L2) sin(phi), so tan(phi/2) = tan(phi0/2) exp(-v t / L2).
  const double l2 = 3.0, v = 2.0, phi0 = 0.8;
  for (double step : {0.001, 0.05, 2.0, 15.0}) {
    TractorImplementModel m(2.4, geometry(Mount::kTrailed, 0.6, l2));
    m.reset(0.0, {}, phi0);
    for (double t = step; t < 15.0; t += step) m.stepBicycle(t, v, 0.0);
    m.stepBicycle(15.0, v, 0.0);
    const double expected = 2.0 * std::atan(std::tan(phi0 / 2) * std::exp(-v * 15.0 / l2));
    EXPECT_NEAR(m.articulation(), expected, 1e-9) << "step " << step;
  }
}

TEST(TractorImplementModel, JackknifeIsReportedNotHidden) {
  TractorImplementModel m(2.4, geometry(Mount::kTrailed, 0.6, 3.0));
  m.reset(0.0, {}, 0.1);
  EXPECT_FALSE(m.jackknifed());
  m.stepBicycle(20.0, -1.5, 0.0);  // reversing a trailer is unstable
  EXPECT_TRUE(m.jackknifed());
  EXPECT_GT(std::abs(m.articulation()), m.hitch().jackknife_limit);
}

TEST(TractorImplementModel, PoseStreamDrivesTheArticulation) {
  // Feed the poses of a circle of radius R; the articulation converges to the steady value.
  const double R = 12.0, v = 2.0, dh = 0.6, l2 = 3.0;
  TractorImplementModel m(2.4, geometry(Mount::kTrailed, dh, l2));
  m.reset(0.0, {0.0, -R, 0.0});
  for (int i = 1; i <= 2000; ++i) {
    const double t = 0.1 * i, a = v * t / R;
    m.stepToPose(t, {R * std::sin(a), -R * std::cos(a), a}, {v, 0.0, v / R});
  }
  EXPECT_NEAR(m.articulation(), TractorImplementModel::steadyArticulation(R, dh, l2), 1e-8);
  EXPECT_NEAR(m.tractorPose().x, R * std::sin(v * 200.0 / R), 1e-12);
}

TEST(TractorImplementModel, DepthLowersTheImplement) {
  TractorImplementModel m(2.4, geometry(Mount::kMounted, 1.0, 0.6));
  m.reset(0.0, {});
  m.setDepth(0.15);
  EXPECT_NEAR(m.odomToImplement().translation().z(), -0.15, 1e-12);
  m.setDepth(-0.3);  // raised for the headland
  EXPECT_NEAR(m.odomToImplement().translation().z(), 0.3, 1e-12);
}

TEST(TractorImplementModel, BadGeometryIsRejected) {
  EXPECT_THROW(TractorImplementModel(0.0, geometry(Mount::kMounted, 1.0, 0.6)),
               std::invalid_argument);
  EXPECT_THROW(TractorImplementModel(2.4, geometry(Mount::kTrailed, 0.6, 0.0)),
               std::invalid_argument);
  EXPECT_THROW(TractorImplementModel(2.4, geometry(Mount::kMounted, 1.0, 0.6), 0.0),
               std::invalid_argument);
  EXPECT_THROW(TractorImplementModel::steadyArticulation(1.0, 0.2, 3.0), std::domain_error);
  EXPECT_THROW(parseMount("semi"), std::invalid_argument);
  EXPECT_EQ(parseMount("trailed"), Mount::kTrailed);
}

TEST(TractorImplementModel, StepBackwardsInTimeIsIgnored) {
  TractorImplementModel m(2.4, geometry(Mount::kMounted, 1.0, 0.6));
  m.reset(5.0, {});
  m.stepBicycle(4.0, 2.0, 0.0);
  EXPECT_EQ(m.time(), 5.0);
  EXPECT_EQ(m.tractorPose().x, 0.0);
}
