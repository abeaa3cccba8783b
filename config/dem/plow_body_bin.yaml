# PLOW buckling plough body in a reduced three-layer tracer bin (spec 2 and 5) at the study's
# optimum theta = 12 deg, delta_theta = 11 deg: the body is the ruled surface of eqs (1)-(8)
# (dem/plough_body.hpp; the reading of eq 8 is in its header). 1.1 m/s. Keys, units and
# defaults as in vrt_soil_bin.yaml; tool.plough: {theta (deg), delta_theta (deg), scale,
# width (m, working width before scaling, default 0.3)}. Report: scripts/scenario_report.py plow.
# Departures from the study (to run in minutes on 2 cores): the body at half scale (150 mm
# working width, 270 mm tall) 105 mm deep instead of 210 mm, in a 0.9 x 0.55 m bin with a
# 75 mm tilled layer (three 25 mm tracer layers instead of 50 mm) over a 50 mm pan; no disc
# coulter; straw the VRT study's 749.62 g/m^2 of 10 cm straws (CHOSEN: the PLOW study prints no
# straw load); the burial boxes span 0-0.4 m across the bin (the body's slice and the soil it
# turns over to +y).
materials: materials_plow.yaml
seed: 1
bed: {length: 0.9, width: 0.55, tilled_depth: 0.075, pan_depth: 0.05, radius_min: 0.0045, radius_max: 0.0055,
      tilled_porosity: 0.5, pan_porosity: 0.4}
settle: {ke_per_particle: 1.0e-8, max_time: 0.25, straw_time: 0.08}
straw: {mass_per_area: 0.74962, lengths: [0.10], diameter: 0.01}
tool: {plough: {theta: 12, delta_theta: 11, scale: 0.5}, speed: 1.1, depth: 0.105, start_x: -0.25, y: 0.2}
run: {distance: 0.7, land_s: 0.1, open_entry: 1, strip_width: 0.4, box_length: 0.05}
timestep: {rayleigh_fraction: 0.2, max_speed: 100.0, reorder_every: 1000}
output: {dir: results/plow_body, heightmap_cell: 0.01, surface_max_speed: 0.1, vtk_frames: 2, progress_s: 10.0,
         checkpoint_every_s: 0.1}
