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
