# seedbed_quality_node parameters (private namespace ~).
profile_lines: 10            # lines, default 10: flatness over the last n transverse profiles (GB/T 5668)
depth_readings: 50           # readings, default 50: depth stability over the last n depths
rate: 1.0                    # Hz, default 1: seedbed/quality rate
input_queue: 1000            # messages, default 1000: subscriber queue of each input (deep enough for a replay at 100x real time)
