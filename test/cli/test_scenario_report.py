#!/usr/bin/python3
"""scripts/scenario_report.py on hand-made summaries: each machine's figures against hand
calculations (eq 14 power, eq 16, the knife torque, the strip's soil, the furrow slices),
the warnings a tillage engineer reads first, and refused summaries."""
import json
import os
import subprocess
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_agri_cli import SRC, Base  # noqa: E402


class ScenarioReport(Base):
    def run_report(self, *args):
        return subprocess.run(["/usr/bin/python3", os.path.join(SRC, "scripts", "scenario_report.py"), *args],
                              capture_output=True, text=True)

    def machine_dir(self, machine, scenario_text):
        """The output folder of a machine's run and its scenario file (a header, then YAML)."""
        d = os.path.join(self.tmp, machine)
        os.makedirs(d)
        return d, self.path(machine + ".yaml", scenario_text)

    def report_of(self, machine, d, summary):
        """Writes summary.json into d, runs the report (it must succeed): (report.json, report.md, stderr)."""
        with open(os.path.join(d, "summary.json"), "w") as f:
            json.dump(summary, f)
        r = self.run_report(machine, d)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(d, "report.json")) as f:
            rep = json.load(f)
        with open(os.path.join(d, "report.md")) as f:
            return rep, f.read(), r.stderr

    def refused_report(self, machine, d, summary, needle):
        """Writes summary.json into d: the report must refuse it, naming `needle`."""
        with open(os.path.join(d, "summary.json"), "w") as f:
            json.dump(summary, f)
        r = self.run_report(machine, d)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn(needle, r.stderr)

    def test_plant_equivalent_power_by_hand(self):
        d, scen = self.machine_dir("plant", "# PLANT test bin\n# Departures from the study: a small bin,\n"
                                            "# and no plates.\nmaterials: m.yaml\n")
        summary = {"scenario": scen, "bin_m": [1.1, 0.5, 0.05], "n_particles": 1000, "n_straw": 10,
                   "simulated_s": 0.5, "wall_s": 12.0, "forward_speed_mps": 2.75, "rotor_rpm": 625.0,
                   "tool": "plant.urdf rotor_clear_1", "straw_cleaning_rate_percent": 88.0, "mean_power_w": 1531.0,
                   # The soil's mean torque and force on the rotor over every step of the pass.
                   "mean_axis_torque_nm": -15.0, "mean_force_n": [-200.0, 0.0, 0.0]}
        with open(os.path.join(d, "summary.json"), "w") as f:
            json.dump(summary, f)
        r = self.run_report("plant", d)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(d, "report.json")) as f:
            rep = json.load(f)
        # eq (14): M n / 9550 + F v / 3600 with M = 15 N m, n = 625 r/min, F = 200 N, v = 9.9 km/h.
        self.assertAlmostEqual(rep["figures"]["equivalent_power_kw"], 15 * 625 / 9550 + 200 * 9.9 / 3600, places=9)
        self.assertEqual(rep["study"], {"straw_cleaning_rate_percent": 91.03, "equivalent_power_kw": 9.79})
        self.assertEqual(rep["departures"], "Departures from the study: a small bin, and no plates.")
        with open(os.path.join(d, "report.md")) as f:
            md = f.read()
        self.assertIn("| equivalent_power_kw | 1.53 | 9.79 |", md)
        self.assertIn("1000 particles", md)

    def test_cult_breakage_and_knife_torque(self):
        d, scen = self.machine_dir("cult", "# CULT test bin\n# Departures from the study: shallow.\n"
                                           "materials: m.yaml\ntool: {depth: 0.05}\n")
        summary = {"scenario": scen, "bin_m": [0.75, 0.6, 0.08], "n_particles": 2000, "n_straw": 0,
                   "simulated_s": 1.0, "wall_s": 30.0, "forward_speed_mps": 0.75, "rotor_rpm": 275.0,
                   "tool": "cult.urdf rotor_cult", "straw_cleaning_rate_percent": None,
                   "worked_soil_breakage_rate_percent": 70.0, "bonds": 1000, "bonds_broken": 250,
                   "mean_power_w": 300.0,
                   # Four 20 mm bands, one without soil: the line names 3, from 20 to 95 %, 2 over half.
                   "worked_breakage_by_band": [{"y_m": 0.01, "soil_kg": 2.0, "percent": 20.0},
                                               {"y_m": 0.03, "soil_kg": 3.0, "percent": 95.0},
                                               {"y_m": 0.05, "soil_kg": 0.0, "percent": None},
                                               {"y_m": 0.07, "soil_kg": 5.0, "percent": 76.0}]}
        with open(os.path.join(d, "summary.json"), "w") as f:
            json.dump(summary, f)
        with open(os.path.join(d, "tool.csv"), "w") as f:
            f.write("t_s,force_x_n,force_y_n,force_z_n,axis_torque_nm,power_w\n")
            for k in range(200):  # 0.4 s: more than one revolution at 275 r/min
                f.write(f"{0.002 * (k + 1)},-50,0,0,-10,0\n")
        with open(os.path.join(d, "tool_parts.csv"), "w") as f:
            # Two knives driven against 10 and 20 N (torque = -F R, R = 0.227 m).
            f.write("t_s,part,link,force_x_n,force_y_n,force_z_n,axis_torque_nm\n")
            for k in range(200):
                f.write(f"{0.002 * (k + 1)},0,knife_a,0,0,0,{-10 * 0.227}\n{0.002 * (k + 1)},1,knife_b,0,0,0,{-20 * 0.227}\n")
        # The worked volume's clods: 7 of its 10 kg in clods under 25 mm, as the summary's 70 %.
        with open(os.path.join(d, "worked_clods.csv"), "w") as f:
            f.write("diameter_m,mass_in_worked_volume_kg\n0.150,1.5\n0.010,3.0\n0.030,1.0\n0.020,4.0\n0.060,0.5\n")
        r = self.run_report("cult", d)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(d, "report.json")) as f:
            fig = json.load(f)["figures"]
        self.assertEqual(fig["soil_breakage_rate_percent"], 70.0)
        for key, share in (("clods_0_25_mm_percent", 70.0), ("clods_25_50_mm_percent", 10.0),
                           ("clods_50_100_mm_percent", 5.0), ("clods_100_up_mm_percent", 15.0)):
            self.assertAlmostEqual(fig[key], share, places=9)
        self.assertEqual(fig["worked_clods"], 5)
        with open(os.path.join(d, "report.md")) as f:
            md = f.read()
        self.assertIn("| 0-25 mm | 70.0 |", md)
        self.assertIn("| 100 mm and more | 15.0 |", md)
        self.assertGreater(os.path.getsize(os.path.join(d, "clod_sizes.png")), 1000)
        self.assertIn("Across the strip, in 3 bands 20 mm wide, the breakage runs from 20.0 to 95.0 %; "
                      "2 bands are over 50 %.", md)
        self.assertGreater(os.path.getsize(os.path.join(d, "breakage_by_band.png")), 1000)
        self.assertEqual(fig["bonds_broken_percent"], 25.0)
        self.assertAlmostEqual(fig["dem_mean_drive_torque_nm"], 10.0, places=12)
        self.assertEqual(fig["mean_driving_torque_nm"], fig["dem_mean_drive_torque_nm"])
        # The analytic torque: four discs, knives in the soil for a share of the revolution.
        with open(os.path.join(d, "knife.json")) as f:
            stroke = json.load(f)["stroke"]
        peak = max(p["fs"] for p in stroke)
        self.assertGreater(fig["analytic_mean_drive_torque_nm"], 0.0)
        self.assertLess(fig["analytic_mean_drive_torque_nm"], 0.227 * 4 * 4 * peak)
        self.assertGreater(os.path.getsize(os.path.join(d, "knife_force.png")), 1000)
        # One knife: the DEM's peak and mean over the last revolution (10 and 20 N knives), the
        # analytic Fs of one knife sampled every 2 deg (its peak at most the stroke's).
        self.assertEqual(fig["knife_knives"], 2)
        self.assertAlmostEqual(fig["knife_dem_peak_n"], 20.0, places=9)
        self.assertAlmostEqual(fig["knife_dem_mean_n"], 15.0, places=9)
        self.assertLessEqual(fig["knife_analytic_peak_n"], peak + 1e-9)
        self.assertGreater(fig["knife_analytic_peak_n"], 0.9 * peak)
        self.assertAlmostEqual(fig["knife_analytic_mean_n"] * 0.227 * 4 * 4, fig["analytic_mean_drive_torque_nm"],
                               places=6)
        # Clods of another run: 8 kg of 10 under 25 mm against the summary's 70 %.
        with open(os.path.join(d, "worked_clods.csv"), "w") as f:
            f.write("diameter_m,mass_in_worked_volume_kg\n0.010,8.0\n0.030,2.0\n")
        self.refused_report("cult", d, summary, "the files are of two runs")

    def test_plow_burial_beside_eq16(self):
        d, scen = self.machine_dir("plow", "# PLOW test bin\n# Departures from the study: half scale.\n"
                                           "materials: m.yaml\ntool: {plough: {theta: 10, delta_theta: 9}}\n")
        summary = {"scenario": scen, "bin_m": [0.9, 0.55, 0.125], "n_particles": 3000, "n_straw": 0,
                   "simulated_s": 0.7, "wall_s": 20.0, "forward_speed_mps": 1.1, "rotor_rpm": 0.0,
                   "tool": "plough body", "straw_cleaning_rate_percent": None,
                   "surface_soil_burial_rate_percent_per_box": [80.0, None, 60.0], "straw_burial_rate_percent": 40.0,
                   "box_tilled_soil_kept_percent_per_box": [90.0, 80.0, None],
                   # Two bodies of 150 mm working width: both turned their slices.
                   "plough_working_width_m": 0.15, "slice_lateral_displacement_m": [0.16, 0.09],
                   "slice_forward_displacement_m": [0.05, 0.12], "slice_top_layer_z_m": [0.03, 0.04],
                   "slice_middle_z_m": [0.06, 0.05]}
        with open(os.path.join(d, "summary.json"), "w") as f:
            json.dump(summary, f)
        r = self.run_report("plow", d)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(d, "report.json")) as f:
            fig = json.load(f)["figures"]
        self.assertEqual(fig["surface_soil_burial_rate_percent"], 70.0)  # the boxes with top-layer soil
        self.assertEqual(fig["boxes"], 2)
        # eq (16) at theta = 10, delta_theta = 9 deg, by hand.
        eq16 = -133.4 + 2.92 * 10 + 36.5 * 9 - 0.012 * 90 - 0.11 * 100 - 1.61 * 81
        self.assertAlmostEqual(fig["eq16_fitted_percent"], eq16, places=9)
        self.assertEqual(fig["straw_burial_rate_percent"], 40.0)
        self.assertEqual(fig["box_soil_kept_percent"], 85.0)  # the boxes that held soil before
        with open(os.path.join(d, "report.md")) as f:
            self.assertNotIn("Warning", f.read())
        # Boxes the bodies emptied: the report says eq (15) is then of the crumbs left.
        summary["box_tilled_soil_kept_percent_per_box"] = [6.0, 9.0, None]
        with open(os.path.join(d, "summary.json"), "w") as f:
            json.dump(summary, f)
        self.assertEqual(self.run_report("plow", d).returncode, 0)
        with open(os.path.join(d, "report.md")) as f:
            md = f.read()
        self.assertIn("| tilled soil left in the measured boxes, % of before | 7.5 |", md)
        self.assertIn("keep only 8 % of their soil", md)
        self.assertIn("| body 1's furrow slice: aside towards the furrow / on, mm | 160 / 50 | |", md)
        self.assertNotIn("did not turn its slice", md)
        # A body that pushes its slice on (and one whose top layer stays on top) is named; each
        # criterion that fails is said, with the value and the bound (half of 150 mm = 75 mm).
        summary.update({"slice_lateral_displacement_m": [-0.02, 0.08], "slice_forward_displacement_m": [0.31, 0.02],
                        "slice_top_layer_z_m": [0.03, 0.07]})
        rep, _, err = self.report_of("plow", d, summary)
        self.assertEqual(rep["figures"]["slice_lateral_displacement_m"], [-0.02, 0.08])
        self.assertEqual(rep["figures"]["slice_forward_displacement_m"], [0.31, 0.02])
        turned = [w for w in rep["warnings"] if "did not turn its slice" in w]
        self.assertEqual(len(turned), 2)
        self.assertIn("body 1 did not turn its slice: it moved -20 mm towards the furrow, under half the 150 mm "
                      "working width; it was pushed 310 mm on", turned[0])
        self.assertIn("body 2 did not turn its slice: its top layer lies at 70 mm, not below the slice's middle "
                      "(50 mm)", turned[1])
        self.assertIn("the measured boxes keep only 8 % of their soil", rep["warnings"][0])
        self.assertIn("did not turn its slice", err)
        del summary["slice_middle_z_m"]
        self.refused_report("plow", d, summary, "slice_middle_z_m")

    def test_vrt_strip_kept_and_the_dug_out_warning(self):
        d, scen = self.machine_dir("vrt", "# VRT test bin\n# Departures from the study: one rotor.\nmaterials: m.yaml\n")
        summary = {"scenario": scen, "bin_m": [0.82, 0.45, 0.2], "n_particles": 5000, "n_straw": 20,
                   "simulated_s": 0.8, "wall_s": 60.0, "forward_speed_mps": 1.09, "rotor_rpm": 281.5,
                   "tool": "vrt.urdf rotor_1", "straw_cleaning_rate_percent": 80.0, "flatness_mm": 9.5,
                   "strip_soil_kept_percent": 82.5, "strip_surface_level_before_m": 0.2005,
                   "strip_surface_level_after_m": 0.2104}
        rep, md, _ = self.report_of("vrt", d, summary)
        self.assertEqual(rep["figures"]["strip_soil_kept_percent"], 82.5)
        self.assertAlmostEqual(rep["figures"]["strip_surface_level_before_mm"], 200.5, places=9)
        self.assertAlmostEqual(rep["figures"]["strip_surface_level_after_mm"], 210.4, places=9)
        self.assertEqual(rep["warnings"], [])
        self.assertIn("| tilled soil of the strip still in it, % | 82.5 | |", md)
        self.assertIn("| mean surface level of the strip, before / after, mm | 200.5 / 210.4 | |", md)
        self.assertNotIn("Warning", md)
        self.assertNotIn("beside the strip", md)  # a summary from before they were counted
        # Where the rest went, and how the strip's soil moved: 10.0 + 5.0 + 2.5 + 82.5 = 100.
        summary.update({"strip_soil_beside_plus_y_percent": 10.0, "strip_soil_beside_minus_y_percent": 5.0,
                        "strip_soil_out_of_bin_percent": 2.5, "strip_soil_porosity_before": 0.4912,
                        "strip_soil_porosity_after": 0.4437,
                        "strip_soil_displacement_p10_p50_p90_m": {"x": [-0.12, 0.0, 0.034], "y": [-0.01, 0.002, 0.25],
                                                                  "z": [-0.05, -0.004, 0.0]}})
        rep, md, _ = self.report_of("vrt", d, summary)
        self.assertEqual(rep["figures"]["strip_soil_beside_plus_y_percent"], 10.0)
        self.assertIn("| the rest: beside the strip to +y / to -y / out of the bin, % | 10.0 / 5.0 / 2.5 | |", md)
        self.assertIn("| porosity of the strip's soil, pan to surface, before / after | 0.491 / 0.444 | |", md)
        self.assertIn("| the strip's soil moved along x (10th / 50th / 90th percentile by mass), mm | -120 / 0 / 34 | |", md)
        self.assertIn("| the strip's soil moved along y (10th / 50th / 90th percentile by mass), mm | -10 / 2 / 250 | |", md)
        # A rotor that threw a third of the strip out: the report warns, on stderr too.
        summary["strip_soil_kept_percent"] = 64.0
        rep, md, err = self.report_of("vrt", d, summary)
        self.assertIn("only 64 % of the strip's tilled soil", err)
        self.assertEqual(len(rep["warnings"]), 1)
        self.assertIn("**Warning:** only 64 % of the strip's tilled soil is still in the strip", md)
        # A summary without the strip's count is refused, naming the key.
        del summary["strip_soil_kept_percent"]
        self.refused_report("vrt", d, summary, "strip_soil_kept_percent")

    def test_missing_outputs(self):
        r = self.run_report("plant", os.path.join(self.tmp, "nothing"))
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("summary.json is missing", r.stderr)
        r = self.run_report("plow", self.tmp)
        self.assertNotEqual(r.returncode, 0)


if __name__ == "__main__":
    unittest.main(verbosity=2)
