# Load of one soil-engaging tool (dem_soil_node: soil/tool_power, beside soil/tool_wrench).
Header header                     # frame_id: the tool's URDF link
float64 axis_torque_nm            # N m, torque the soil exerts about the rotor axis
float64 power_w                   # W, power the tool delivers to the soil: -(F . v + T . w)
float64 duration_s                # s of pass time the two means cover (the DEM steps since the last message)
