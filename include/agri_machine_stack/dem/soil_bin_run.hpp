// One soil-bin pass as a scenario file describes it (config/dem/*.yaml): the bed generated
// and settled, straw laid, the rotor added, and the bin's measurements after the pass
// (surface heightmap, straw boxes, tracer layers, clods, flatness). ROS-free: `agri dem run`
// drives the rotor by the scenario's own speed and rotor speed, dem_soil_node drives it from
// tf. Both share this class so that a scenario means the same in both.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "agri_machine_stack/dem/bed_builder.hpp"
#include "agri_machine_stack/dem/bin_rotor.hpp"
#include "agri_machine_stack/dem/bond_step.hpp"  // requireStableBonds
#include "agri_machine_stack/dem/materials_yaml.hpp"
#include "agri_machine_stack/dem/seed_placement.hpp"
#include "agri_machine_stack/dem/soil_bin.hpp"
#include "agri_machine_stack/dem/strip_soil.hpp"

namespace agri_machine_stack {
namespace dem {

/// The scenario's numbers (keys and defaults: config/dem/vrt_soil_bin.yaml).
struct SoilBinConfig {
  std::string file, folder, materials;
  SimulationOptions sim;
  ActiveRegionOptions window;
  BedSpec bed;
  double settle_ke = 1e-8, settle_max = 0.4, straw_time = 0.15;
  double compact_max = 0.4;  ///< s simulated of frictionless compaction per layer, at most
  bool has_straw = false;
  StrawSpec straw;
  /// Seeds dropped into the bin after the pass (dem_soil_node with seed_row): the materials
  /// need a "seed" species.
  struct Seeding {
    double diameter = 0.0065, density = 1200.0;  ///< m, kg/m^3
    double clearance = 0.001;                    ///< m above whatever lies at the landing point
    double settle_s = 0.15;  ///< s simulated after the last seed, before they are measured
    double in_flight = 1.0;  ///< m/s: faster soil is in flight, not what a seed lands on
    /// `agri dem run` only: after the pass, row unit `row` of the implement URDF (tool.urdf)
    /// opens its furrow along the band and seeds it (SeedingPass). 0: no seeding run.
    int row = 0;
    std::string urdf;               ///< the implement URDF with the row (default: tool.urdf)
    double spacing = 0.0;           ///< m, the meter's set spacing Xr (0: the crop's default)
    double rest_speed = 0.01;       ///< m/s: every seed slower than this is at rest
    double max_settle_s = 1.0;      ///< s after the opener is lifted, at most
    double depth_footprint = 0.02;  ///< m: the surface a seed's depth is read from (SeedDepth)
  };
  std::optional<Seeding> seeding;
  YAML::Node tool;
  double depth = 0.15, distance = 0.3, strip_width = 0.25, box_length = 0.1, land_s = 0.1;
  /// The worked length (boxes, flatness lines, the strip's soil) starts this far into the bin
  /// at least (m): the entry zone the studies leave out of their frames.
  double entry_length = 0.0;
  /// ... and ends this far before the bin's far end at most (m): the exit zone, where soil
  /// thrown on by the tool leaves the bin instead of landing (with open_exit).
  double exit_length = 0.0;
  bool open_entry = true;
  /// The far end wall goes too, for a sill (run.open_exit): the tool drives on out of the bin.
  bool open_exit = false;
  /// Plough bodies: dig out the last pass's open furrow beside the first body (run.open_furrow).
  bool open_furrow = false;
  std::string dir = "results/dem";
  /// Folder of the bed cache (BedCache), empty: off. Default BedCache::defaultDir().
  std::string bed_cache;
  double heightmap_cell = 0.01, surface_max_speed = 0.1, progress_s = 2.0,
         checkpoint_every_s = 0.05;
  int vtk_frames = 4;
  /// Set by a caller that has the implement URDF itself (dem_soil_node: robot_description):
  /// the rotor comes from it instead of the scenario's tool section.
  struct UrdfRotor {
    std::string xml, source, link, package_root;
  };
  std::optional<UrdfRotor> urdf_rotor;
};

/// VRT eq (8), the seedbed flatness, in mm over transverse lines of heights (m); 0 without any.
double flatnessMillimetres(const std::vector<std::vector<double>>& profiles);

/// Reads and checks a scenario file: unknown keys, non-numbers and out-of-range values
/// throw DemError naming the file and the key.
SoilBinConfig loadSoilBinConfig(const std::string& file);

/// For a rotor driven from outside (tf): the scenario's tool section may only place the
/// start (start_x, y); a key the kinematics or the URDF already give throws DemError naming
/// the file and the key.
void requireToolFromOutside(const SoilBinConfig& cfg);

/// The measurements of the bin at one moment (after the pass: the report's figures).
struct SoilBinResults {
  Heightmap surface;
  std::vector<double> straw_after;         ///< straw per box
  std::optional<double> cleaning_percent;  ///< VRT eq (7) over the boxes; none without straw
  double flatness_mm = 0.0;                ///< VRT eq (8) over the worked strip's lines
  /// CULT soil breakage rate: the mass share of the soil in the worked volume (worked length,
  /// strip, from the working depth up) that lies in clods under 25 mm. None: no soil there.
  std::optional<double> worked_breakage_percent;
  /// The same across the strip, in lateral bands one heightmap cell wide (lowest y first):
  /// each band's centre (m), its soil (kg) and its breakage (%, none without soil).
  std::vector<double> band_y, band_soil_kg;
  std::vector<std::optional<double>> band_breakage_percent;
  /// PLOW straw burial rate: the share of the straw mass on the surface of the worked strip
  /// before the pass that is no longer on it (a straw is on the surface when its centre lies
  /// less than one straw diameter below the surface height of its cell). None: no straw.
  std::optional<double> straw_burial_percent;
  int flatness_lines = 0;
  std::vector<std::vector<double>> profiles;   ///< the transverse lines' heights (m)
  std::vector<double> profile_x;               ///< x of each line (m)
  std::vector<std::vector<double>> profile_y;  ///< y of each line's points (m)
  std::vector<double> clod_d, clod_m;          ///< clod diameters (m) and masses (kg)
  /// The clods with soil in the worked volume: diameter (m), mass inside it (kg) (clodsInBox).
  std::vector<double> worked_clod_d, worked_clod_m;
  std::vector<std::array<std::array<double, 3>, 3>> tracer_mass;  ///< [box][layer][third] (kg)
  nlohmann::json burial;  ///< PLOW eq (15) per box (null: no layer-0 soil)
  /// The tilled layer's soil left in each box after the pass, % of what it held before (a box
  /// a tool has emptied gives an eq (15) of the crumbs on its floor; null: the box held none).
  nlohmann::json box_soil_kept;
  /// VRT: the share of the worked strip's tilled soil mass still in the strip's band after the
  /// pass (StripSoil; none: no tilled soil in the strip), and the strip's mean surface level.
  std::optional<double> strip_kept_percent, strip_level_after;
  /// Where the strip's soil went (StripSoil::whereabouts; none: no tilled soil in the strip).
  std::optional<StripSoil::Whereabouts> strip_whereabouts;
  /// The porosity of the strip's soil over the worked length, from the pan's top up to the
  /// surface (columnPorosity): a tiller loosens it. None: no surface above the pan.
  std::optional<double> strip_porosity_after;
  /// The bed's soil mass share (%) still faster than output.surface_max_speed when measured:
  /// the heightmap leaves it out, so a large share (a bed still ringing) empties the surface.
  double soil_moving_percent = 0.0;
  /// PLOW, body by body: where its furrow slice went (FurrowSlice; none: no soil left).
  std::vector<std::optional<FurrowSlice::Moved>> slices;
};

class SoilBinRun {
 public:
  explicit SoilBinRun(SoilBinConfig cfg);

