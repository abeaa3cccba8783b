# Straw in measuring bins before and after a pass (counts or masses, same unit in both).
Header header
float64[] before
float64[] after
