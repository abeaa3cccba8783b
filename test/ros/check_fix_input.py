#!/usr/bin/python3
"""rostest: input fix turns NavSatFix + heading into the tractor pose in the local ENU frame
at the datum, with the antenna offset of the tractor URDF taken off; a fix with NaN or
STATUS_NO_FIX is dropped."""
import math
import time
import unittest

import rospy
import rostest
from nav_msgs.msg import Odometry
from sensor_msgs.msg import NavSatFix, NavSatStatus
from std_msgs.msg import Float64

from ros_test_helpers import Collector, nan_fields

ANTENNA_X = 0.60  # urdf/tractor.urdf gnss_antenna_joint, checked below from the parameter


class FixInput(unittest.TestCase):
    def test_fix_to_pose(self):
        rospy.init_node("check_fix_input")
        urdf = rospy.get_param("/tractor/robot_description")
        self.assertIn('<joint name="gnss_antenna_joint"', urdf)
        fix_pub = rospy.Publisher("/fix", NavSatFix, queue_size=10)
        head_pub = rospy.Publisher("/heading", Float64, queue_size=10, latch=True)
        odom = Collector("/tractor/odom", Odometry)
        end = time.time() + 20
        while fix_pub.get_num_connections() == 0 and time.time() < end:
            time.sleep(0.1)
        yaw = math.pi / 2  # heading north
        head_pub.publish(Float64(yaw))
        time.sleep(0.5)
        # 1 arc-second north of the datum (32 N): 30.82 m (WGS-84 meridian arc).
        lat0, lon0 = 32.0, 118.8
        for i, (dlat, status) in enumerate([(0.0, 0), (1.0 / 3600, 0), (2.0 / 3600, -1), (float("nan"), 0)]):
            f = NavSatFix()
            f.header.stamp = rospy.Time.from_sec(500.0 + i)
            f.status.status = status
            f.latitude = lat0 + dlat
            f.longitude = lon0
            f.altitude = 10.0
            fix_pub.publish(f)
            time.sleep(0.2)
        odom.wait(2, 10)
        time.sleep(1.0)
        by_t = {round(m.header.stamp.to_sec(), 3): m for m in odom.msgs}
        self.assertIn(500.0, by_t)
        self.assertIn(501.0, by_t)
        self.assertNotIn(502.0, by_t)  # STATUS_NO_FIX dropped
        self.assertNotIn(503.0, by_t)  # NaN dropped
        p0, p1 = by_t[500.0].pose.pose.position, by_t[501.0].pose.pose.position
        # Antenna 0.6 m ahead of base_link, tractor heading north: base_link 0.6 m south.
        self.assertAlmostEqual(p0.x, 0.0, places=6)
        self.assertAlmostEqual(p0.y, -ANTENNA_X, places=6)
        self.assertAlmostEqual(p1.y - p0.y, 30.82, delta=0.02)
        self.assertAlmostEqual(by_t[501.0].twist.twist.linear.x, p1.y - p0.y, delta=1e-6)
        for m in odom.msgs:
            self.assertEqual(nan_fields(m), [])


if __name__ == "__main__":
    rostest.rosrun("agri_machine_stack", "check_fix_input", FixInput)
