# Seed-meter settings shared by planter_sim_node and seeding_monitor_node (loaded into both).
nominal_spacing: {soybean: 0.08, corn: 0.10}   # m per crop, no default (required): the set spacing Xr (spec 3 field test: 80 / 100 mm)
