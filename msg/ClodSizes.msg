# Clod-size distribution of the soil (dem_soil_node: soil/clods): every bonded cluster of
# soil particles (a single particle is a clod of its own) as an equivalent diameter and mass.
Header header
float64[] diameter_m              # m, diameter of the sphere of the clod's solid volume
float64[] mass_kg                 # kg
float64 breakage_rate_percent     # mass share of clods under 25 mm (CULT soil breakage rate)