  /// Generates and settles the bed, marks the tracer sublayers, lays and settles the straw,
  /// records the surface and straw before the pass, adds the rotor (its lowest blade point
  /// `depth` below the mean surface, at pass time 0) and opens the entry wall.
  void prepare();

  Simulation& sim() { return *sim_; }
  const Simulation& sim() const { return *sim_; }
  BinRotor& rotor() { return rotor_; }
  const SoilBinConfig& config() const { return cfg_; }
  const MaterialTable& materials() const { return mat_; }
  const BedInfo& bed() const { return info_; }
  /// The layers' porosities (asked, poured, reached) and where they were measured.
  const PouredBed& pouredBed() const { return bed_; }
  double bedOrderQ6() const { return q6_; }
  double passStart() const { return t_pass0_; }
  double settleTime() const { return settle_time_; }
  size_t strawCount() const { return n_straw_; }
  double meanSurface() const { return mean_surface_; }
  const Heightmap& surfaceBefore() const { return before_; }
  const std::vector<Box>& boxes() const { return boxes_; }
  const std::vector<double>& strawBefore() const { return straw_before_; }
  /// x range of the worked length (from where the blades first reach in to where they are
  /// at the end of the pass) and y range of the strip: strip_width wide, centred on the rotor's
  /// axis, or for a plough group on what its bodies cut.
  std::pair<double, double> workedX() const;
  std::pair<double, double> stripY() const;

