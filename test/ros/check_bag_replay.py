#!/usr/bin/python3
"""rostest: blade states computed on replay equal the recorded ones, stamp by stamp."""
import math
import time
import unittest

import rospy
import rostest

from agri_machine_stack.msg import BladeStateArray
from ros_test_helpers import Collector


class BagReplay(unittest.TestCase):
    def test_same_states(self):
        rospy.init_node("check_bag_replay")
        rec = Collector("/recorded/blade_states", BladeStateArray)
        new = Collector("/blade_states", BladeStateArray)
        rec.wait(100, 40)
        last = -1
        while len(rec.msgs) != last:  # until the bag ends
            last = len(rec.msgs)
            time.sleep(2.0)
        time.sleep(1.0)
        self.assertGreater(len(rec.msgs), 100)
        by_stamp = {m.header.stamp: m for m in new.msgs}
        matched = 0
        first = None
        for k, r in enumerate(rec.msgs):
            n = by_stamp.get(r.header.stamp)
            if n is None:
                continue
            first = k if first is None else first
            matched += 1
            self.assertEqual(len(n.blades), len(r.blades))
            for a, b in zip(r.blades, n.blades):
                self.assertEqual(a.blade, b.blade)
                d = math.dist((a.tip_position_odom.x, a.tip_position_odom.y, a.tip_position_odom.z),
                              (b.tip_position_odom.x, b.tip_position_odom.y, b.tip_position_odom.z))
                self.assertLess(d, 1e-4, f"{a.blade} at {r.header.stamp.to_sec()}: {d} m apart")
                self.assertAlmostEqual(a.tip_speed, b.tip_speed, delta=1e-6)  # same stamps, same numbers
            for a, b in zip(r.rotors, n.rotors):
                self.assertAlmostEqual(a.cutting_pitch, b.cutting_pitch, delta=1e-9)
                self.assertEqual(a.speed_ratio_infinite, b.speed_ratio_infinite)
        # The replayed nodes may come up after the bag has begun (later on a loaded machine:
        # ctest -j5 lost the first 21 of 311). Once the first state comes back, 99 % of the
        # later ones must: live replay at real-time rate under ctest -j5 lost 1 of 289 (issue
        # "Field-trial replay that loses nothing" is about reading the bag without loss).
        self.assertIsNotNone(first, "no recorded state came back")
        self.assertLess(first, 0.25 * len(rec.msgs), f"the first state came back only at {first} of {len(rec.msgs)}")
        after = len(rec.msgs) - first
        self.assertGreaterEqual(matched, 0.99 * after, f"{matched} of the {after} states after the first one came back")


if __name__ == "__main__":
    rostest.rosrun("agri_machine_stack", "check_bag_replay", BagReplay)
