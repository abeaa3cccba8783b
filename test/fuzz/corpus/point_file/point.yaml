# design row 7
speed_mps: 1.09
rotor_rpm: 281.5
depth_m: 0.15
