// Building blocks of the virtual soil tests (soil_tests.hpp): the sample poured through the
// bed cache and bonded, flat steel plates as meshes, a least-squares line. ROS-free.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "agri_machine_stack/dem/soil_tests.hpp"

namespace agri_machine_stack {
namespace dem {

/// Pours `bed` of the soil into `sim` (a fresh Simulation of soil.materials and soil.sim),
/// from the bed cache when it holds it, storing it there otherwise; the bin's plane walls are
/// added (floor first, then x = 0, x = length, y = 0, y = width). Errors name the scenario.
PouredBed pourSample(const SoilSpec& soil, const BedSpec& bed, Simulation& sim);
/// Bonds the touching pairs the materials bond (none without bonds); checks the time step
/// against the bonds' period (requireStableBonds). Returns the bond count.
size_t bondSample(Simulation& sim, const SoilSpec& soil);
/// Two triangles a-b-c, a-c-d of one part.
std::vector<Triangle> quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                           int part = 0);
/// A static tool of triangles `t` (species `species`) at rest where they are, added to `sim`.
std::shared_ptr<ToolMesh> plate(Simulation& sim, const std::string& name,
                                const std::vector<Triangle>& t, int species);
/// Least-squares line y = first + second x; throws DemError for under 2 distinct x.
std::pair<double, double> lineFit(const std::vector<double>& x, const std::vector<double>& y);
/// progress(done, what) when progress is set.
void report(const TestProgress& progress, double done, const std::string& what);

}  // namespace dem
}  // namespace agri_machine_stack
