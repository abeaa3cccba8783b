"""Shared helpers of the rostest checks (imported by the test nodes in this folder)."""
import math
import time

import rospy


def finite_fields(msg, path=""):
    """Yields (field path, value) for every float in a message, recursively."""
    if isinstance(msg, float):
        yield path, msg
        return
    if isinstance(msg, (list, tuple)):
        for i, m in enumerate(msg):
            yield from finite_fields(m, f"{path}[{i}]")
        return
    for slot in getattr(msg, "__slots__", []):
        yield from finite_fields(getattr(msg, slot), f"{path}.{slot}" if path else slot)


def nan_fields(msg):
    return [p for p, v in finite_fields(msg) if math.isnan(v)]


class Collector:
    """Subscribes a topic and keeps every message."""

    def __init__(self, topic, msg_type):
        self.msgs = []
        self.sub = rospy.Subscriber(topic, msg_type, self.msgs.append, queue_size=1000)

    def wait(self, count, timeout):
        end = time.time() + timeout
        while len(self.msgs) < count and time.time() < end and not rospy.is_shutdown():
            time.sleep(0.05)
        return len(self.msgs) >= count
