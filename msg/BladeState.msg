# State of one rotary blade tip. Positions in m, velocities in m/s, angles in rad.
string blade                            # blade link name (URDF)
string rotor                            # rotor joint name (URDF)
float64 radius                          # tip radius about the rotor axis
float64 phase                           # blade phase at rotor angle 0 (about the axis, from u toward a x u)
float64 position_angle                  # current blade angle = rotor angle + phase, wrapped to [0, 2pi)
geometry_msgs/Point tip_position_odom   # tip position in the header frame (odom)
geometry_msgs/Vector3 tip_velocity_odom # absolute tip velocity in odom axes
geometry_msgs/Point tip_position_implement    # tip position in the implement frame
geometry_msgs/Vector3 tip_velocity_implement  # absolute tip velocity expressed in implement axes
float64 tip_speed                       # |tip velocity|
float64 depth                           # depth of the tip below the soil surface (negative: above)
bool in_soil                            # depth > 0
uint8 SOIL_NEVER=0                      # the tip circle stays above the surface
uint8 SOIL_ARC=1                        # the tip enters and leaves the soil once per turn
uint8 SOIL_ALWAYS=2                     # the whole tip circle is below the surface
uint8 soil_contact                      # one of the SOIL_* values
float64 entry_angle                     # blade angle at which the tip enters the soil (SOIL_ARC only, else 0)
float64 exit_angle                      # blade angle at which the tip leaves the soil (SOIL_ARC only, else 0)
