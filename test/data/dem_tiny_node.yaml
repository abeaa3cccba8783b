# The tiny soil bin of dem_tiny.yaml for the dem_soil_node tests: the rotor comes from tf
# (the VRT URDF, speed and rotor speed from the launch arguments). Keys as in
# config/dem/vrt_soil_bin.yaml.
materials: ../../config/dem/materials_vrt.yaml
seed: 3
bed: {length: 0.36, width: 0.26, tilled_depth: 0.03, pan_depth: 0.01}
settle: {ke_per_particle: 1.0e-8, max_time: 0.2, straw_time: 0.03}
straw: {mass_per_area: 0.74962, lengths: [0.05], diameter: 0.008}
tool: {start_x: -0.11, y: 0.13}
run: {distance: 0.33, strip_width: 0.2, box_length: 0.04, land_s: 0.04}
output: {dir: OUT, heightmap_cell: 0.01, vtk_frames: 0}
