# One measured spacing (seeding_monitor_node), for reports and histograms.
Header header                  # stamp: sensor time of the later seed
uint32 row
float64 spacing                # m
float64 nominal_spacing        # Xr (m)
