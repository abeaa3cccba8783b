#include <gtest/gtest.h>

#include <cmath>

#include "agri_machine_stack/kinematics/joint_integrator.hpp"

using namespace agri_machine_stack;

TEST(JointIntegrator, PoweredJointAngleIsRateTimesStamp) {
  kinematics::JointIntegrator j;
  j.addPowered("r", 3.0);
  j.reset(10.0);  // started late: angle is still rate * t
  EXPECT_NEAR(j.joints().at("r").angle, std::fmod(30.0, 2 * M_PI), 1e-12);
  for (int i = 1; i <= 100; ++i) {
    j.advance(10.0 + 0.01 * i, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(),
              Eigen::Vector3d::Zero());
  }
  EXPECT_NEAR(j.joints().at("r").angle, std::fmod(33.0, 2 * M_PI), 1e-9);
  EXPECT_THROW(j.setRate("nope", 1.0), std::out_of_range);
}

TEST(JointIntegrator, WheelRollsWithoutSlip) {
  machine::WheelGeometry w;
  w.joint = "wj";
  w.radius = 0.27;
  w.parent_to_wheel.translation() = Eigen::Vector3d(0.0, 1.0, 0.27);
  kinematics::JointIntegrator j;
  j.addWheel(w);
  j.reset(0.0);
  // Root moving at 2 m/s and turning at 0.5 rad/s: the wheel 1 m to the left moves at
  // 2 - 0.5 * 1 = 1.5 m/s, so it spins at 1.5 / 0.27 rad/s about +y.
  j.advance(1.0, Eigen::Matrix3d::Identity(), Eigen::Vector3d(2.0, 0, 0),
            Eigen::Vector3d(0, 0, 0.5));
  EXPECT_NEAR(j.joints().at("wj").rate, 1.5 / 0.27, 1e-12);
}

TEST(JointIntegrator, AngleAtAStampDoesNotDependOnTheStart) {
  // A replayed bag starts later than the live run; the rotor angle at a shared stamp must
  // be the same, even at wall-clock stamps near 1.8e9 s.
  kinematics::JointIntegrator live, replay;
  live.addPowered("r", 29.4786);
  replay.addPowered("r", 29.4786);
  const double t0 = 1797136000.0;
  live.reset(t0);
  replay.reset(t0 + 3.21);
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d z = Eigen::Vector3d::Zero();
  for (int i = 1; i <= 500; ++i) live.advance(t0 + 0.02 * i, I, z, z);
  for (int i = 161; i <= 500; ++i) replay.advance(t0 + 0.02 * i, I, z, z);
  EXPECT_EQ(live.joints().at("r").angle, replay.joints().at("r").angle);
}

TEST(JointIntegrator, RateChangeKeepsTheAngleContinuous) {
  kinematics::JointIntegrator j;
  j.addPowered("r", 2.0);
  j.reset(0.0);
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d z = Eigen::Vector3d::Zero();
  j.advance(1.0, I, z, z);
  EXPECT_NEAR(j.joints().at("r").angle, 2.0, 1e-12);
  j.setRate("r", -1.0);
  EXPECT_NEAR(j.joints().at("r").angle, 2.0, 1e-12);
  j.advance(1.5, I, z, z);
  EXPECT_NEAR(j.joints().at("r").angle, 1.5, 1e-12);
}
