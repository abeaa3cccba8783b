// DEM materials ("species", LIGGGHTS/MercuryDPM style): per-species elastic properties
// apart from pairwise interaction properties, and the effective pair parameters the contact
// models use. ROS-free.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace agri_machine_stack {
namespace dem {

class DemError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Species {
  std::string name;
  double density = 1000.0;      ///< kg/m^3
  double shear_modulus = 1e7;   ///< G (Pa)
  double poisson = 0.3;         ///< nu
  double youngs() const { return 2.0 * shear_modulus * (1.0 + poisson); }
};

struct Interaction {
  double restitution = 0.5;       ///< e
  double friction = 0.5;          ///< static friction mu_s
  double rolling_friction = 0.0;  ///< mu_r (constant directional torque)
  double surface_energy = 0.0;    ///< JKR gamma (J/m^2); 0: plain Hertz normal force
};

/// Effective parameters of one species pair, precomputed (LIGGGHTS "mixing").
struct PairParameters {
  double e_star = 0.0;   ///< 1 / ((1 - nu1^2)/E1 + (1 - nu2^2)/E2)
  double g_star = 0.0;   ///< 1 / (2 (2 - nu1)(1 + nu1)/E1 + 2 (2 - nu2)(1 + nu2)/E2)
  double beta = 0.0;     ///< ln e / sqrt(ln^2 e + pi^2)
  double friction = 0.0;
  double rolling_friction = 0.0;
  double restitution = 0.0;
  double surface_energy = 0.0;   ///< JKR gamma (J/m^2), 0 for Hertz
  double sqrt_st_over_sn = 0.0;  ///< sqrt(S_t / S_n) = sqrt(4 G* / E*) (tangential damping)
};

/// beta = ln e / sqrt(ln^2 e + pi^2); e = 1 gives 0 (no damping).
double dampingRatio(double restitution);

class MaterialTable {
 public:
  /// Adds a species; returns its index. Throws DemError for non-positive properties or a
  /// Poisson ratio outside (-1, 0.5).
  int addSpecies(const Species& s);
  /// Sets the interaction of a pair (symmetric). Throws for e outside (0, 1] or mu < 0.
  void setInteraction(int a, int b, const Interaction& i);
  /// Freezes the table: every pair must have an interaction; precomputes PairParameters.
  void finalise();

  const Species& species(int i) const { return species_.at(static_cast<size_t>(i)); }
  size_t count() const { return species_.size(); }
  int index(const std::string& name) const;  ///< throws DemError naming the species
  const PairParameters& pair(int a, int b) const { return pairs_[static_cast<size_t>(a) * n_ + b]; }
  const Interaction& interaction(int a, int b) const;
  bool finalised() const { return n_ > 0; }

 private:
  std::vector<Species> species_;
  std::vector<Interaction> interactions_;
  std::vector<bool> set_;
  std::vector<PairParameters> pairs_;
  size_t n_ = 0;
};

/// Rayleigh time of a species at radius r: pi r sqrt(rho / G) / (0.1631 nu + 0.8766).
double rayleighTime(const Species& s, double radius);

}  // namespace dem
}  // namespace agri_machine_stack
