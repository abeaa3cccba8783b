# tractor_kinematics_node parameters (private namespace ~). Units SI unless stated.
input: cmd_vel                 # string, default cmd_vel: cmd_vel | odom (odom_in from a guidance stack) | fix (NavSatFix + heading)
mount: mounted                 # string, default mounted: mounted (three-point hitch link "hitch") | trailed (drawbar link "drawbar")
rate: 50.0                     # Hz, default 50: timer rate of the cmd_vel model (odom/fix inputs are processed message by message)
odom_frame: odom               # frame id, default odom
base_frame: base_link          # frame id, default base_link (the tractor URDF root)
tractor_description: tractor/robot_description      # parameter name holding the tractor URDF, default tractor/robot_description
implement_description: implement/robot_description  # parameter name holding the implement URDF, default implement/robot_description
working_depth: 0.15            # m, default 0.15: depth of the implement's lowest tool tip (negative = raised); implement/depth_cmd overrides it
rotor_rpm: 240.0               # r/min, default 240: speed of every powered rotor about its URDF joint axis (sign = sense)
rotor_rpm_overrides: {}        # map joint -> r/min, default {}: per-rotor speeds, joint names must exist in the implement URDF
cmd_vel_angular: yaw_rate      # string, default yaw_rate: how cmd_vel angular.z is read: yaw_rate (rad/s, REP-103) | steering_angle (rad)
max_steering_angle: 0.6        # rad, default 0.6: front-wheel steering limit
slip: 0.0                      # 1, default 0: longitudinal slip s, ground speed = (1 - s) * commanded speed
cmd_timeout: 0.5               # s, default 0.5: the tractor stops when cmd_vel is older than this
jackknife_angle: 1.2           # rad, default 1.2: |articulation| beyond this is reported as a jack-knife (ERROR diagnostics)
max_fix_gap: 2.0               # s, default 2: fixes further apart than this give zero speed (no differencing across gaps)
publish_tf: true               # bool, default true: broadcast odom->base_link and hitch->implement
initial_x: 0.0                 # m, default 0: start pose of base_link in odom (cmd_vel input)
initial_y: 0.0                 # m, default 0
initial_yaw: 0.0               # rad, default 0
# Required only with input: fix (no defaults: the node stops without them):
# datum_latitude: 32.0         # deg, WGS-84 latitude of the local ENU origin
# datum_longitude: 118.8       # deg, WGS-84 longitude of the local ENU origin
# datum_altitude: 0.0          # m, default 0: ellipsoidal height of the origin
