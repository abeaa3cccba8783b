#!/usr/bin/python3
"""Bad input that used to hang, run on, or fail with a bare "stod": each must now stop with
exit 2 and a message naming the file, the key and the value, before any expensive work
(every command here runs with a timeout that a hang would exceed)."""
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_agri_cli import SRC, Base, agri  # noqa: E402


class BadInput(Base):
    def scenario(self, a=None, b=None):
        with open(os.path.join(SRC, "test", "data", "dem_tiny.yaml")) as f:
            text = f.read().replace("../../config/dem/", os.path.join(SRC, "config", "dem") + "/")
        text = text.replace("dir: OUT", f"dir: {self.tmp}/out")
        if a is not None:
            self.assertIn(a, text)
            text = text.replace(a, b)
        return self.path("scenario.yaml", text)

    def refused(self, args, *needles):
        p = agri(*args, ok=False, timeout=60)
        self.assertEqual(p.returncode, 2, p.stdout + p.stderr)
        for n in needles:
            self.assertIn(n, p.stderr)
        self.assertNotIn("layer poured", p.stderr)  # nothing was poured first
        return p

    def test_scenario_numbers_are_checked_before_any_cast(self):
        cases = [
            ("box_length: 0.05", "box_length: 0", ["run.box_length = 0", "must be > 0"]),
            ("strip_width: 0.12", "strip_width: 0.5", ["run.strip_width = 0.5", "at most 0.12"]),
            ("heightmap_cell: 0.01", "heightmap_cell: 0", ["output.heightmap_cell = 0"]),
            ("vtk_frames: 2", "vtk_frames: 2.5", ["output.vtk_frames = 2.5", "whole number"]),
            ("seed: 3", "seed: -1", ["scenario.seed = -1", "whole number"]),
            ("box_length: 0.05", "box_length: .nan", ["run.box_length", "finite"]),
            ("box_length: 0.05", "box_length: 0.05, entry_length: -0.01",
             ["run.entry_length must be >= 0 m and shorter than the 0.16 m bin, not -0.01"]),
            ("box_length: 0.05", "box_length: 0.05, entry_length: 0.2", ["run.entry_length", "not 0.2"]),
            ("box_length: 0.05", "box_length: 0.05, exit_length: -0.02",
             ["run.exit_length must be >= 0 m and leave some of the 0.16 m bin", "not -0.02"]),
            ("box_length: 0.05", "box_length: 0.05, entry_length: 0.1, exit_length: 0.06",
             ["run.exit_length", "after the 0.1 m entry zone, not 0.06"]),
            ("box_length: 0.05", "box_length: 0.05, open_furrow: 1",
             ["run.open_furrow = 1 is for plough bodies (tool.plough)"]),
        ]
        for a, b, needles in cases:
            with self.subTest(b):
                self.refused(["dem", "run", self.scenario(a, b)], *needles)
        self.refused(["dem", "run", self.scenario("seed: 3", "seed: 3\ntimestep: {reorder_every: -1}")],
                     "timestep.reorder_every = -1")

    def test_a_nan_material_is_refused_by_name(self):
        with open(os.path.join(SRC, "config", "dem", "materials_vrt.yaml")) as f:
            text = f.read()
        self.assertIn("friction: 0.5", text)
        mats = self.path("materials.yaml", text.replace("friction: 0.5", "friction: .nan", 1))
        scen = self.scenario(os.path.join(SRC, "config", "dem", "materials_vrt.yaml"), mats)
        self.refused(["dem", "run", scen], "materials.yaml", "friction must be a finite number, not .nan")

    def test_a_straw_longer_than_the_bin_stops_instead_of_stacking_forever(self):
        # The tiny bin is 0.16 x 0.12 m (a diagonal of 0.2 m): a 0.5 m straw has nowhere to lie.
        self.refused(["dem", "run", self.scenario("lengths: [0.05]", "lengths: [0.5]")],
                     "straw.lengths: a 0.5 m straw of 0.008 m diameter does not fit in the 0.16 x 0.12 m bin")

    def test_a_rotor_that_reaches_through_a_side_wall_is_refused(self):
        # The VRT rotor (tip radius 0.10 m) with its axis 0.06 m from a wall of the 0.12 m bin
        # sweeps y = -0.04 .. 0.16 m; a bin as wide, 0.2 m, is what it needs. Before, the run
        # poured its bed and blew up minutes later with soil crushed against the wall.
        tool = ("tool: {urdf: %s/urdf/vrt.urdf, rotor: rotor_1, rpm: 281.5, speed: 1.09, depth: 0.02, "
                "start_x: -0.11, y: 0.06}" % SRC)
        with open(self.scenario()) as f:
            text = "\n".join(tool if ln.startswith("tool:") else ln for ln in f.read().splitlines())
        self.refused(["dem", "run", self.path("wide_rotor.yaml", text)], "wide_rotor.yaml: tool.y = 0.06",
                     "reaches across y = -0.04 .. 0.16 m", "bed.width = 0.12 m", "at least 0.2 m")
        # The typed-in rotor of the tiny bin (radius 0.05 m) moved 0.02 m from a wall.
        self.refused(["dem", "run", self.scenario("y: 0.06}", "y: 0.02}")], "tool.y = 0.02",
                     "reaches across y = -0.03 .. 0.07 m")

    def test_bag_sample_refuses_a_drive_that_never_ends(self):
        bag = self.path("s.bag")
        for args, needle in ((["--speed", "0"], "--speed 0"), (["--speed", "1e-9"], "must be 0.01 to 20 m/s"),
                             (["--length", "1e9"], "at most 1e6 m"), (["--seed", "-2"], "--seed -2")):
            with self.subTest(args):
                p = agri("bag", "sample", "--out", bag, *args, ok=False, timeout=30)
                self.assertEqual(p.returncode, 2)
                self.assertIn(needle, p.stderr)
        self.assertFalse(os.path.exists(bag))

    def test_sweep_point_files_name_the_line(self):
        scen = self.path("rs.yaml", "type: response_surface\nparameters: {X1: 1.2, X2: 240, X3: 10}\n"
                         f"responses: {{Y1: {os.path.join(SRC, 'config', 'advisor', 'vrt_y1.yaml')}}}\n")
        for body, needle in (("# design row 1\nX1: 1.1abc\n", "point.yaml:2: X1 \"1.1abc\" is not a number"),
                             ("# design row x\n", "point.yaml:1: design row \"x\" is not a number"),
                             ("X1 1.1\n", "point.yaml:1: \"X1 1.1\" is not name: value")):
            with self.subTest(body):
                pt = self.path("point.yaml", body)
                self.refused(["scenario", "run", scen, "--point", pt], needle)

    def test_plots_go_to_a_folder_with_a_quote_in_its_name(self):
        out = os.path.join(self.tmp, "it's plots")
        agri("doe", "fit", os.path.join(SRC, "test", "data", "vrt_bbd.csv"), "--response", "Y1", "--factors",
             "X1,X2,X3", "--model", "quadratic", "--plots", out)
        self.assertTrue(any(f.endswith(".png") for f in os.listdir(out)))


if __name__ == "__main__":
    unittest.main()
