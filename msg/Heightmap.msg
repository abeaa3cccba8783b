# A surface height grid (dem_soil_node: soil/heightmap). Cell (i, j) has its centre at
# (origin_x + (i + 0.5) cell, origin_y + (j + 0.5) cell) in header.frame_id; heights row by
# row, j (y) outer: index j * nx + i. A cell without soil has valid 0 and height 0 (never NaN).
Header header
float64 origin_x      # m
float64 origin_y      # m
float64 cell          # m, cell size in x and y
uint32 nx
uint32 ny
float32[] height      # m, z of the highest soil particle top in the cell
uint8[] valid         # 1: the cell has soil
