speed_mps: 1.09x
