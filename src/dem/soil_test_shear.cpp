// The direct shear box (soil_tests.hpp: shearTest).
//
// Box side L, height H = L / 2, split at z = H / 2; x is the shear direction. The upper half
// stands a gap of 0.8 smallest particle radii above the lower one (as a laboratory box is
// opened before shearing): its plates' lower edges would otherwise plough the lower half's
// top particles, a resistance that does not grow with the normal stress (a false cohesion of
// its own); the gap is narrower than any particle. The lower half
// (floor plane, four side plates up to H / 2, and a flange at H / 2 ahead of it that carries
// the upper half's soil once it has moved past the lower box) stays put; the upper half (four
// side plates from the gap up, a skirt at the gap's height behind it that closes the lower box as
// the upper one moves off it) and the lid move along x at the shear speed. The lid is a loading
// platen: a dead load sigma A on a mass M (the sample's), damped with a 2 ms velocity time
// constant and never faster than 0.1 m/s, so that it comes to rest where the soil carries
// exactly sigma A (the sample's own spring makes a damping ratio of about 0.6 for the VRT
// soil), and rises or sinks freely as the soil dilates or contracts under shear.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "agri_machine_stack/dem/soil_sample.hpp"

namespace agri_machine_stack {
namespace dem {
namespace {

constexpr double kLidSpeed = 0.1;     ///< m/s: the lid's largest speed
constexpr double kLidDamping = 2e-3;  ///< s: velocity time constant of the lid's damping
constexpr double kHold = 0.02;        ///< s the normal stress stays within 5 % before shearing

struct ShearBox {
  std::vector<std::shared_ptr<ToolMesh>> upper;  ///< moving: side plates and skirt
  std::shared_ptr<ToolMesh> lid;
  double area = 0.0;
  /// Places the moving parts at displacement dx, lid height z, with their velocities.
  void place(double dx, double z, double vx, double vz) const {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Vec3(dx, 0, 0);
    for (const auto& m : upper) m->setMotion(pose, Vec3(vx, 0, 0), Vec3::Zero());
    pose.translation() = Vec3(dx, 0, z);
    lid->setMotion(pose, Vec3(vx, 0, vz), Vec3::Zero());
  }
  double normalStress() const { return lid->force.z() / area; }
  /// The soil's resistance to the motion (along -x on the moving parts) over the box area.
  double shearStress() const {
    double fx = lid->force.x();
    for (const auto& m : upper) fx += m->force.x();
    return -fx / area;
  }
};

/// Replaces the pour's side walls by the box's plates; returns the moving parts.
ShearBox buildBox(Simulation& sim, double L, double H, double dmax, double d, double gap, int steel,
                  double lid_z) {
  sim.keepWalls(1);  // the floor stays
  const double h = 0.5 * H, top = H + 2.0 * L, e = d;
  const double u = h + gap;  // the upper half's lower edge
  plate(sim, "lower x0", quad({0, 0, 0}, {0, L, 0}, {0, L, h}, {0, 0, h}), steel);
  plate(sim, "lower x1", quad({L, 0, 0}, {L, L, 0}, {L, L, h}, {L, 0, h}), steel);
  plate(sim, "lower y0", quad({0, 0, 0}, {L, 0, 0}, {L, 0, h}, {0, 0, h}), steel);
  plate(sim, "lower y1", quad({0, L, 0}, {L, L, 0}, {L, L, h}, {0, L, h}), steel);
  plate(sim, "flange",
        quad({L, -e, h}, {L + dmax + e, -e, h}, {L + dmax + e, L + e, h}, {L, L + e, h}), steel);
  ShearBox b;
  b.area = L * L;
  b.upper.push_back(
      plate(sim, "upper x0", quad({0, 0, u}, {0, L, u}, {0, L, top}, {0, 0, top}), steel));
  b.upper.push_back(
      plate(sim, "upper x1", quad({L, 0, u}, {L, L, u}, {L, L, top}, {L, 0, top}), steel));
  b.upper.push_back(
      plate(sim, "upper y0", quad({0, 0, u}, {L, 0, u}, {L, 0, top}, {0, 0, top}), steel));
  b.upper.push_back(
      plate(sim, "upper y1", quad({0, L, u}, {L, L, u}, {L, L, top}, {0, L, top}), steel));
  b.upper.push_back(
      plate(sim, "skirt",
            quad({-dmax - e, -e, u}, {0, -e, u}, {0, L + e, u}, {-dmax - e, L + e, u}), steel));
  const double g = 1e-3;  // the lid clears the side plates
  b.lid =
      plate(sim, "lid", quad({g, g, 0}, {L - g, g, 0}, {L - g, L - g, 0}, {g, L - g, 0}), steel);
  b.place(0, lid_z, 0, 0);
  return b;
}

}  // namespace

void ShearPeak::add(double displacement, double shear_stress, double normal_stress) {
  x_.push_back(displacement);
  tau_.push_back(shear_stress);
  sigma_.push_back(normal_stress);
  const size_t k = x_.size();
  if (k < w_) return;
  double s = 0.0, m = 0.0;
  for (size_t q = k - w_; q < k; ++q) {
    s += tau_[q];
    m += sigma_[q];
  }
  s /= static_cast<double>(w_);
  if (!found_ || s > stress_) {
    found_ = true;
    stress_ = s;
    normal_ = m / static_cast<double>(w_);
    at_ = x_[k - w_ + w_ / 2];
    end_ = x_[k - 1];
  }
}

ShearResult shearTest(const SoilSpec& soil, const ShearOptions& opt, const TestProgress& progress) {
  if (opt.normal_stress.size() < 3) {
    throw DemError("shear: needs 3 or more normal stresses (--normal-stress), not " +
                   std::to_string(opt.normal_stress.size()));
  }
  for (double s : opt.normal_stress) {
    if (!(s > 0) || !std::isfinite(s))
      throw DemError("shear: a normal stress must be > 0 Pa, not " + std::to_string(s));
  }
  const double d = soil.meanDiameter();
  const double L = opt.length > 0 ? opt.length : std::max(0.1, 12.0 * d);
  const double H = 0.5 * L;
  // A travel asked for is run as asked. By default the shear runs 20 % of the side and goes on,
  // up to 45 %, while the stress still rises: a stiff bonded clay peaks late.
  const bool fixed_travel = opt.displacement > 0;
  const double dmax = fixed_travel ? opt.displacement : 0.2 * L;
  const double dcap = fixed_travel ? dmax : 0.45 * L;
  if (!(opt.speed > 0) || !(opt.consolidate_max > 0)) {
    throw DemError("shear: needs speed > 0 m/s and a consolidation time > 0 s");
  }
  if (!(dmax < 0.5 * L)) {
    throw DemError("shear: the travel (--displacement) " + std::to_string(dmax) +
                   " m must be below half the box side (" + std::to_string(0.5 * L) + " m)");
  }
  BedSpec bed = soil.bed;
  bed.length = bed.width = L;
  bed.tilled_depth = H;
  bed.pan_depth = 0.0;
  ShearResult out;
  const size_t n = opt.normal_stress.size();
  for (size_t q = 0; q < n; ++q) {
    const double sigma = opt.normal_stress[q];
    const std::string what = "normal stress " + std::to_string(static_cast<long>(sigma)) + " Pa";
    report(progress, static_cast<double>(q) / n, what + ": sample");
    Simulation sim(soil.materials, soil.sim);
    pourSample(soil, bed, sim);
    out.bonds = bondSample(sim, soil);
    out.particles = sim.particles().size();
    double top = 0;
    for (size_t i = 0; i < sim.particles().size(); ++i)
      top = std::max(top, sim.particles().z[i] + sim.particles().radius[i]);
    double z = top + 1e-3;
    ShearBox box = buildBox(sim, L, H, dcap, d, 0.8 * soil.bed.radius_min, soil.wall, z);
    sim.setDomain(Vec3(-L, -L, -0.05), Vec3(2 * L, 2 * L, 3 * L));
    const double dt = sim.dt();
    double mass = 0.0;
    for (size_t i = 0; i < sim.particles().size(); ++i) mass += sim.particles().mass[i];
    // The lid's motion (semi-implicit Euler on its own mass) from the soil's force on it in
    // the step before; `filtered` (0.5 ms time constant) only decides when the stress holds.
    double vz = 0.0, filtered = 0.0;
    const double alpha = std::min(1.0, dt / 5e-4);
    auto servo = [&](double vx, double dx) {
      const double a = (box.lid->force.z() - sigma * box.area) / mass - 2.0 * vz / kLidDamping;
      vz = std::clamp(vz + a * dt, -kLidSpeed, kLidSpeed);
      z += vz * dt;
      box.place(dx, z, vx, vz);
      sim.step();
      filtered += alpha * (box.normalStress() - filtered);
    };
    double held = 0.0, t = 0.0;
    while (held < kHold && t < opt.consolidate_max) {
      servo(0.0, 0.0);
      t += dt;

      held = std::abs(filtered - sigma) <= 0.05 * sigma ? held + dt : 0.0;
    }
    if (held < kHold) {
      std::cerr << "[calibrate] warning: shear: " << what << " not held within 5 % after "
                << opt.consolidate_max << " s (measured " << filtered << " Pa)\n";
    }
    report(progress, (q + 0.2) / n, what + ": shearing");
    ShearCurve c;
    c.normal_stress = sigma;
    const size_t broken0 = sim.topology().brokenBonds();
    double dx = 0.0, tau_sum = 0.0, sig_sum = 0.0;
    long samples = 0;
    const double record = 1e-4;  // m of displacement per recorded point
    double next = record;
    // The peak of the 1 mm moving average, and the normal stress the lid measured over it.
    ShearPeak peak(static_cast<size_t>(std::lround(1e-3 / record)));
    while (dx < dmax || (dx < dcap && peak.rising(dx))) {
      dx += opt.speed * dt;
      servo(opt.speed, dx);
      tau_sum += box.shearStress();
      sig_sum += box.normalStress();
      ++samples;
      if (dx >= next) {
        c.displacement.push_back(dx);
        c.shear_stress.push_back(tau_sum / samples);
        c.measured_normal_stress.push_back(sig_sum / samples);
        c.broken_bonds.push_back(sim.topology().brokenBonds() - broken0);
        peak.add(dx, c.shear_stress.back(), c.measured_normal_stress.back());
        tau_sum = sig_sum = 0.0;
        samples = 0;
        next += record;
        if (c.displacement.size() % 10 == 0)
          report(progress, (q + 0.2 + 0.8 * std::min(1.0, dx / dmax)) / n, what + ": shearing");
      }
    }
    c.peak_shear_stress = peak.stress();
    c.peak_normal_stress = peak.normalStress();
    c.peak_displacement = peak.at();
    // A stress still rising at the end of the travel has no peak yet: the sample has not
    // failed, and the last value is only a lower bound of its strength.
    c.peaked = !peak.rising(dx);
    if (!c.peaked) {
      std::ostringstream m;  // its own stream: std::cerr keeps its number format
      m << "[calibrate] warning: shear: " << what << ": the stress still rises at the end of the "
        << std::fixed << std::setprecision(0) << 1e3 * dx
        << " mm travel (no peak: the peak is only a lower bound of the strength)\n";
      std::cerr << m.str();
    }
    out.curves.push_back(std::move(c));
  }
  std::vector<double> sig, tau;
  for (const auto& c : out.curves) {
    sig.push_back(c.peak_normal_stress);
    tau.push_back(c.peak_shear_stress);
  }
  std::tie(out.cohesion, out.friction_angle_deg) = mohrCoulomb(sig, tau);
  report(progress, 1.0, "measured");
  return out;
}

}  // namespace dem
}  // namespace agri_machine_stack
