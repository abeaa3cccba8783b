#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "agri_machine_stack/dem/particles.hpp"
#include "agri_machine_stack/dem/soil_bin.hpp"

namespace agri_machine_stack {
namespace dem {

/// What a strip tiller does to its strip: it loosens the soil there, it does not dig it out.
/// StripSoil marks the tilled soil of the worked strip before the pass, by particle id (the
/// engine reorders its arrays), and says which share of that mass is still in the strip's
/// band after it (VRT: strip_soil_kept_percent).
class StripSoil {
 public:
  StripSoil() = default;
  /// Marks the particles of `species` whose centres lie in `worked` now (the worked length
  /// times the strip's width). `band` is where they count as kept afterwards: the strip's
  /// width over the bin's length (soil pushed along the strip is still in it).
  StripSoil(const Particles& p, const std::vector<int>& species, const Box& worked,
            const Box& band);

  double massBefore() const { return mass_before_; }
  size_t countBefore() const { return count_before_; }
  /// The share (%) of massBefore whose particles' centres lie in the band now. A particle no
  /// longer in the simulation (thrown out of the domain) is not kept. None: nothing marked.
  std::optional<double> keptPercent(const Particles& p) const;

  /// Where the marked soil went (shares in % of massBefore, summing to 100): still in the band
  /// (keptPercent), beside it to +y or to -y within the band's length, or out of the bin (past
  /// either end of the band, or no longer in the simulation, or flagged in `lost`, by particle
  /// index as LostParticles::flags). With the mass-weighted 10th, 50th and 90th percentiles of
  /// the displacement along x, y and z (m) of the marked soil still in the bin: a rotor that
  /// throws its strip's soil to one side or behind it shows it here. None: nothing marked.
  struct Whereabouts {
    double kept = 0, beside_plus_y = 0, beside_minus_y = 0, out_of_bin = 0;
    std::array<std::array<double, 3>, 3> displacement{};  ///< [x, y, z][p10, p50, p90]
  };
  std::optional<Whereabouts> whereabouts(const Particles& p,
                                         const std::vector<uint8_t>& lost = {}) const;

 private:
  std::vector<char> marked_;  ///< by particle id
  std::vector<Vec3> at_;      ///< where each marked particle was, by particle id
  Box band_{0, 0, 0, 0, 0, 0};
  double mass_before_ = 0.0;
  size_t count_before_ = 0;
};

/// A plough body's furrow slice followed particle by particle (PLOW: a body turns its slice
/// over into the furrow beside it; one that pushes it on bulldozes). Marks the particles of
/// `species` whose centres lie in `slice` now, by id, with their positions and whether they
/// lie in the slice's top third (of its marked particles' height range).
class FurrowSlice {
 public:
  FurrowSlice(const Particles& p, const std::vector<int>& species, const Box& slice);

  struct Moved {
    Vec3 displacement = Vec3::Zero();  ///< mass-weighted mean displacement (m)
    double top_z = 0.0;                ///< mean height of the slice's top third (as marked) now (m)
    double middle_z = 0.0;             ///< mean height of the whole slice now: its middle (m)
    size_t particles = 0;              ///< marked particles still in the simulation
  };
  size_t countBefore() const { return count_; }
  /// Where the slice's particles still in the bin are now: `lost` (by particle index, as
  /// LostParticles::flags; empty: none lost) flags those parked outside it. None: none marked
  /// or left.
  std::optional<Moved> moved(const Particles& p, const std::vector<uint8_t>& lost = {}) const;

 private:
  struct Mark {
    bool in = false, top = false;
    Vec3 at = Vec3::Zero();
  };
  std::vector<Mark> marks_;  ///< by particle id
  size_t count_ = 0;
};

/// The mean height (m) of the valid cells of `h` whose centres lie in [x0, x1) x [y0, y1).
/// None: no valid cell there.
std::optional<double> meanLevel(const Heightmap& h, double x0, double x1, double y0, double y1);

/// How loose the soil lies under a surface: the porosity of the columns of the valid cells of
/// `h` whose centres lie in [x0, x1) x [y0, y1), each from `z_floor` up to its cell's height.
/// The soil is the particles of `species` (not flagged in `lost`, by particle index) whose
/// centres lie in a column, each counted whole: 1 - their volume / the columns' volume. A
/// tiller loosens its strip (the porosity rises); soil that packs closer when worked lowers
/// it. None: no column with height above z_floor.
std::optional<double> columnPorosity(const Particles& p, const std::vector<int>& species,
                                     const Heightmap& h, double x0, double x1, double y0, double y1,
                                     double z_floor, const std::vector<uint8_t>& lost = {});

}  // namespace dem
}  // namespace agri_machine_stack
