# seeding_monitor_node parameters (private namespace ~). Rows from the implement URDF;
# nominal_spacing from config/planter_settings.yaml.
implement_description: implement/robot_description  # parameter name holding the implement URDF, default implement/robot_description
rate: 2.0                    # Hz, default 2: seeding/uniformity rate
debounce: 0.003              # s, default 0.003: a drop this close to the previous on its row is sensor bounce
reorder_window: 0.5          # s, default 0.5: drops are held this long to be put in time order
window_spacings: 100         # spacings, default 100: rolling window per row
stop_speed: 0.05             # m/s, default 0.05: below this the planter is stopped (spacings across a stop are excluded)
input_timeout: 5.0           # s, default 5: drops wait for the ground speed at their time (a fast replay's lag changes no spacing) unless it has been silent this long
blocked_distance: 2.0        # m, default 2: travelled without a seed, a row is blocked (alarm)
singulation_alarm: 85.0      # %, default 85: window singulation below this raises a WARN
seed_drop_queue: 10000       # messages, default 10000: subscriber queue of seed_drops (a replay at 100x real time loses none)
speed_queue: 1000            # messages, default 1000: subscriber queue of implement/odom and ground_speed
alarm_min_spacings: 20       # spacings, default 20: the singulation alarm needs this many in the window
# row_sections: {"1": 1, "2": 2}   # row -> guidance section (1-64), default: row n on section n; a row whose section is off (guidance/sections) makes no miss and no alarm
