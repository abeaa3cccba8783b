#!/usr/bin/python3
"""rostest: seeding_monitor_node on bad input. Drops before any ground speed wait (missing
odometry is reported, nothing lost); a NaN speed, a duplicate within the debounce time, an
unknown row and an out-of-order drop are each rejected with a warning naming the topic; no
index is ever NaN; a planter stopped between two seeds adds no miss."""
import math
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import TwistStamped

from agri_machine_stack.msg import SeedDrop, SeedingUniformity
from ros_test_helpers import Collector, nan_fields


def drop(row, t):
    m = SeedDrop()
    m.header.stamp = rospy.Time.from_sec(t)
    m.row = row
    m.sensor_time = rospy.Time.from_sec(t)
    return m


class MonitorBadInput(unittest.TestCase):
    def test_bad_input(self):
        rospy.init_node("check_seeding_monitor")
        uni = Collector("/seeding/uniformity", SeedingUniformity)
        diag = Collector("/diagnostics", DiagnosticArray)
        drops = rospy.Publisher("/seed_drops", SeedDrop, queue_size=1000)
        speed = rospy.Publisher("/ground_speed", TwistStamped, queue_size=100)
        end = time.time() + 20
        while drops.get_num_connections() == 0 and time.time() < end:
            time.sleep(0.1)
        t0 = rospy.Time.now().to_sec()
        # Row 3 (corn, Xr 0.1 m) at 2 m/s: a seed every 0.05 s. No speed yet.
        for i in range(10):
            drops.publish(drop(3, t0 + 0.05 * i))
        time.sleep(1.5)

        def messages():
            return [s.message for a in diag.msgs for s in a.status if "seeding" in s.name]
        self.assertTrue(any("no ground speed" in m and "drops waiting" in m for m in messages()), messages())
        # Now the speed arrives (from before the drops): the waiting drops are measured.
        for i in range(-5, 60):
            s = TwistStamped()
            s.header.stamp = rospy.Time.from_sec(t0 + 0.05 * i)
            s.twist.linear.x = 2.0 if i < 30 else (0.0 if i < 40 else 2.0)
            speed.publish(s)
        bad = TwistStamped()
        bad.header.stamp = rospy.Time.from_sec(t0 + 3.1)
        bad.twist.linear.x = float("nan")
        speed.publish(bad)
        drops.publish(drop(3, t0 + 0.45 + 0.001))  # bounce within 3 ms
        drops.publish(drop(9, t0 + 0.5))            # unknown row
        # A seed before the stop (t0 + 1.45 s) and one after it (t0 + 2.05 s): excluded.
        drops.publish(drop(3, t0 + 1.45))
        drops.publish(drop(3, t0 + 2.05))
        time.sleep(2.0)
        drops.publish(drop(3, t0 + 0.2))            # out of order, long after its time
        time.sleep(2.5)
        msgs = messages()
        for needle in ("not finite", "debounce", "unknown row 9", "out of order"):
            self.assertTrue(any(needle in m for m in msgs), f"{needle!r} not in {msgs}")
        self.assertTrue(any("/seed_drops" in m for m in msgs))
        for m in uni.msgs:
            self.assertEqual(nan_fields(m), [])
        row3 = [r for r in uni.msgs[-1].rows if r.row == 3][0]
        self.assertEqual(row3.cumulative.count, 10)      # 9 at 0.1 m + 0.45 -> 1.45 (one long gap)
        self.assertEqual(row3.cumulative.excluded, 1)    # across the stop
        self.assertEqual(row3.cumulative.miss_index, 10.0)
        self.assertGreaterEqual(uni.msgs[-1].rejected_drops, 3)


if __name__ == "__main__":
    rostest.rosrun("agri_machine_stack", "check_seeding_monitor", MonitorBadInput)
