#!/usr/bin/python3
"""rostest: AgOpenGPS frames over UDP loopback into guidance_agopengps.launch (the PLANT
planter). Every frame below is written out byte by byte from the layouts in
AgOpenGPS' PGN.md (docs/references.md), with its CRC (the sum of SRC, PGN, LEN and the data)
worked out beside it. Checked: the hello answer; AOG's speed and steer set point drive the
tractor, and a steer to AOG's left turns it left (REP-103 yaw rate > 0); cross-track error
and autosteer state; sections 1-2 on, 3-6 off leave rows 3-6 without seeds; the hydraulic
lift raises the implement (every blade out of the soil) and lowers it again; a frame with a
bad CRC is dropped and counted; AOG's corrected position comes out as a fix and ENU
heading, and so do NMEA sentences on UDP; the advisor's recommendation goes back to AgIO
as PGN 221 text."""
import math
import socket
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import NavSatFix
from std_msgs.msg import Bool, Float64

from agri_machine_stack.msg import BladeStateArray, OperatingPointRecommendation, SectionStates, SeedDrop
from ros_test_helpers import Collector, nan_fields

# PGN 254: 7.2 km/h (72 = 48 00), autosteer on, steer 5.00 deg to AOG's LEFT (-500 = 0C FE),
# XTE 127 + trunc(-130 mm * 0.05) = 121 (-0.12 m), sections 1 and 2 (0x03).
# CRC: 127+254+8+72+0+1+12+254+121+3+0 = 852 = 3*256+84.
STEER = bytes([0x80, 0x81, 0x7F, 0xFE, 0x08, 0x48, 0x00, 0x01, 0x0C, 0xFE, 0x79, 0x03, 0x00, 84])
STEER_BAD_CRC = STEER[:-1] + bytes([85])
# PGN 239: 7.2 km/h, lift 2 (raise), sections 1-2. CRC: 127+239+8+0+72+2+0+0+0+3+0 = 451 = 256+195.
RAISE = bytes([0x80, 0x81, 0x7F, 0xEF, 0x08, 0x00, 0x48, 0x02, 0x00, 0x00, 0x00, 0x03, 0x00, 195])
# The same with lift 1 (lower): CRC 194.
LOWER = bytes([0x80, 0x81, 0x7F, 0xEF, 0x08, 0x00, 0x48, 0x01, 0x00, 0x00, 0x00, 0x03, 0x00, 194])
# PGN 100: longitude 120.5 (0x405E200000000000), latitude 32.0 (0x4040000000000000), heading
# 225 deg (0x406C200000000000), little-endian. CRC: 251 + 190 + 128 + 204 = 773 = 3*256+5.
POSITION = bytes([0x80, 0x81, 0x7F, 0x64, 0x18, 0, 0, 0, 0, 0, 0x20, 0x5E, 0x40, 0, 0, 0, 0, 0, 0,
                  0x40, 0x40, 0, 0, 0, 0, 0, 0x20, 0x6C, 0x40, 5])
# AgIO's hello, with its fixed CRC byte 0x47.
HELLO = bytes([0x80, 0x81, 0x7F, 0xC8, 0x03, 0x38, 0x00, 0x00, 0x47])


