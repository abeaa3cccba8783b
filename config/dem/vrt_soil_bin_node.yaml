# The VRT soil bin behind the ROS stack (dem_soil_node, sim_vrt_soil_bin.launch): the reduced
# bin of vrt_demo.yaml with the rotor driven from tf. The forward speed, rotor speed and blade
# depth are launch arguments (tractor_kinematics_node); the blades come from urdf/vrt.urdf.
# Keys as in vrt_soil_bin.yaml, whose comments give units and defaults.
# Departures from the study (for minutes of run time on 2 cores): bin 0.55 x 0.45 m instead of
# 5 x 2.5 m, tilled layer 60 mm and pan 50 mm instead of 150 / 350 mm, blade depth 50 mm.
materials: materials_vrt.yaml
seed: 1
bed: {length: 0.55, width: 0.45, tilled_depth: 0.06, pan_depth: 0.05, radius_min: 0.0045, radius_max: 0.0055,
      tilled_porosity: 0.5, pan_porosity: 0.4}
settle: {ke_per_particle: 1.0e-8, max_time: 0.25, straw_time: 0.08}
straw: {mass_per_area: 0.74962, lengths: [0.0689], diameter: 0.008}
tool:
  start_x: -0.12                # m: rotor axis at the first tf sample (outside the bin: it enters from the end)
  y: 0.225                      # m: rotor axis across the bin
run: {distance: 0.55, land_s: 0.1, open_entry: 1, strip_width: 0.25, box_length: 0.1}
timestep: {rayleigh_fraction: 0.2, max_speed: 100.0, reorder_every: 1000}
output: {dir: results/soil_bin, heightmap_cell: 0.01, surface_max_speed: 0.1, vtk_frames: 0, progress_s: 2.0,
         checkpoint_every_s: 0.05}
