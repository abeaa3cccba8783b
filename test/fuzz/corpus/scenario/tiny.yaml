# A tiny soil bin for the tests of `agri dem run` (seconds, not minutes). Keys as in
# config/dem/vrt_soil_bin.yaml.
seed: 3
bed: {length: 0.16, width: 0.12, tilled_depth: 0.03, pan_depth: 0.01}
settle: {ke_per_particle: 1.0e-8, max_time: 0.2, straw_time: 0.03}
straw: {mass_per_area: 0.74962, lengths: [0.05], diameter: 0.008}
tool: {radius: 0.05, blades: 2, blade_height: 0.1, blade_width: 0.03, rpm: 281.5, speed: 1.09, depth: 0.02, start_x: -0.06, y: 0.06}
run: {distance: 0.2, strip_width: 0.12, box_length: 0.05}
output: {dir: OUT, heightmap_cell: 0.01, vtk_frames: 2, progress_s: 0.3}
