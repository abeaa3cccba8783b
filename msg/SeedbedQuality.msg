# Seedbed quality (seedbed_quality_node), spec section 4. Each figure has a count; a count
# of 0 means not measured yet (the value is then 0).
Header header
float64 flatness_mm            # GB/T 5668 S over the last profile lines (VRT eq 8)
uint32 profile_lines
float64 straw_cleaning_rate_percent   # VRT eq (7), latest straw counts
uint32 straw_bins
float64 tillage_depth_mean     # m
float64 tillage_depth_sd       # m
float64 depth_stability_percent       # U = (1 - s / mean) 100
uint32 depth_readings
