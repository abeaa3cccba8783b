#!/usr/bin/python3
"""rostest: waits for rosbag record to finish and checks the bag holds the pass."""
import os
import time
import unittest

import rosbag
import rospy
import rostest


class BagWritten(unittest.TestCase):
    def test_bag(self):
        rospy.init_node("check_bag_written")
        path = rospy.get_param("~bag")
        end = time.time() + 40
        while time.time() < end and not os.path.exists(path):
            time.sleep(0.2)
        self.assertTrue(os.path.exists(path), f"{path} was not written")
        with rosbag.Bag(path) as b:
            info = b.get_type_and_topic_info().topics
        self.assertGreater(info["/blade_states"].message_count, 100)
        self.assertGreater(info["/tractor/odom"].message_count, 100)


if __name__ == "__main__":
    rostest.rosrun("agri_machine_stack", "check_bag_written", BagWritten)
