# blade_state_node parameters (private namespace ~). Units SI unless stated.
implement_description: implement/robot_description  # parameter name holding the implement URDF, default implement/robot_description
rate: 50.0                      # Hz, default 50: timer that turns stored implement/odom + joint_states into blade_states
odom_frame: odom                # frame id, default odom: frame of blade_states and blade_markers
ground_z: 0.0                   # m, default 0: height of the soil surface in odom (flat ground)
marker_rate: 5.0                # Hz, default 5: blade_markers rate (only while someone subscribes)
marker_revolutions: 2.0         # revolutions, default 2: length of each drawn tip trochoid
marker_samples_per_revolution: 72   # points per revolution, default 72
