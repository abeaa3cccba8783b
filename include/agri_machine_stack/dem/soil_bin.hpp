// Soil-bin set-up and measurement: a layered bed generated on a jittered lattice and settled
// under gravity, straw laid at a mass per area, and the bin's measurements (surface
// heightmap, straw in measuring boxes, tracer-layer masses, clod sizes, VTK frames). ROS-free.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "agri_machine_stack/dem/simulation.hpp"

namespace agri_machine_stack {
namespace dem {

struct BedSpec {
  double length = 0.4, width = 0.25;  ///< m, x and y
  double tilled_depth = 0.15;         ///< m
  double pan_depth = 0.03;            ///< m, below the tilled layer
  double radius_min = 0.0045, radius_max = 0.0055;
  double tilled_porosity = 0.5, pan_porosity = 0.4;
  uint64_t seed = 1;
};

struct BedInfo {
  size_t first = 0, count = 0;  ///< particle index range of the bed
  /// The lattice's porosities (generateBed only; a poured bed's are in PouredBed).
  double generated_porosity_tilled = 0.0;
  double generated_porosity_pan = 0.0;
};

/// A jittered lattice bed, for the benchmark against LIGGGHTS only (both codes start from the
/// same positions): floor and side walls (species `wall`), the pan (species `pan`) from z = 0
/// to pan_depth, the tilled layer (species `tilled`) above it. The lattice step gives the
/// porosity but never comes closer than touching. Soil bins pour their beds instead
/// (bed_builder.hpp: pourBed).
BedInfo generateBed(Simulation& sim, const BedSpec& spec, int tilled, int pan, int wall);

/// Opens the bin's start for a tool to enter: the x = 0 end wall is moved far off (its index
/// kept), and what stays of it is a sill, a static plate of species `species` across the bin
/// (y from 0 to `width`) from the floor to `sill_top` (m; none when `sill_top` <= 0). The sill
/// holds the soil below the tool's reach, and what is bonded to it, from sliding out of the
/// open end. Returns the sill (null for none).
std::shared_ptr<ToolMesh> openEntry(Simulation& sim, double width, double sill_top, int species);

/// Opens the bin's far end (the x = `length` end wall) as openEntry opens its start, for a tool
/// to drive on out of the bin: the measuring frames then see the pass as a field does, not the
/// hole a tool leaves where it stops. Returns the sill (null for none).
std::shared_ptr<ToolMesh> openExit(Simulation& sim, double length, double width, double sill_top,
                                   int species);

/// Digs out, before the bed is bonded, the free particles whose centres lie in `region`
/// (a plough's open furrow: the soil the last pass turned out of it). The others keep their
/// order and state; ids are given anew in that order (0, 1, ...), so per-particle data kept by
/// id must be made after. Returns the number removed. Throws DemError when the simulation
/// holds bonds or clumps (their indices would no longer match).
size_t digOut(Simulation& sim, const struct Box& region);

/// Steps until the mean kinetic energy per particle drops below `ke_per_particle` (J) or
/// `max_time` passes; returns the settling time. (Stated criterion of the issue.)
double settle(Simulation& sim, double ke_per_particle, double max_time);

struct StrawSpec {
  double mass_per_area = 0.74962;  ///< kg/m^2 (749.62 g/m^2)
  std::vector<double> lengths{0.05, 0.10, 0.15};
  double diameter = 0.008;
  double sphere_spacing =
      0.005;  ///< centre spacing (the studies' straw chains: 8 mm spheres 5 mm apart)
  double x0 = 0.0, x1 = 0.4, y0 = 0.0, y1 = 0.25;  ///< region
  uint64_t seed = 2;
};

/// Lays straw clumps (random position and yaw, cycling through the lengths) above the
/// current surface until the mass per area is reached; returns the straw count.
size_t layStraw(Simulation& sim, const StrawSpec& spec, int straw_species);

/// The surface as a profilometer sees it: over a regular grid (cell size h from (x0, y0)), a
/// vertical probe comes down through each cell's centre, and the height is where it first
/// meets a sphere of the given species (ray-sphere intersection; a probe of radius
/// probe_radius touches a sphere where their centres are r + probe_radius apart, and its
/// lowest point gives the height). A probe that meets no sphere stops on the bin floor, z = 0:
/// no cell is empty (every `valid` is true).
struct Heightmap {
  double x0 = 0, y0 = 0, cell = 0.01;
  int nx = 0, ny = 0;
  std::vector<double> height;
  std::vector<bool> valid;
};
/// Particles faster than max_speed (m/s) are in flight, not surface, and are left out.
/// Throws DemError for cell <= 0 or probe_radius < 0.
Heightmap surfaceHeightmap(const Simulation& sim, double x0, double x1, double y0, double y1,
                           double cell, const std::vector<int>& species, double max_speed = 1e300,
                           double probe_radius = 0.0);

/// The mean height of the heightmap's valid cells (m); none when no cell is valid.
std::optional<double> meanHeight(const Heightmap& h);

struct Box {
  double x0, x1, y0, y1, z0, z1;
  bool contains(const Vec3& p) const {
    return p.x() >= x0 && p.x() < x1 && p.y() >= y0 && p.y() < y1 && p.z() >= z0 && p.z() < z1;
  }
};
/// Straw clumps whose centre of mass lies in the box: count and mass.
std::pair<size_t, double> strawInBox(const Simulation& sim, const Box& box);

/// Equivalent diameters (m) and masses (kg) of the bonded clusters of the given species.
void clodSizes(const Simulation& sim, const std::vector<int>& species,
               std::vector<double>& diameters, std::vector<double>& masses);

/// The soil of `species` inside `box`, clod by clod (a clod: a bonded cluster of particles, its
/// size from every particle of it, those lost from the bin included): each clod with soil in
/// the box gives its equivalent diameter (m) and the mass of its particles inside the box (kg),
/// in cluster order. `all` is the mass inside, `fine` the part of it in clods under `fine_d`
/// (m), both summed particle by particle in particle order.
struct ClodsInBox {
  std::vector<double> d, m;
  double fine = 0.0, all = 0.0;
};
ClodsInBox clodsInBox(const Simulation& sim, const std::vector<int>& species, const Box& box,
                      double fine_d);

/// Legacy VTK POLYDATA of the particles (radius, species, velocity), for ParaView.
void writeVtk(const Simulation& sim, const std::string& path);

}  // namespace dem
}  // namespace agri_machine_stack
