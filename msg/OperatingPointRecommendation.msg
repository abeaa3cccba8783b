# Recommended operating point from fitted response models (operating_point_advisor_node).
Header header
bool valid                     # false: conditions outside the fitted region, nothing recommended
float64 forward_speed          # m/s (the current speed when not valid)
float64 rotor_rpm              # r/min (the current rotor speed when not valid)
string[] response_names
float64[] predicted            # responses at the recommendation (empty when not valid)
float64 desirability           # overall desirability of the recommendation, 0..1
bool current_known             # the current operating point lies inside the fitted region
float64[] predicted_current    # responses at the current operating point (empty when unknown)
float64 desirability_current
string[] condition_names       # the conditions held (e.g. straw length)
float64[] condition_values
string status                  # what was done, or why not
