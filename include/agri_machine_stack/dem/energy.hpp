// The energy of a DEM state, kept apart from the engine: an account read from the
// simulation's public state, never part of a step. Kinetic energy (translational and
// rotational; a clump counts as one body), gravitational energy relative to z = 0, and the
// elastic energy stored in the Hertz contacts of pairs and walls. ROS-free.
#pragma once

#include "agri_machine_stack/dem/simulation.hpp"

namespace agri_machine_stack {
namespace dem {

struct EnergyAccount {
  double kinetic = 0.0;        ///< J
  double gravitational = 0.0;  ///< J, relative to z = 0
  double elastic = 0.0;        ///< J in the Hertz contacts (pairs and walls)
  double total() const { return kinetic + gravitational + elastic; }

  /// Every part of the account.
  static EnergyAccount of(const Simulation& sim);
  /// The kinetic part alone (what settling checks every step: cheaper than of()).
  static double kineticOf(const Simulation& sim);
};

}  // namespace dem
}  // namespace agri_machine_stack
