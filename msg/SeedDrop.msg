# One seed seen by a row's seed-tube sensor (planter_sim_node, or a field log via agri bag import).
Header header                  # stamp: the seed reaches the furrow; frame_id: odom
uint32 row                     # row id (1-based, as the implement URDF's seed_<row> links)
time sensor_time               # seed-tube sensor time (what spacing is computed from)
bool position_valid            # false when the log has no landing position
geometry_msgs/Point position   # landing point in header.frame_id
