# Live seeding uniformity, per row and for the whole planter (seeding_monitor_node).
Header header
float64 ground_speed           # m/s, latest
RowUniformity[] rows
SpacingFigures window          # all rows' window spacings together
SpacingFigures cumulative      # all rows since the start
uint32 rejected_drops          # duplicates, out-of-order and unknown-row drops so far
