#!/usr/bin/python3
"""rostest: odometry with NaN is dropped with a warning and a WARN diagnostic, a joint state
with NaN is dropped by blade_state_node, odometry stamps going backwards (a looping bag)
restart the model cleanly, and a machine standing still reports lambda = inf and S = 0 with
no NaN on any topic."""
import math
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

from agri_machine_stack.msg import BladeStateArray
from ros_test_helpers import Collector, nan_fields


def odom(t, x, vx):
    m = Odometry()
    m.header.stamp = rospy.Time.from_sec(t)
    m.header.frame_id = "odom"
    m.child_frame_id = "base_link"
    m.pose.pose.position.x = x
    m.pose.pose.orientation.w = 1.0
    m.twist.twist.linear.x = vx
    return m


class BadInput(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("check_bad_input")
        cls.pub = rospy.Publisher("/odom_in", Odometry, queue_size=100)
        cls.js_pub = rospy.Publisher("/implement/joint_states", JointState, queue_size=10)
        cls.impl = Collector("/implement/odom", Odometry)
        cls.blades = Collector("/blade_states", BladeStateArray)
        cls.diag = Collector("/diagnostics", DiagnosticArray)
        end = time.time() + 20
        while cls.pub.get_num_connections() == 0 and time.time() < end:
            time.sleep(0.1)
        time.sleep(0.5)
        base = 1000.0
        # Standing still, then moving, then a NaN, then a jump back in time.
        for i in range(20):
            cls.pub.publish(odom(base + 0.05 * i, 0.0, 0.0))
            time.sleep(0.02)
        for i in range(20):
            cls.pub.publish(odom(base + 1.0 + 0.05 * i, 1.2 * 0.05 * i, 1.2))
            time.sleep(0.02)
        bad = odom(base + 2.5, float("nan"), 1.2)
        cls.pub.publish(bad)
        nan_js = JointState()
        nan_js.header.stamp = rospy.Time.from_sec(base + 2.6)
        nan_js.name = ["rotor_1_joint"]
        nan_js.position = [float("nan")]
        nan_js.velocity = [1.0]
        cls.js_pub.publish(nan_js)
        time.sleep(0.3)
        for i in range(20):
            cls.pub.publish(odom(base - 50.0 + 0.05 * i, 0.0, 1.0))
            time.sleep(0.02)
        time.sleep(2.5)

    def test_nothing_published_is_nan(self):
        for c in (self.impl, self.blades):
            self.assertTrue(c.msgs, f"nothing on {c.sub.name}")
            for m in c.msgs:
                self.assertEqual(nan_fields(m), [])

    def test_nan_odometry_was_dropped(self):
        stamps = {round(m.header.stamp.to_sec(), 3) for m in self.impl.msgs}
        self.assertNotIn(1002.5, stamps)
        self.assertIn(1001.95, stamps)

    def test_dropped_input_raises_a_warning(self):
        warned = [s for a in self.diag.msgs for s in a.status
                  if "kinematics" in s.name and s.level == DiagnosticStatus.WARN and "odom_in" in s.message]
        self.assertTrue(warned, [s.message for a in self.diag.msgs for s in a.status])
        warned_js = [s for a in self.diag.msgs for s in a.status
                     if "blade_states" in s.name and s.level == DiagnosticStatus.WARN and "joint" in s.message]
        self.assertTrue(warned_js, [s.message for a in self.diag.msgs for s in a.status])

    def test_time_jump_back_restarts_cleanly(self):
        after = [m for m in self.impl.msgs if m.header.stamp.to_sec() < 999.0]
        self.assertGreaterEqual(len(after), 15)
        self.assertAlmostEqual(after[-1].pose.pose.position.x, -1.6, places=6)
        later = [m for m in self.blades.msgs if m.header.stamp.to_sec() < 999.0]
        self.assertTrue(later, "blade_state_node did not follow the jump back")

    def test_standing_still_gives_infinite_ratio_and_zero_pitch(self):
        still = [m for m in self.blades.msgs if 1000.2 < m.header.stamp.to_sec() < 1000.9]
        self.assertTrue(still)
        for r in still[-1].rotors:
            self.assertTrue(math.isinf(r.speed_ratio) and r.speed_ratio_infinite)
            self.assertEqual(r.cutting_pitch, 0.0)


if __name__ == "__main__":
    rostest.rosrun("agri_machine_stack", "check_bad_input", BadInput)
