# The VRT soil bin at the study's depth (spec section 5) for `agri dem run`: one vertical rotor
# at the two-goal optimum (eq 11: 1.09 m/s, 281.5 r/min, 6.89 cm straw) through a bonded bed of
# the study's 150 mm tilled layer. Keys, units and defaults as in vrt_soil_bin.yaml.
# Departures from the study, for a run of about 30 minutes on 2 cores (6 of them pour the bed
# the first time; after that it comes from the cache):
# - bin 1.0 x 0.45 m instead of 5 x 2.5 m: one strip, 100 mm of bed beside it on each side,
#   an entry zone of 0.2 m, two measuring frames of 0.25 x 0.25 m (the study: 8) and an exit
#   zone of 0.3 m that the rotor drives out through. The zones are what the blades move soil
#   along the strip: on the 0.82 m bin (entry 0.1 m, exit 0.22 m; 2026-12-24) a third of the
#   first 0.1 m of the frames was thrown back out of the open start, and the top 50 mm of the
#   strip moved on by 57-69 mm on average, 8-11 % of it by more than 0.2 m;
# - pan 50 mm instead of 350 mm (the blades work down to the pan's top, not into it);
# - one rotor, not the machine's row of rotors: the neighbouring strips are not worked;
# - the blades are the URDF's (urdf/generate.py): the study's 20 mm thickness, 230 mm edge and
#   45 deg slide-cut angle, as a helical band on the tip cylinder; the band's 60 mm width and
#   the trailing tip are CHOSEN (the study prints no drawing of the blade).
materials: materials_vrt.yaml   # bonded VRT soil: bonds fitted to the cone index 3.21e5 Pa and a clay's tension, c / 3
seed: 1
bed:
  length: 1.0                   # m: entry zone 0.2, two 0.25 m frames, the exit zone 0.3
  width: 0.45                   # m: the 250 mm strip and 100 mm each side
  tilled_depth: 0.15            # m, the study's tilled layer
  pan_depth: 0.05               # m
  radius_min: 0.0045            # m
  radius_max: 0.0055            # m
  tilled_porosity: 0.5          # 1, the study's tilled layer
  pan_porosity: 0.4             # 1, the study's pan
settle:
  ke_per_particle: 1.0e-8       # J
  max_time: 0.25                # s
  straw_time: 0.08              # s
straw:
  mass_per_area: 0.74962        # kg/m^2 (749.62 g/m^2)
  lengths: [0.0689]             # m: the optimum's 6.89 cm
  diameter: 0.008               # m
tool:
  urdf: ../../urdf/vrt.urdf     # two opposed blades, 230 mm edges at a 45 deg slide-cut angle, R = 0.10 m
  rotor: rotor_1
  rpm: 281.5                    # r/min, the optimum
  speed: 1.09                   # m/s, the optimum
  depth: 0.15                   # m below the mean surface: the study's blade depth, down to the pan
  start_x: -0.12                # m: the axis outside the bin, the blades 20 mm short of its open end
  y: 0.225                      # m: the strip in the middle
run:
  distance: 1.24                # m: the axis ends at 1.12 m, the blades 20 mm past the open far end
  land_s: 0.1                   # s
  open_entry: 1                 # the rotor enters through the open end over a sill
  entry_length: 0.2             # m: the entry zone, left out of the frames: a blade's reach and the throw back (below)
  open_exit: 1                  # ... and drives on out of the open far end, over a sill
  exit_length: 0.3              # m: the exit zone after the frames: what the blades carry on (below)
  strip_width: 0.25             # m, the study's strip
  box_length: 0.25              # m: the study's 0.25 x 0.25 m frames
timestep:
  rayleigh_fraction: 0.2        # 1 (docs/dem_engine.md, "Time step": the rebound error at 0.2)
  max_speed: 100.0              # m/s
  reorder_every: 1000           # steps
output:
  dir: results/dem/vrt_study
  heightmap_cell: 0.01          # m
  surface_max_speed: 0.1        # m/s
  vtk_frames: 2
  progress_s: 10.0              # s of wall time between progress lines
  checkpoint_every_s: 0.05      # s simulated
