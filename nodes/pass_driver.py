#!/usr/bin/python3
"""Drives a scripted field pass on cmd_vel: a straight run, then a turn, then a stop.

Parameters (private):
  ~speed (m/s, default 1.09)            forward speed for the whole pass
  ~straight_length (m, default 10.0)    length of the straight run
  ~turn_radius (m, default 8.0)         rear-axle radius of the turn (> 0 left, < 0 right)
  ~turn_angle (rad, default 1.5708)     heading change of the turn
  ~settle (s, default 1.0)              standing time before and after the pass
  ~rate (Hz, default 20)                cmd_vel rate
The node exits when the pass is done, so a launch file can mark it required.
Distances are integrated from the commanded speed on the ROS clock (simulated or wall).
"""
import math
import sys

import rospy
from geometry_msgs.msg import Twist


def read(name, default, lo, hi):
    v = rospy.get_param("~" + name, default)
    if not isinstance(v, (int, float)) or not (lo <= v <= hi) or math.isnan(v):
        rospy.logfatal("pass_driver: parameter %s = %r must be a number in [%g, %g]",
                       rospy.resolve_name("~" + name), v, lo, hi)
        sys.exit(1)
    return float(v)


def main():
    rospy.init_node("pass_driver")
    speed = read("speed", 1.09, 0.01, 10.0)
    straight = read("straight_length", 10.0, 0.0, 1e4)
    radius = read("turn_radius", 8.0, -1e4, 1e4)
    angle = read("turn_angle", math.pi / 2, 0.0, 4 * math.pi)
    settle = read("settle", 1.0, 0.0, 60.0)
    rate = read("rate", 20.0, 1.0, 200.0)
    pub = rospy.Publisher("cmd_vel", Twist, queue_size=10)
    while not rospy.is_shutdown() and rospy.Time.now().is_zero():
        rospy.sleep(0.01)
    phases = [(settle, 0.0, 0.0), (straight / speed, speed, 0.0)]
    if angle > 0 and radius != 0:
        phases.append((angle * abs(radius) / speed, speed, speed / radius))
    phases.append((settle, 0.0, 0.0))
    r = rospy.Rate(rate)
    for duration, v, w in phases:
        end = rospy.Time.now() + rospy.Duration(duration)
        rospy.loginfo("pass_driver: %.2f s at v = %.2f m/s, yaw rate = %.3f rad/s", duration, v, w)
        while not rospy.is_shutdown() and rospy.Time.now() < end:
            cmd = Twist()
            cmd.linear.x = v
            cmd.angular.z = w
            pub.publish(cmd)
            r.sleep()
    pub.publish(Twist())
    rospy.loginfo("pass_driver: pass done")


if __name__ == "__main__":
    try:
        main()
    except rospy.ROSInterruptException:
        pass  # the launch shut down before the pass ended
