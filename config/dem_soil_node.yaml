# dem_soil_node parameters (private namespace ~). Units SI unless stated. The rotor's speed,
# rotor speed and depth come from tractor_kinematics_node through tf; its blades from the
# implement URDF; the bin from the scenario file. Nothing here repeats them.
# scenario: config/dem/vrt_soil_bin_node.yaml   # path, required (no default): the soil-bin scenario (bed, straw, run, timestep, output); its tool section may only hold start_x and y
implement_description: implement/robot_description  # parameter name holding the implement URDF, default implement/robot_description
rotor_link: rotor_1          # URDF link, default rotor_1: the rotor whose blades (fixed children with collision geometry) work the bin
odom_frame: odom             # frame id, default odom: the frame the rotor's tf is looked up in
implement_frame: implement   # frame id, default implement: its heading at the first sample lays the bin's x axis
bin_frame: soil_bin          # frame id, default soil_bin: published as a static transform from odom_frame; every soil/* topic is in it
clock_step: 0.02             # s, default 0.02: /clock advances by this; the rotor's tf is needed at every step (a multiple of 1 / tractor_kinematics rate), and the rotor must turn less than half a revolution in it
start_time: 1.0              # s, default 1: the clock's first value
tf_timeout: 30.0             # s of wall time, default 30: the node stops (checkpoint kept) when the rotor's transform at the current clock does not come in this long
start_timeout: 30.0          # s of wall time, default 30: the node stops when the rotor, once in tf, has not set off in this long (no cmd_vel?)
publish_every: 1             # clock steps, default 1: live soil/surface, soil/heightmap, soil/straw and soil/markers every n steps
marker_particles: 2000       # particles, default 2000: soil/markers shows about this many (every k-th particle); 0: no markers
output_dir: ""               # path, default "" (the scenario's output.dir): report (summary.json), CSVs, VTK and checkpoints
checkpoint_every: 0.05       # s simulated, default 0.05: node.ckpt + node_state.json on this period and at shutdown (0: only at shutdown)
resume: false                # bool, default false: continue from output_dir/node.ckpt when it exists
stop_after: 0.0              # s of pass time, default 0 (never): checkpoint and shut down when the pass has run this long (batch jobs, tests)
linger: 2.0                  # s simulated, default 2: the clock runs on after the report so that the monitors (1 Hz by default, also on a replay of the bag) publish on the final figures
wall_rate: 200.0             # Hz of wall time, default 200: ticks of the timer that advances the clock (one clock step per tick at most)
# mesh_root: ""              # path, default <scenario folder>/../..: where package:// mesh URLs in the implement URDF resolve
seed_row: 0                  # planter row, default 0 (none): after the pass, that row's seed_drops (planter_sim_node) fall into the bin; needs the scenario's seeding section, the row's seed_<row> link in the implement URDF and nominal_spacing (config/planter_settings.yaml)
seeding_timeout: 5.0         # s simulated, default 5: the seeding ends (with a warning) when the row has not passed the bin's end this long after the pass
seed_rest_speed: 0.01        # m/s, default 0.01: the seeding ends once the row has left the bin, seeding.settle_s has passed and every seed is slower than this
