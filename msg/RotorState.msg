# Cycloid figures of one powered rotor. SI units; angles in rad.
string rotor                 # rotor joint name (URDF)
uint8 AXIS_VERTICAL=0
uint8 AXIS_HORIZONTAL=1
uint8 AXIS_INCLINED=2
uint8 axis_kind
bool down_cut                # true: the tips move backwards at the bottom (forward rotation)
float64 radius               # tip radius R
uint32 blades_per_disc       # z
float64 angle                # rotor joint angle
float64 omega                # rotor angular speed magnitude (rad/s)
float64 rpm                  # rotor speed magnitude (r/min)
float64 forward_speed        # speed of the rotor axis in the rotor plane (m/s)
float64 speed_ratio          # lambda = R omega / v; +Inf when v = 0 and omega > 0 (see speed_ratio_infinite)
bool speed_ratio_infinite
float64 cutting_pitch        # S = 2 pi v / (z omega) (m); 0 when v = 0; +Inf when omega = 0 and v > 0
float64 ridge_height         # h_r from eq (4) of spec 1.2 (m); 2R when successive paths do not overlap
float64 tip_speed_min        # |R omega - v| (m/s)
float64 tip_speed_max        # R omega + v (m/s)
