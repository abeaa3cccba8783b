# PLOW buckling plough bodies in a reduced three-layer tracer bin (Liao et al. 2024) at the study's
# optimum theta = 12 deg, delta_theta = 11 deg: each body is the ruled surface of eqs (1)-(8)
# (dem/plough_body.hpp; the reading of eq 8 is in its header). 1.1 m/s. Keys, units and
# defaults as in vrt_soil_bin.yaml; tool.plough: {theta (deg), delta_theta (deg), scale,
# width (m, working width before scaling, default 0.3), bodies (default 1), spacing (m
# before scaling, default Ls cos theta0 = 0.354 m, eq 10)}: each further body of the group
# one working width to -y and `spacing` behind, turning its slice into the furrow of the body
# ahead, as in the study's plough group. Report: scripts/scenario_report.py plow.
# Departures from the study (to run in minutes on 2 cores): two bodies of the group of four,
# at half scale (150 mm working width, 270 mm tall, 177 mm apart along the travel) 105 mm deep
# instead of 210 mm, in a 0.9 x 0.85 m bin with a
# 75 mm tilled layer (three 25 mm tracer layers instead of 50 mm) over an 80 mm pan, of which
# 50 mm stays under the shares, so that a sill holds the bed at the open end, as in
# plow_study_bin.yaml (until 2026-12-21 the pan was 50 mm and the shares 16.5 mm above the floor); no disc
# coulter; straw the VRT study's 749.62 g/m^2 of 10 cm straws (CHOSEN: the PLOW study prints no
# straw load); the burial boxes span the two bodies' furrows, 0.175-0.475 m across the bin
# (the second body's slice turned into the first one's furrow; tool.y is the first body's
# share-edge heel, its share point leads 150 mm to -y). 375 mm of bin (2.5 working widths)
# lies beside the strip on the side the slices are turned to: with the 175 mm of the bin
# before 2026-12-21 (0.65 m wide), the slices piled up against the wall
# (bench/scenarios/README.md, "PLOW"). The first 150 mm of it is the open furrow the last
# pass left (run.open_furrow, since 2026-12-21, eleventh session: 105 mm deep, dug out before
# the bed is bonded), as in a field, where every pass but the first turns its front body's
# slice into the furrow of the pass before; without it that slice stayed bonded to the bed
# beside it.
# Porosities CHOSEN: the PLOW study pours its bed by gravity deposition and prints none; this
# soil pours to about 0.41 (tilled 0.42: as poured; pan 0.40: compacted).
materials: materials_plow.yaml
seed: 1
bed: {length: 0.9, width: 0.85, tilled_depth: 0.075, pan_depth: 0.08, radius_min: 0.0045, radius_max: 0.0055,
      tilled_porosity: 0.42, pan_porosity: 0.4}
settle: {ke_per_particle: 1.0e-8, max_time: 0.25, straw_time: 0.08}
straw: {mass_per_area: 0.74962, lengths: [0.10], diameter: 0.01}
tool: {plough: {theta: 12, delta_theta: 11, scale: 0.5, bodies: 2}, speed: 1.1, depth: 0.105, start_x: -0.25, y: 0.475}
# The bodies drive on out of the open far end (since 2026-12-24, fourteenth session): with a
# pass of 0.7 m the trailing body stopped 0.27 m into the bin, so every box lay in the bodies'
# entry transient. The first 0.3 m (two working widths) and the last 0.25 m are left out.
run: {distance: 1.3, land_s: 0.1, open_entry: 1, open_furrow: 1, strip_width: 0.3, box_length: 0.05,
      entry_length: 0.3, open_exit: 1, exit_length: 0.25}
timestep: {rayleigh_fraction: 0.2, max_speed: 100.0, reorder_every: 1000}
output: {dir: results/plow_body, heightmap_cell: 0.01, surface_max_speed: 0.1, vtk_frames: 2, progress_s: 10.0,
         checkpoint_every_s: 0.1}
