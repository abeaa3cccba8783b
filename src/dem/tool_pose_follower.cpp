#include "agri_machine_stack/dem/tool_pose_follower.hpp"

#include <cmath>
#include <string>

#include "agri_machine_stack/dem/species.hpp"

namespace agri_machine_stack {
namespace dem {

void ToolPoseFollower::add(double t, const Eigen::Isometry3d& pose) {
  if (!std::isfinite(t) || !pose.matrix().allFinite())
    throw DemError("tool pose sample: a non-finite time or pose");
  if (count_ > 0) {
    const double dt = t - t_;
    if (!(dt > 0)) {
      throw DemError("tool pose sample at t = " + std::to_string(t) +
                     " s is not after the previous one (" + std::to_string(t_) + " s)");
    }
    linear_ = (pose.translation() - pose_.translation()) / dt;
    const Eigen::AngleAxisd turn(pose.linear() * pose_.linear().transpose());
    angular_ = turn.axis() * (turn.angle() / dt);
  }
  t_prev_ = t_;
  prev_ = pose_;
  t_ = t;
  pose_ = pose;
  ++count_;
}

Eigen::Isometry3d ToolPoseFollower::poseAt(double t) const {
  if (!ready()) throw DemError("tool pose: two samples are needed before the tool can move");
  const double h = t - t_prev_;
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  const double w = angular_.norm();
  p.linear() = (w > 0 ? Eigen::AngleAxisd(w * h, angular_ / w).toRotationMatrix()
                      : Eigen::Matrix3d::Identity()) *
               prev_.linear();
  p.translation() = prev_.translation() + linear_ * h;
  return p;
}

Eigen::Matrix3d spinAbout(const Eigen::Matrix3d& r, const Vec3& axis) {
  const Eigen::Quaterniond q(r);
  const Vec3 a = axis.normalized();
  Eigen::Quaterniond twist(q.w(), 0.0, 0.0, 0.0);
  twist.vec() = q.vec().dot(a) * a;
  if (twist.norm() < 1e-12) return Eigen::Matrix3d::Identity();
  return twist.normalized().toRotationMatrix();
}

Eigen::Isometry3d quantisedPose(const Eigen::Isometry3d& pose) {
  auto snap = [](double v, double grid) { return std::round(v / grid) * grid; };
  Eigen::Quaterniond q(pose.linear());
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  for (int k = 0; k < 4; ++k) q.coeffs()[k] = snap(q.coeffs()[k], kQuatGrid);
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = q.normalized().toRotationMatrix();
  for (int k = 0; k < 3; ++k) out.translation()[k] = snap(pose.translation()[k], kPoseGridM);
  return out;
}

}  // namespace dem
}  // namespace agri_machine_stack