class AgOpenGpsBridge(unittest.TestCase):
    def setUp(self):
        rospy.init_node("check_agopengps_bridge")
        end = time.time() + 30
        while not rospy.has_param("/agopengps_bridge/bound_port") and time.time() < end:
            time.sleep(0.1)
        self.port = rospy.get_param("/agopengps_bridge/bound_port")
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))  # the bridge answers here (agio_port 0: the sender's port)
        self.sock.settimeout(0.05)

    def send(self, frame, times=1, hz=20.0):
        for _ in range(times):
            self.sock.sendto(frame, ("127.0.0.1", self.port))
            time.sleep(1.0 / hz)

    def replies(self, seconds):
        out, end = [], time.time() + seconds
        while time.time() < end:
            try:
                out.append(self.sock.recv(2048))
            except socket.timeout:
                pass
        return out

    def bridge_status(self, diags):
        for d in reversed(diags.msgs):
            for s in d.status:
                if "agopengps" in s.name:
                    return {kv.key: kv.value for kv in s.values}
        return {}

    def test_aog_drives_the_stack(self):
        cmd = Collector("/cmd_vel", Twist)
        xte = Collector("/guidance/cross_track_error", Float64)
        engaged = Collector("/guidance/autosteer_engaged", Bool)
        sections = Collector("/guidance/sections", SectionStates)
        depth = Collector("/implement/depth_cmd", Float64)
        odom = Collector("/tractor/odom", Odometry)
        drops = Collector("/seed_drops", SeedDrop)
        blades = Collector("/blade_states", BladeStateArray)
        fix = Collector("/fix", NavSatFix)
        heading = Collector("/heading", Float64)
        diags = Collector("/diagnostics", DiagnosticArray)

        self.sock.sendto(HELLO, ("127.0.0.1", self.port))
        hello = [r for r in self.replies(2.0) if r[3] == 0x7B]
        self.assertTrue(hello, "no answer to AgIO's hello")
        self.assertEqual(hello[0][:5], bytes([0x80, 0x81, 0x7B, 0x7B, 0x05]))

        # Drive 4 s on AOG's steer data; the planter seeds rows 1-2 only.
        self.send(STEER, times=80)
        self.assertTrue(cmd.wait(20, 5), f"{len(cmd.msgs)} cmd_vel; bridge: {self.bridge_status(diags)}")
        c = cmd.msgs[-1]
        self.assertAlmostEqual(c.linear.x, 2.0, places=9)  # 7.2 km/h
        self.assertAlmostEqual(c.angular.z, math.radians(5.0), places=9)  # left = + in REP-103
        self.assertAlmostEqual(xte.msgs[-1].data, -0.12, places=9)
        self.assertTrue(engaged.msgs[-1].data)
        self.assertEqual(list(sections.msgs[-1].on[:6]), [True, True, False, False, False, False])
        moving = [o for o in odom.msgs if o.twist.twist.linear.x > 1.5]
        self.assertTrue(moving, "the tractor did not move on AOG's speed")
        self.assertGreater(moving[-1].twist.twist.angular.z, 0.0, "AOG's left steer must turn the tractor left")
        rows = {d.row for d in drops.msgs}
        self.assertTrue({1, 2} <= rows, f"rows 1-2 seeded nothing: {sorted(rows)}")
        self.assertFalse(rows & {3, 4, 5, 6}, f"rows switched off seeded: {sorted(rows)}")

        # Raise: every blade out of the soil; lower: the working depth again.
        self.send(RAISE, times=3)
        self.send(STEER, times=20)
        self.assertTrue(depth.wait(1, 5))
        self.assertAlmostEqual(depth.msgs[-1].data, -0.1, places=9)
        n = len(blades.msgs)
        self.send(STEER, times=20)
        self.assertGreater(len(blades.msgs), n)
        self.assertFalse(any(b.in_soil for b in blades.msgs[-1].blades), "raised, yet a blade is in the soil")
        self.send(LOWER, times=3)
        self.assertTrue(depth.wait(2, 5))
        self.assertAlmostEqual(depth.msgs[-1].data, 0.05, places=9)

        # Two frames with a bad CRC are dropped and counted.
        self.send(STEER_BAD_CRC, times=2)
        self.send(POSITION, times=2)
        self.assertTrue(fix.wait(1, 5))
        self.assertEqual(fix.msgs[-1].latitude, 32.0)
        self.assertEqual(fix.msgs[-1].longitude, 120.5)
        self.assertAlmostEqual(heading.msgs[-1].data, -0.75 * math.pi, places=12)
        end = time.time() + 5
        while self.bridge_status(diags).get("dropped bad CRC") != "2" and time.time() < end:
            time.sleep(0.2)
        self.assertEqual(self.bridge_status(diags).get("dropped bad CRC"), "2")

        # NMEA on UDP (AgIO's port convention): the textbook GGA (checksum 47) and an HDT of
        # 274.07 deg (checksum 1D, by hand) give a fix and an ENU heading; a bad checksum is dropped.
        nmea_port = rospy.get_param("/agopengps_bridge/bound_nmea_port")
        n = len(fix.msgs)
        self.sock.sendto(b"$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n"
                         b"$GNHDT,274.07,T*1D\r\n$GNHDT,274.07,T*1E\r\n", ("127.0.0.1", nmea_port))
        end = time.time() + 5
        while len(fix.msgs) == n and time.time() < end:
            time.sleep(0.05)
        self.assertAlmostEqual(fix.msgs[-1].latitude, 48 + 7.038 / 60, places=12)
        self.assertAlmostEqual(fix.msgs[-1].longitude, 11 + 31.0 / 60, places=12)
        self.assertAlmostEqual(fix.msgs[-1].altitude, 545.4, places=9)
        time.sleep(0.5)
        self.assertAlmostEqual(heading.msgs[-1].data, math.radians(90 - 274.07 + 360), places=12)
        end = time.time() + 5
        while self.bridge_status(diags).get("nmea dropped") != "1" and time.time() < end:
            time.sleep(0.2)
        self.assertEqual(self.bridge_status(diags).get("nmea dropped"), "1")

        # The advisor's recommendation goes back as PGN 221 text.
        adv = rospy.Publisher("/advisor/recommendation", OperatingPointRecommendation, queue_size=1, latch=True)
        rec = OperatingPointRecommendation(valid=True, forward_speed=1.09, rotor_rpm=281.5, desirability=0.95)
        adv.publish(rec)
        self.send(STEER, times=1)
        texts = [r for r in self.replies(4.0) if r[3] == 0xDD]
        self.assertTrue(texts, "no PGN 221 text came back")
        self.assertIn(b"3.9 km/h", texts[0][7:-1])  # 1.09 m/s
        for m in cmd.msgs + xte.msgs + fix.msgs + odom.msgs:
            self.assertEqual(nan_fields(m), [])


if __name__ == "__main__":
    rostest.rosrun("agri_machine_stack", "check_agopengps_bridge", AgOpenGpsBridge)
