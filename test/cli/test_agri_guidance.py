#!/usr/bin/python3
"""End-to-end tests of the guidance debugging commands (`agri guidance decode`, `agri nmea
parse`, `agri isobus decode`) and `agri isobus replay`, on frames written out by hand from
the layouts of AgOpenGPS' PGN.md, NMEA 0183 and ISO 11783 (docs/references.md) (CRCs and checksums worked out in the
comments), and of the split that keeps ROS out of `agri` itself."""
import json
import math
import os
import subprocess
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_agri_cli import AGRI, Base, agri  # noqa: E402


def out(*args):
    return json.loads(agri(*args, "--json").stdout)


class Guidance(Base):
    def test_steer_data(self):
        # 8.5 km/h, autosteer on, 3.25 deg to AOG's left (-325 = BB FE), XTE byte 121 (-0.12 m),
        # sections 1, 3 and 16. CRC: 127+254+8+85+0+1+187+254+121+5+128 = 1170 -> 146 = 0x92.
        j = out("guidance", "decode", "80 81 7F FE 08 55 00 01 BB FE 79 05 80 92")
        self.assertEqual(j["pgn"], 254)
        self.assertEqual(j["source"], 0x7F)
        self.assertTrue(j["crc_ok"])
        self.assertAlmostEqual(j["speed_mps"], 8.5 / 3.6, places=12)
        self.assertAlmostEqual(j["steer_angle_rad"], math.radians(3.25), places=12)
        self.assertAlmostEqual(j["cross_track_error_m"], -0.12, places=12)
        self.assertEqual(j["sections"][:4], [True, False, True, False])
        self.assertTrue(j["sections"][15])

    def test_no_line_lift_and_position(self):
        # XTE 255 (no line): CRC 127+254+8+255 = 644 -> 132 = 0x84.
        self.assertIsNone(out("guidance", "decode", "80817FFE08 0000 00 0000 FF 0000 84")["cross_track_error_m"])
        # PGN 239, raise: CRC 127+239+8+2 = 376 -> 120 = 0x78.
        self.assertEqual(out("guidance", "decode", "80817FEF08 00 00 02 00 00 00 00 00 78")["hydraulic_lift"], "raise")
        # PGN 100: 120.5 E, 32.0 N, bearing 225 deg; CRC 773 -> 5.
        j = out("guidance", "decode",
                "80817F6418" "00000000 00205E40" "00000000 00004040" "00000000 00206C40" "05")
        self.assertEqual((j["latitude_deg"], j["longitude_deg"]), (32.0, 120.5))
        self.assertAlmostEqual(j["heading_rad"], -0.75 * math.pi, places=12)

    def test_bad_crc_is_shown_and_bad_frames_exit_2(self):
        p = agri("guidance", "decode", "80 81 7F FE 08 55 00 01 BB FE 79 05 80 93", "--json")
        self.assertFalse(json.loads(p.stdout)["crc_ok"])
        self.assertIn("CRC", p.stderr)
        self.fails_with(["guidance", "decode", "80 81 7F FE"], "short")
        self.fails_with(["guidance", "decode", "80817F1001 00 90"], "unknown PGN")
        self.fails_with(["guidance", "decode", "80 8G"], "not a hex digit")
        self.fails_with(["guidance", "decode", "808"], "odd number")

    def test_nmea(self):
        j = out("nmea", "parse", "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47")
        self.assertEqual(j["type"], "GGA")
        self.assertTrue(j["checksum_ok"])
        self.assertAlmostEqual(j["latitude_deg"], 48 + 7.038 / 60, places=12)
        self.assertAlmostEqual(j["longitude_deg"], 11 + 31 / 60, places=12)
        self.assertEqual((j["fix_quality"], j["satellites"]), (1, 8))
        self.assertAlmostEqual(j["hdop"], 0.9)
        self.assertAlmostEqual(j["altitude_m"], 545.4)
        self.assertIsNone(j["age_s"])
        v = out("nmea", "parse", "$GPVTG,054.7,T,034.4,M,005.5,N,010.2,K*48")
        self.assertAlmostEqual(v["speed_mps"], 10.2 / 3.6, places=12)
        self.assertAlmostEqual(v["track_rad"], math.radians(90 - 54.7), places=12)
        self.assertNotIn("latitude_deg", v)  # VTG carries no position
        p = agri("nmea", "parse", "$GPVTG,054.7,T,034.4,M,005.5,N,010.2,K*49", "--json")
        self.assertFalse(json.loads(p.stdout)["checksum_ok"])
        self.assertIn("checksum", p.stderr)
        self.fails_with(["nmea", "parse", "$GPGGA,123519,4807.038,N*27"], "truncated")
        self.fails_with(["nmea", "parse", "$GPGSV,1,1,00*79"], "GSV")

    def test_isobus_decode(self):
        j = out("isobus", "decode", "0CFE48F0#C40987D61200FFFD")
        self.assertEqual((j["pgn"], j["source_address"], j["priority"]), (65096, 0xF0, 3))
        self.assertAlmostEqual(j["speed_mps"], 2.5, places=12)
        self.assertAlmostEqual(j["distance_m"], 1234.567, places=9)
        self.assertEqual(j["direction"], "forward")
        h = out("isobus", "decode", "0CFE45F0#7D7F965078FFFFFF")
        self.assertAlmostEqual(h["hitch_position_percent"], 50.0, places=12)
        self.assertAlmostEqual(h["draft_n"], -12000.0, places=9)
        pto = out("isobus", "decode", "0CFE43F0#E010E0104FFFFFFF")
        self.assertAlmostEqual(pto["pto_rpm"], 540.0)
        self.assertEqual(pto["pto_engaged"], "engaged")
        self.fails_with(["isobus", "decode", "0CFE48F0"], "ID#DATA")
        self.fails_with(["isobus", "decode", "0CF00400#0000000000000000"], "not one agri decodes")

    def test_isobus_replay_into_a_bag(self):
        import rosbag  # python3-rosbag
        log = self.path("trial.log",
                        "(1700000000.000000) can0 0CFE49F0#E8030000000000FD\n"   # 1.000 m/s ground, forward
                        "(1700000000.100000) can0 0CFE48F0#D0070000000000FD\n"   # 2.000 m/s wheel
                        "(1700000000.200000) can0 0CFE49F0#E8030A00000000FC\n"   # 1.000 m/s, reverse, 0.010 m
                        "(1700000000.300000) can0 0CFE45F0#7D7F965078FFFFFF\n"
                        "(1700000000.400000) can0 0CF00400#0000000000000000\n")  # an engine frame: skipped
        bag = self.path("trial.bag")
        j = json.loads(agri("isobus", "replay", log, "--bag", bag, "--json").stdout)
        self.assertEqual(j["frames"], 5)
        self.assertEqual(j["skipped"], {"PGN 61444": 1})
        msgs = {}
        with rosbag.Bag(bag) as b:
            for topic, m, t in b.read_messages():
                msgs.setdefault(topic, []).append((t.to_sec(), m))
        gs = msgs["/ground_speed"]  # from the ground-based speed, signed
        self.assertEqual([round(m.twist.linear.x, 9) for _, m in gs], [1.0, -1.0])
        self.assertAlmostEqual(gs[0][0], 1700000000.0, places=5)
        self.assertEqual(len(msgs["/isobus/wheel_based_speed"]), 1)
        self.assertAlmostEqual(msgs["/isobus/ground_based_speed"][1][1].distance_m, 0.010, places=12)
        self.assertAlmostEqual(msgs["/isobus/rear_hitch"][0][1].draft_n, -12000.0, places=9)
        with open(log) as f:
            second = self.path("second.log", f.read())
        agri("isobus", "replay", second)  # --bag defaults to the log's name with .bag
        self.assertTrue(os.path.exists(self.path("second.bag")))
        bad = self.path("bad.log", "(1700000000.0) can0 0CFE49F0#E8030000000000FD\nnot a line\n")
        self.fails_with(["isobus", "replay", bad, "--bag", self.path("b.bag")], "bad.log:2")
        self.assertFalse(os.path.exists(self.path("b.bag")))  # nothing written before the check

    def test_agri_links_no_ros(self):
        libs = subprocess.run(["ldd", AGRI], capture_output=True, text=True).stdout
        self.assertNotIn("libroscpp", libs)
        self.assertNotIn("librosbag", libs)
        ros = subprocess.run(["ldd", os.path.join(os.path.dirname(AGRI), "agri_ros")], capture_output=True,
                             text=True).stdout
        self.assertIn("librosbag", ros)


if __name__ == "__main__":
    unittest.main()
