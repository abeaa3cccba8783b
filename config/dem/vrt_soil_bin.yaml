# Reduced VRT soil bin (spec section 5) for `agri dem run`: one vertical rotor through a
# short bin with straw. Units SI. Departures from the study (for minutes of run time on 2
# cores): bin 0.55 x 0.45 m instead of 5 x 2.5 m, tilled layer 60 mm and pan 50 mm instead of
# 150 / 350 mm, blade depth 50 mm, 5 cm straw only.
materials: materials_vrt.yaml   # material set, relative to this file (required); its `bonds` bond the settled bed
seed: 1                         # RNG seed of the bed and straw, default 1
bed:
  length: 0.55                  # m along travel, default 0.4
  width: 0.45                   # m, default 0.25: the 250 mm strip plus 100 mm each side, so straw and soil thrown out of the strip land outside it
  tilled_depth: 0.06            # m, default 0.15
  pan_depth: 0.05               # m, default 0.03: deep enough to measure the pan's porosity (its interior keeps 2 diameters from the floor and 1 from the tilled layer)
  radius_min: 0.0045            # m, default 0.0045
  radius_max: 0.0055            # m, default 0.0055
  tilled_porosity: 0.5          # 1, default 0.5: reached within 1.5 points over the layer's interior (poured; the run stops when it cannot be)
  pan_porosity: 0.4             # 1, default 0.4: the pan pours looser and is compacted with its friction off
settle:
  ke_per_particle: 1.0e-8       # J, default 1e-8: settled when the mean kinetic energy per particle is below this
  max_time: 0.25                # s, default 0.4: limit of each settling (a layer poured, a layer compacted)
  straw_time: 0.08              # s, default 0.15: settling after the straw is laid
  compact_max_time: 0.4         # s, default 0.4: frictionless compaction of a layer poured looser than asked, at most
straw:
  mass_per_area: 0.74962        # kg/m^2, default 0.74962 (749.62 g/m^2)
  lengths: [0.05]               # m, default [0.05, 0.10, 0.15]: cycled
  diameter: 0.008               # m, default 0.008
tool:
  urdf: ../../urdf/vrt.urdf     # implement URDF, relative to this file: blades, tip radius and phases come from its collision geometry
  rotor: rotor_1                # rotor link of that URDF, default rotor_1 (two opposed helical blades, R = 0.10 m)
  # Without urdf, typed-in plates for experiments: radius (m, 0.10), blades (2), blade_height
  # (m, 0.23), blade_thickness (m, 0.02), blade_width (m, 0.06, radial); with urdf they are refused.
  rpm: 281.5                    # r/min, default 240
  speed: 1.09                   # m/s, default 1.2
  depth: 0.05                   # m, default 0.15: below the mean surface
  start_x: -0.12                # m, default 0: rotor axis at the start (outside the bin: it enters from the end)
  y: 0.225                      # m, default width / 2
run:
  distance: 0.55                # m travelled, default 0.3: the blades stop short of the far wall
  land_s: 0.1                   # s, default 0.1: the rotor is lifted clear and thrown soil and straw land before measuring
  open_entry: 1                 # 1 (default) or 0: the x = 0 end wall is taken away before the pass, the rotor enters through the open end; a sill stays up to the pan's top, two diameters under the rotor (docs/dem_engine.md, "Soil bins")
  # open_furrow: 1              # 1 or 0 (default), plough bodies only: the last pass's open furrow is dug out beside the first body, one working width on its turning side, to the share's depth (docs/dem_engine.md, "Soil bins")
  # entry_length: 0.1           # m, default 0: the worked length (boxes, flatness lines, the strip's soil) starts at least this far into the bin: the entry zone the studies leave out of their frames
  # open_exit: 1                # 1 or 0 (default): the x = length end wall is taken away too, with a sill as at the entry, and the tool drives on out of the bin (the frames then see no hole where it stops; docs/dem_engine.md, "Soil bins")
  # exit_length: 0.22           # m, default 0: the worked length ends at least this far before the far end: the exit zone, where soil thrown on leaves the bin
  strip_width: 0.25             # m, default 0.25: worked strip for boxes and flatness (a plough group's is centred on what its bodies cut)
  box_length: 0.1               # m, default 0.1: straw measuring boxes along the strip (from where the blades reach in to R short of the end of the pass; flatness lines likewise)
timestep:
  rayleigh_fraction: 0.2        # 1, default 0.2 (dt = fraction x smallest Rayleigh time)
  # dt: 0                       # s, default 0: a fixed time step instead of the Rayleigh fraction
  max_speed: 100.0              # m/s, default 100: a particle faster than this is a blow-up
  reorder_every: 1000           # steps, default 1000: sort the particles by cell (0: never)
# active_region: {margin: 0.15, rest_speed: 0.01, update_every: 50}   # optional moving window:
#   margin (m) around the rotor in x and y, rest_speed (m/s) above which particles outside stay
#   active, update_every (steps); off when absent (see bench/README.md for its error)
output:
  dir: results/dem/vrt          # default results/dem
  # bed_cache: off               # folder of the poured-bed cache, or off; default $AGRI_BED_CACHE, else ~/.cache/agri_machine_stack/beds
  heightmap_cell: 0.01          # m, default 0.01
  surface_max_speed: 0.1        # m/s, default 0.1: soil faster than this after landing is in flight, not surface
  vtk_frames: 4                 # default 4 during the pass, plus the final frame
  progress_s: 2.0               # s of wall time between progress lines, default 2
  checkpoint_every_s: 0.05      # s simulated, default 0.05: checkpoint.ckpt, kept as the last good one at a blow-up (0: off)
  # profile: 1                  # 1 or 0 (default): time the step's phases; the summary gives step_profile_fraction (integration, neighbours, pairs, bonds, walls, tools) and step_profile_s
