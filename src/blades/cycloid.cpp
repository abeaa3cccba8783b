#include "agri_machine_stack/blades/cycloid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace agri_machine_stack {
namespace blades {

double speedRatio(double radius, double omega, double speed) {
  const double w = std::abs(omega), v = std::abs(speed);
  if (w == 0.0) return 0.0;
  if (v == 0.0) return kInf;
  return radius * w / v;
}

double cuttingPitch(double speed, double omega, int z) {
  if (z < 1) throw std::invalid_argument("blades per disc must be >= 1");
  const double w = std::abs(omega), v = std::abs(speed);
  if (v == 0.0) return 0.0;
  if (w == 0.0) return kInf;
  return 2.0 * M_PI * v / (z * w);
}

double ridgeHeight(double radius, double lambda, int z, Sense sense) {
  if (z < 1) throw std::invalid_argument("blades per disc must be >= 1");
  if (std::isinf(lambda)) return 0.0;
  const double denom = sense == Sense::kDownCut ? lambda - 1.0 : lambda + 1.0;
  double beta = denom > 0.0 ? M_PI / (z * denom) : M_PI;
  beta = std::min(beta, M_PI);
  return radius * (1.0 - std::cos(beta));
}

double speedRatioFromRidge(double radius, double h, int z, Sense sense) {
  const double beta = std::acos(1.0 - h / radius);
  return M_PI / (z * beta) + (sense == Sense::kDownCut ? 1.0 : -1.0);
}

double ridgeHeightExact(double radius, double lambda, int z, Sense sense) {
  if (std::isinf(lambda)) return 0.0;
  if (!(lambda > 0.0)) return 2.0 * radius;
  const double s = sense == Sense::kDownCut ? 1.0 : -1.0;
  const double rhs = M_PI / (z * lambda);
  // g(beta) = sin(beta) - s beta / lambda - rhs; the root is the first one above 0.
  auto g = [&](double b) { return std::sin(b) - s * b / lambda - rhs; };
  // g is increasing from g(0) = -rhs while cos(beta) > s / lambda; find that peak first.
  const double c = s / lambda;
  const double peak = c >= 1.0 ? 0.0 : std::acos(std::max(-1.0, c));
  if (!(peak > 0.0) || g(peak) < 0.0) return 2.0 * radius;
  double lo = 0.0, hi = peak;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) < 0.0 ? lo : hi) = mid;
  }
  return radius * (1.0 - std::cos(0.5 * (lo + hi)));
}

double tipSpeedMin(double radius, double omega, double speed) {
  return std::abs(radius * std::abs(omega) - std::abs(speed));
}

double tipSpeedMax(double radius, double omega, double speed) {
  return radius * std::abs(omega) + std::abs(speed);
}

}  // namespace blades
}  // namespace agri_machine_stack
