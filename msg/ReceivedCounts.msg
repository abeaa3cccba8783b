# What a monitor has received on each topic it subscribes to, counted in its callbacks.
# field_trial_report_node sets these beside the replayed bag's own index to find lost messages.
Header header         # stamp: when the counts were taken
string node           # the counting node's name
string[] topics       # resolved topic names
uint64[] received     # messages received on each topic so far
time[] last_stamp     # header stamp of the newest message received on each (0: none yet)
