uint32 row
string crop
float64 nominal_spacing        # Xr (m)
uint32 seeds                   # seeds accepted so far
SpacingFigures window          # over the last window_spacings spacings
SpacingFigures cumulative      # since the start
bool blocked                   # moving but no seed for blocked_time
float64 distance_since_seed    # m travelled since the row's last seed
