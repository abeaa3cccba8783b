# PLOW buckling plough bodies at full size in the study's depth (Liao et al. 2024): two bodies
# of the group at the study's optimum theta = 12 deg, delta_theta = 11 deg, each the ruled
# surface of eqs (1)-(8) at scale 1 (300 mm working width, 540 mm tall), the second one working
# width to -y and 354 mm behind (eq 10), 210 mm deep at 1.1 m/s into the study's 150 mm tilled
# layer (three 50 mm tracer layers) over a pan. Keys, units and defaults as in
# plow_body_bin.yaml and vrt_soil_bin.yaml. Report: scripts/scenario_report.py plow
# (bench/machine_scenarios plow_study).
# Departures from the study, for a run of about 2 h on 2 cores once the bed is cached: two
# bodies of the group of four; bin 1.5 x 1.2 m instead of 3 x 1 m (the two bodies' 0.6 m
# strip, 250 mm of bed on the side the first body turns its slice to, and on the other side
# the second body's wing, which reaches 256 mm past the strip, 94 mm from the wall); the pan 110 mm deep under the 150 mm tilled layer instead of 150 mm (the
# shares work 60 mm into it, and 50 mm of it stays under them, so a sill stands at the open
# end); no disc coulter; straw the VRT study's 749.62 g/m^2 of 10 cm straws (CHOSEN: the
# PLOW study prints no straw load); the bonds are the CULT heavy clay's (materials_plow.yaml:
# strengths fitted to 166 kPa by the virtual shear box and, CHOSEN as no study prints one, to
# a saturated clay's tensile strength of c / 3); the burial boxes span the two bodies' strips, 0.35-0.95 m
# across the bin (tool.y is the first body's share-edge heel; its share point leads 300 mm to
# -y).
# Porosities CHOSEN: the PLOW study pours its bed by gravity deposition and prints none. This
# 150 mm tilled layer pours to 0.393, and to 0.396 at most under 1/16 of gravity, so 0.42 (the
# half-scale bin's) cannot be reached; 0.41 is the loosest the bed builder allows (within 1.5
# points of the loosest pour). Pan 0.40: compacted.
materials: materials_plow.yaml
seed: 1
bed: {length: 1.5, width: 1.2, tilled_depth: 0.15, pan_depth: 0.11, radius_min: 0.0045, radius_max: 0.0055,
      tilled_porosity: 0.41, pan_porosity: 0.4}
settle: {ke_per_particle: 1.0e-8, max_time: 0.25, straw_time: 0.08}
straw: {mass_per_area: 0.74962, lengths: [0.10], diameter: 0.01}
tool: {plough: {theta: 12, delta_theta: 11, scale: 1.0, bodies: 2}, speed: 1.1, depth: 0.21, start_x: -0.5, y: 0.95}
run: {distance: 1.45, land_s: 0.1, open_entry: 1, strip_width: 0.6, box_length: 0.1}
timestep: {rayleigh_fraction: 0.2, max_speed: 100.0, reorder_every: 1000}
output: {dir: results/plow_study, heightmap_cell: 0.01, surface_max_speed: 0.1, vtk_frames: 2, progress_s: 10.0,
         checkpoint_every_s: 0.05}
