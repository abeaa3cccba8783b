# A surface height grid (dem_soil_node: soil/heightmap). Cell (i, j) has its centre at
# (origin_x + (i + 0.5) cell, origin_y + (j + 0.5) cell) in header.frame_id; heights row by
# row, j (y) outer: index j * nx + i. Heights as a profilometer sees them (a vertical probe through
# the cell's centre); a probe that meets no soil stands on the floor: height 0, valid 1 (never NaN).
Header header
float64 origin_x      # m
float64 origin_y      # m
float64 cell          # m, cell size in x and y
uint32 nx
uint32 ny
float32[] height      # m, z where the probe first meets a soil particle (0: the floor)
uint8[] valid         # 1 for every cell from dem_soil_node (kept for other sources)