  /// The seeding of the bin (seeds inside the walls by one seed radius, on the floor z = 0);
  /// throws DemError when the scenario has no seeding section.
  SeedPlacement makeSeedPlacement();
  int seedSpecies() const { return seed_; }
  int strawSpecies() const { return straw_; }

  /// Surface now; soil faster than max_speed (m/s) is in flight and left out.
  Heightmap surface(double max_speed) const;
  /// Straw per measuring box now.
  std::vector<double> strawNow() const;
  /// Straw mass (kg) on the surface of the worked strip, against the surface `h`.
  double surfaceStrawMass(const Heightmap& h) const;
  /// Every measurement at this moment.
  SoilBinResults measure() const;
  /// The summary's bin and measurement fields (the caller adds timing and tool figures).
  nlohmann::json summary(const SoilBinResults& r) const;
  /// heightmap_before/after.csv, straw_before/after.csv, straw_boxes.csv,
  /// tracer_boxes.csv and clods.csv in `dir`.
  void writeBefore(const std::string& dir) const;
  void writeAfter(const SoilBinResults& r, const std::string& dir) const;

 private:
  SoilBinConfig cfg_;
  MaterialTable mat_;
  std::unique_ptr<Simulation> sim_;
  BinRotor rotor_;
  BedInfo info_;
  PouredBed bed_;
  double q6_ = 0.0, flatness_before_mm_ = 0.0;
  bool bed_from_cache_ = false;
  std::string bed_file_;
  int tilled_ = -1, pan_ = -1, tool_ = -1, straw_ = -1, seed_ = -1;
  std::vector<int> tracer_;  ///< by particle id: 0 = the settled tilled layer's top third
  double tilled_top_ = 0.0, tilled_bottom_ = 1e9, mean_surface_ = 0.0, settle_time_ = 0.0,
         t_pass0_ = 0.0;
  size_t n_straw_ = 0, n_bonds_ = 0;
  std::optional<double> furrow_surface_;  ///< run.open_furrow: the surface before it was dug
  size_t furrow_removed_ = 0;             ///< run.open_furrow: the particles dug out
  Heightmap before_;
  std::vector<Box> boxes_;
  std::vector<double> straw_before_;
  std::vector<double> tracer_before_;  ///< tilled-layer soil per box before the pass (kg)
  double surface_straw_before_ = 0.0;
  StripSoil strip_;                  ///< the worked strip's tilled soil before the pass
  std::vector<FurrowSlice> slices_;  ///< a plough group's slices, body by body
  std::optional<double> strip_level_before_, strip_porosity_before_;
  std::optional<double> exit_sill_top_;  ///< the open exit's sill (m); none: closed or no sill
  std::optional<double> sill_top_;  ///< the open entry's sill (m above the floor); none: no sill
  std::vector<double> tracerMassInBoxes() const;
  /// Everything after the bed is poured (or restored from the cache): Q6, bonds, tracers,
  /// straw, the surface before, the boxes, the rotor and the open entry.
  void prepareOnBed(Simulation& sim);
  void digOpenFurrow(Simulation& sim);
  /// Simulation::initialise (which takes the Rayleigh step again), then the bonds' step limit.
  void initialiseBonded(Simulation& sim) const;
  /// Throws DemError naming tool.y and bed.width when the tool reaches through a side wall.
  void checkToolAcross() const;
  /// The worked strip's transverse lines of `h` into r.profiles, profile_x and profile_y.
  void linesOf(const Heightmap& h, SoilBinResults& r) const;
};

/// Writes a heightmap as x_m,y_m,z_m rows (empty cells blank).
void writeHeightmapCsv(const Heightmap& h, const std::string& path);

}  // namespace dem
}  // namespace agri_machine_stack
