# Fluted-roll fertilizer meters (spec 3 eqs 10-12), ground driven.
Header header
float64 soybean_g_per_rev
float64 corn_g_per_rev
float64 soybean_kg_per_hm2     # eq (11)
float64 corn_kg_per_hm2        # eq (12)
float64 soybean_g_per_s        # per meter at the current ground speed
float64 corn_g_per_s
