#!/usr/bin/python3
"""rostest: operating_point_advisor_node recommends near the study's optimum for 6.89 cm
straw, predicts the current operating point from implement/odom and joint_states, and says
so (valid false) for a straw length outside the fitted region."""
import math
import time
import unittest

import rospy
import rostest
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64

from agri_machine_stack.msg import OperatingPointRecommendation
from ros_test_helpers import Collector, nan_fields


class Advisor(unittest.TestCase):
    def test_recommendations(self):
        rospy.init_node("check_advisor")
        rec = Collector("/advisor/recommendation", OperatingPointRecommendation)
        odom = rospy.Publisher("/implement/odom", Odometry, queue_size=5)
        js = rospy.Publisher("/implement/joint_states", JointState, queue_size=5)
        straw = rospy.Publisher("/advisor/condition/X3", Float64, queue_size=5, latch=True)
        end = time.time() + 20
        while odom.get_num_connections() == 0 and time.time() < end:
            time.sleep(0.1)
        for _ in range(10):
            o = Odometry()
            o.twist.twist.linear.x = 1.2
            odom.publish(o)
            j = JointState(name=["rotor_1_joint"], position=[0.0], velocity=[240 * math.pi / 30])
            js.publish(j)
            time.sleep(0.2)
        self.assertTrue(rec.wait(2, 10))
        r = rec.msgs[-1]
        self.assertTrue(r.valid, r.status)
        self.assertAlmostEqual(r.forward_speed, 1.09, delta=0.03)
        self.assertAlmostEqual(r.rotor_rpm, 281.5, delta=15)
        self.assertTrue(r.current_known)
        self.assertEqual(list(r.response_names), ["Y1", "Y2"])
        self.assertGreater(r.desirability, r.desirability_current)
        n = len(rec.msgs)
        straw.publish(Float64(20.0))
        self.assertTrue(rec.wait(n + 3, 10))
        bad = rec.msgs[-1]
        self.assertFalse(bad.valid)
        self.assertIn("outside the fitted region", bad.status)
        self.assertEqual(len(bad.predicted), 0)
        for m in rec.msgs:
            self.assertEqual(nan_fields(m), [])


if __name__ == "__main__":
    rostest.rosrun("agri_machine_stack", "check_advisor", Advisor)
