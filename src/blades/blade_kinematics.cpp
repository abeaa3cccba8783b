#include "agri_machine_stack/blades/blade_kinematics.hpp"

#include <cmath>

namespace agri_machine_stack {
namespace blades {

double wrapTwoPi(double a) {
  double w = std::fmod(a, 2.0 * M_PI);
  if (w < 0.0) w += 2.0 * M_PI;
  if (w >= 2.0 * M_PI) w = 0.0;
  return w;
}

Eigen::Isometry3d rotorPose(const machine::RotorGeometry& rotor,
                            const Eigen::Isometry3d& odom_to_implement, double angle) {
  Eigen::Isometry3d spin = Eigen::Isometry3d::Identity();
  spin.linear() = Eigen::AngleAxisd(angle, rotor.axis).toRotationMatrix();
  return odom_to_implement * rotor.implement_to_rotor * spin;
}

namespace {

/// Travel direction in the rotor plane: the axis point's velocity, or the implement's x
/// axis projected onto the plane when standing still.
Eigen::Vector3d travelDirection(const Eigen::Vector3d& v_perp, const Eigen::Vector3d& axis,
                                const Eigen::Isometry3d& odom_to_implement) {
  if (v_perp.norm() > 1e-9) return v_perp.normalized();
  Eigen::Vector3d x = odom_to_implement.linear().col(0);
  x -= x.dot(axis) * axis;
  return x.norm() > 1e-9 ? x.normalized() : Eigen::Vector3d(x);
}

Sense judgeSense(const machine::RotorGeometry& r, const Eigen::Vector3d& axis, double rate,
                 const Eigen::Vector3d& travel) {
  if (r.axis_kind == machine::AxisKind::kVertical) return Sense::kDownCut;  // worse side
  Eigen::Vector3d down(0.0, 0.0, -1.0);
  down -= down.dot(axis) * axis;
  if (down.norm() < 1e-9) return Sense::kDownCut;
  const Eigen::Vector3d v_bottom = (rate * axis).cross(down.normalized());
  return v_bottom.dot(travel) <= 0.0 ? Sense::kDownCut : Sense::kUpCut;
}

void soilArc(const Eigen::Vector3d& centre, const Eigen::Vector3d& u, const Eigen::Vector3d& w,
             double radius, double rate, double ground, BladeTipState& b) {
  const double a = radius * u.z(), bb = radius * w.z();
  const double m = std::hypot(a, bb);
  const double c = centre.z() - ground;
  if (c - m >= 0.0) {
    b.contact = SoilContact::kNever;
  } else if (c + m <= 0.0) {
    b.contact = SoilContact::kAlways;
  } else {
    // z(beta) - ground = c + m cos(beta - beta0) = 0; z falls with beta at beta0 + delta.
    const double beta0 = std::atan2(bb, a);
    const double delta = std::acos(-c / m);
    const bool forward = rate >= 0.0;
    b.contact = SoilContact::kArc;
    b.entry_angle = wrapTwoPi(forward ? beta0 + delta : beta0 - delta);
    b.exit_angle = wrapTwoPi(forward ? beta0 - delta : beta0 + delta);
  }
}

}  // namespace

BladeStates computeBladeStates(const machine::ImplementDescription& implement,
                               const ImplementState& st,
                               const std::map<std::string, JointMotion>& joints) {
  BladeStates out;
  const Eigen::Isometry3d& o_i = st.odom_to_implement;
  const Eigen::Isometry3d i_o = o_i.inverse();
  const Eigen::Matrix3d r_io = o_i.linear().transpose();
  const Eigen::Vector3d p_impl = o_i.translation();
  for (const auto& rotor : implement.rotors) {
    JointMotion jm;
    auto it = joints.find(rotor.joint);
    if (it != joints.end()) jm = it->second;
    const Eigen::Isometry3d o_r = rotorPose(rotor, o_i, jm.angle);
    const Eigen::Isometry3d o_r0 = o_i * rotor.implement_to_rotor;  // non-spinning frame
    const Eigen::Vector3d axis = o_r.linear() * rotor.axis;
    const Eigen::Vector3d p_c = o_r.translation();
    const Eigen::Vector3d v_c = st.linear + st.angular.cross(p_c - p_impl);
    const Eigen::Vector3d omega = st.angular + jm.rate * axis;
    const Eigen::Vector3d v_perp = v_c - v_c.dot(axis) * axis;

    RotorFigures f;
    f.rotor = rotor.joint;
    f.axis_kind = rotor.axis_kind;
    f.radius = rotor.radius;
    f.blades_per_disc = rotor.blades_per_disc;
    f.angle = wrapTwoPi(jm.angle);
    f.omega = std::abs(jm.rate);
    f.forward_speed = v_perp.norm();
    f.sense = judgeSense(rotor, axis, jm.rate, travelDirection(v_perp, axis, o_i));
    f.speed_ratio = speedRatio(f.radius, f.omega, f.forward_speed);
    f.cutting_pitch = cuttingPitch(f.forward_speed, f.omega, f.blades_per_disc);
    f.ridge_height = (f.omega == 0.0 && f.forward_speed == 0.0)
                         ? 0.0
                         : ridgeHeight(f.radius, f.speed_ratio, f.blades_per_disc, f.sense);
    f.tip_speed_min = tipSpeedMin(f.radius, f.omega, f.forward_speed);
    f.tip_speed_max = tipSpeedMax(f.radius, f.omega, f.forward_speed);
    out.rotors.push_back(f);

    const Eigen::Vector3d u = o_r0.linear() * rotor.ref_u;
    const Eigen::Vector3d w = o_r0.linear() * rotor.ref_w;
    for (const auto& bg : rotor.blades) {
      BladeTipState b;
      b.blade = bg.link;
      b.rotor = rotor.joint;
      b.radius = bg.radius;
      b.phase = bg.phase;
      b.position_angle = wrapTwoPi(jm.angle + bg.phase);
      b.position_odom = o_r * bg.tip_in_rotor;
      b.velocity_odom = v_c + omega.cross(b.position_odom - p_c);
      b.position_implement = i_o * b.position_odom;
      b.velocity_implement = r_io * b.velocity_odom;
      b.tip_speed = b.velocity_odom.norm();
      b.depth = st.ground_z - b.position_odom.z();
      b.in_soil = b.depth > 0.0;
      const Eigen::Vector3d centre = o_r0 * (bg.axial * rotor.axis);
      soilArc(centre, u, w, bg.radius, jm.rate, st.ground_z, b);
      out.blades.push_back(b);
    }
  }
  return out;
}

}  // namespace blades
}  // namespace agri_machine_stack
