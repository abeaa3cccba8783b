# PLANT clearing rotor behind the ROS stack (dem_soil_node, sim_plant_soil_bin.launch): the
# reduced bin of plant_clearing_bin.yaml with rotor_clear_1 driven from tf (speed, rotor
# speed and tooth depth are launch arguments; the teeth come from urdf/plant.urdf), then the
# planter's row 1 (seed_1, 1.2 m behind the rotor in the URDF) seeding the cleared band.
# Keys as in vrt_soil_bin.yaml, whose comments give units and defaults; seeding:
#   diameter (m, default 0.0065), density (kg/m^3, default 1200), clearance (m above what lies
#   at the landing point, default 0.001), settle_s (s after the last seed, default 0.15),
#   in_flight (m/s, default 1: faster soil is in flight, not what a seed lands on).
# Departures from the study (to run in about 6 min on 2 cores): bin 1.1 x 0.5 x 0.05 m instead
# of 5 x 2.5 x 0.15 m; soil 40 mm over a 10 mm pan; straw the VRT study's 749.62 g/m^2 of 10 cm
# pieces (CHOSEN: the PLANT study prints no straw load); teeth 20 mm into the soil (CHOSEN: the
# study gives no tooth depth); the spreading plates are not modelled (the URDF has teeth only);
# a fixed time step of 20 us during the pass (the teeth move at 24 m/s); soil thrown more than
# 1 m from the bin is lost; seeds are spheres of 6.5 mm (CHOSEN: a soybean's mean size, typical
# soybean DEM contact parameters) dropped onto the cleared surface from rest (the opener's
# furrow and the covering are not modelled), the planter at the clearing optimum's 9.9 km/h
# rather than the 7.2 km/h of the seeding field test.
# Porosities CHOSEN: the PLANT study prints none; this soil pours to about 0.45 (tilled 0.45:
# as poured; pan 0.40: compacted).
materials: materials_plant.yaml
seed: 1
bed: {length: 1.1, width: 0.5, tilled_depth: 0.04, pan_depth: 0.01, radius_min: 0.0045, radius_max: 0.0055,
      tilled_porosity: 0.45, pan_porosity: 0.4}
settle: {ke_per_particle: 1.0e-8, max_time: 0.2, straw_time: 0.06}
straw: {mass_per_area: 0.74962, lengths: [0.10], diameter: 0.008}
tool:
  start_x: -0.40                # m: rotor axis at the first tf sample
  y: 0.25                       # m: rotor axis across the bin
run: {distance: 1.12, land_s: 0.1, open_entry: 1, strip_width: 0.29, box_length: 0.1}
timestep: {dt: 2.0e-5, max_speed: 100.0, reorder_every: 1000}
seeding: {diameter: 0.0065, density: 1200, clearance: 0.001, settle_s: 0.15, in_flight: 1.0}
output: {dir: results/plant_soil_bin, heightmap_cell: 0.01, surface_max_speed: 0.1, vtk_frames: 0, progress_s: 5.0,
         checkpoint_every_s: 0.05}
