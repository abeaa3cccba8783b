#!/usr/bin/python3
"""End-to-end tests of the `agri` command line (blade, doe design/fit/anova/optimize/sweep):
JSON outputs against the studies and hand calculations, and every failure path's message."""
import csv
import json
import math
import os
import re
import shutil
import subprocess
import tempfile
import unittest

AGRI = os.environ.get("AGRI", "agri")
SRC = os.environ.get("AMS_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BBD = os.path.join(SRC, "test", "data", "vrt_bbd.csv")


# A sanitizer build runs several times slower (scripts/test --sanitize): its limits scale.
TIMEOUT_SCALE = float(os.environ.get("AMS_TIMEOUT_SCALE", "1"))


def agri(*args, ok=True, timeout=120):
    p = subprocess.run([AGRI, *args], capture_output=True, text=True, timeout=timeout * TIMEOUT_SCALE)
    if ok and p.returncode != 0:
        raise AssertionError(f"agri {' '.join(args)} failed ({p.returncode}):\n{p.stdout}\n{p.stderr}")
    return p


class Base(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def path(self, name, text=None):
        p = os.path.join(self.tmp, name)
        if text is not None:
            with open(p, "w") as f:
                f.write(text)
        return p

    def scenario(self, out):
        """test/data/dem_tiny.yaml writing to `out`."""
        with open(os.path.join(SRC, "test", "data", "dem_tiny.yaml")) as f:
            text = f.read().replace("../../config/dem/", os.path.join(SRC, "config", "dem") + "/")
        return self.path(f"tiny_{os.path.basename(out)}.yaml", text.replace("dir: OUT", f"dir: {out}"))

    def fails_with(self, args, *needles):
        p = agri(*args, ok=False)
        self.assertNotEqual(p.returncode, 0, p.stdout)
        for n in needles:
            self.assertIn(n, p.stderr + p.stdout)



class Cli(Base):
    # ------------------------------------------------------------------ blade
    def test_blade_vrt_optimum(self):
        j = json.loads(agri("blade", "--axis", "vertical", "--radius", "0.1", "--blades", "2",
                            "--speed", "1.09", "--rpm", "281.5", "--json").stdout)
        self.assertAlmostEqual(j["cutting_pitch_m"], 30 * 1.09 / 281.5, places=9)
        w = 281.5 * math.pi / 30
        self.assertAlmostEqual(j["speed_ratio"], 0.1 * w / 1.09, places=9)
        self.assertAlmostEqual(j["tip_speed_max_mps"], 0.1 * w + 1.09, places=9)

    def test_blade_urdf_rotor_and_errors(self):
        j = json.loads(agri("blade", "--urdf", os.path.join(SRC, "urdf", "cult.urdf"), "--rotor",
                            "rotor_cult_joint", "--speed", "0.75", "--rpm", "275", "--depth", "0.18",
                            "--json").stdout)
        self.assertEqual(j["blades_per_disc"], 4)
        self.assertAlmostEqual(j["radius_m"], 0.227, places=9)
        self.fails_with(["blade", "--urdf", os.path.join(SRC, "urdf", "cult.urdf"), "--rotor", "nope",
                         "--speed", "1", "--rpm", "1"], "nope", "rotor_cult_joint")
        self.fails_with(["blade", "--axis", "vertical", "--radius", "0.1", "--blades", "2",
                         "--speed", "-1", "--rpm", "100"], "--speed")

    # ------------------------------------------------------------------ doe
    def test_fit_json_reproduces_the_published_anova(self):
        j = json.loads(agri("doe", "fit", BBD, "--response", "Y1", "--factors", "X1,X2,X3",
                            "--model", "quadratic", "--json").stdout)
        rows = {r["source"]: r for r in j["anova"]}
        self.assertAlmostEqual(rows["model"]["ss"], 672.68, delta=0.005)
        self.assertAlmostEqual(rows["model"]["f"], 14.94, delta=0.005)
        self.assertAlmostEqual(rows["lack_of_fit"]["p"], 0.6896, delta=0.00005)
        self.assertAlmostEqual(rows["pure_error"]["ss"], 25.17, delta=0.005)
        self.assertIsNone(rows["total"]["f"])
        for key in ("coefficients", "anova", "r2", "r2_adj", "r2_pred"):
            self.assertIn(key, j)
        self.assertIn("X1*X2", j["coefficients"])
        self.assertIn("X3^2", j["coefficients"])
        pruned = json.loads(agri("doe", "fit", BBD, "--response", "Y2", "--factors", "X1,X2,X3",
                                 "--prune", "0.05", "--json").stdout)
        self.assertEqual(pruned["removed_terms"], ["X2*X3"])
        self.assertAlmostEqual(pruned["coefficients"]["X1^2"], 0.84, delta=0.01)

    def test_fit_terms_plots_and_report(self):
        out = os.path.join(self.tmp, "plots")
        md = agri("doe", "fit", BBD, "--response", "Y1", "--factors", "X1,X2,X3", "--terms",
                  "X1,X2,X3,X1*X2,X2*X3,X1^2,X2^2,X3^2", "--plots", out).stdout
        self.assertIn("| model | 672.19 | 8 |", md)
        for pair in ("X1_X2", "X1_X3", "X2_X3"):
            self.assertTrue(os.path.getsize(os.path.join(out, f"Y1_{pair}.png")) > 1000)

    def test_optimize_lands_near_the_published_optimum(self):
        y1, y2 = self.path("y1.yaml"), self.path("y2.yaml")
        for resp, path in (("Y1", y1), ("Y2", y2)):
            agri("doe", "fit", BBD, "--response", resp, "--factors", "X1,X2,X3", "--prune", "0.05",
                 "--coded-ranges", "X1=0.9:1.5,X2=180:300,X3=5:15", "--export", path)
        best = json.loads(agri("doe", "optimize", "--goal", f"{y1}:max", "--goal", f"{y2}:min",
                               "--json").stdout)[0]
        self.assertAlmostEqual(best["factors"]["X1"], 1.09, delta=0.03)
        self.assertAlmostEqual(best["factors"]["X2"], 280, delta=15)
        self.assertAlmostEqual(best["factors"]["X3"], 7.0, delta=1.0)
        self.assertGreaterEqual(best["responses"]["Y1"], 81.5)
        self.assertLessEqual(best["responses"]["Y2"], 8.8)
        fixed = json.loads(agri("doe", "optimize", "--goal", f"{y1}:max", "--goal", f"{y2}:min",
                                "--fix", "X3=15", "--json").stdout)[0]
        self.assertAlmostEqual(fixed["factors"]["X3"], 15.0, delta=1e-6)
        self.fails_with(["doe", "optimize", "--goal", f"{y1}:max", "--fix", "X3=20"],
                        "X3=20", "outside the fitted region")

    def test_design_sheets(self):
        out = self.path("bbd.csv")
        agri("doe", "design", "--type", "bbd", "--factors", "X1=0.9:1.5,X2=180:300,X3=5:15",
             "--centre", "5", "--out", out)
        with open(out) as f:
            lines = f.read().strip().split("\n")
        self.assertEqual(len(lines), 18)
        self.assertEqual(lines[1], "1,1,0.9,180,10,-1,-1,0")  # Wei et al. 2024 run 1
        a = agri("doe", "design", "--type", "ccd", "--factors", "a=0:1,b=0:1", "--centre", "8",
                 "--seed", "5").stdout
        b = agri("doe", "design", "--type", "ccd", "--factors", "a=0:1,b=0:1", "--centre", "8",
                 "--seed", "5").stdout
        self.assertEqual(a, b)
        self.assertEqual(len(a.strip().split("\n")), 17)
        self.fails_with(["doe", "design", "--type", "bbd", "--factors", "a=1:0,b=0:1,c=0:1"], "low must be < high")

    def test_anova_on_categorical_factors_by_hand(self):
        csv = self.path("oa.csv", "A,B,y\na,x,1\na,y,3\nb,x,5\nb,y,11\n")
        j = json.loads(agri("doe", "anova", csv, "--response", "y", "--categorical", "A,B", "--json").stdout)
        rows = {r["source"]: r for r in j["anova"]}
        self.assertAlmostEqual(rows["A"]["ss"], 36.0)
        self.assertAlmostEqual(rows["B"]["ss"], 16.0)
        self.assertAlmostEqual(rows["A"]["f"], 9.0)
        self.fails_with(["doe", "anova", csv, "--response", "y", "--categorical", "A,B",
                         "--interactions", "A*C"], "A*C")

    def test_bad_csv_inputs_name_row_and_column(self):
        missing = self.path("missing.csv", "x,y\n1,2\n2,\n3,5\n4,4\n")
        self.fails_with(["doe", "fit", missing, "--response", "y", "--model", "linear"],
                        "missing.csv:3", '"y" is empty')
        text = self.path("text.csv", "x,y\n1,2\nabc,3\n3,5\n4,4\n")
        self.fails_with(["doe", "fit", text, "--response", "y", "--model", "linear"],
                        "text.csv:3", '"x" holds "abc"')
        few = self.path("few.csv", "x,y\n1,2\n2,3\n3,5\n")
        self.fails_with(["doe", "fit", few, "--response", "y", "--model", "quadratic"], "too few runs")
        alias = self.path("alias.csv", "a,b,y\n0,0,1\n1,2,2\n2,4,3\n3,6,5\n4,8,4\n")
        self.fails_with(["doe", "fit", alias, "--response", "y", "--model", "linear"], "rank deficient")
        const = self.path("const.csv", "x,y\n1,2\n2,2\n3,2\n4,2\n")
        self.fails_with(["doe", "fit", const, "--response", "y", "--model", "linear"], '"y" is constant')
        box = self.path("box.csv", "x,y\n-1,2\n0,3\n7,5\n1,4\n")
        self.fails_with(["doe", "fit", box, "--response", "y", "--model", "linear", "--coded-ranges",
                         "x=0:10"], "box.csv:4", '"x" = 7', "outside the coded design box")
        self.fails_with(["doe", "fit", BBD, "--response", "Y9"], "no column \"Y9\"")

    def test_sweep_with_a_response_surface_scenario(self):
        y1 = self.path("y1.yaml")
        agri("doe", "fit", BBD, "--response", "Y1", "--factors", "X1,X2,X3", "--prune", "0.05",
             "--coded-ranges", "X1=0.9:1.5,X2=180:300,X3=5:15", "--export", y1)
        # The design's columns speed and rpm map onto the model's factors X1 and X2.
        scen = self.path("scenario.yaml", "type: response_surface\n"
                         "parameters: {X1: 1.2, X2: 240, X3: 10}\n"
                         "map: {speed: X1, rpm: X2}\nresponses: {Y1: y1.yaml}\n")
        design = self.path("design.csv", "run,speed,rpm,X3\n1,1.09,281.5,6.89\n2,1.2,240,10\n3,2.5,240,10\n")
        out = self.path("responses.csv")
        p = agri("doe", "sweep", design, "--scenario", scen, "--jobs", "2", "--out", out)
        self.assertIn("2 ok, 1 failed", p.stderr)
        with open(out) as f:
            rows = list(csv.reader(f))
        header = rows[0]
        r1 = dict(zip(header, rows[1]))
        # Eq (9) at the published optimum gives 81.86 (hand-checked in test_desirability).
        self.assertAlmostEqual(float(r1["Y1"]), 81.86, delta=0.05)
        self.assertAlmostEqual(float(dict(zip(header, rows[2]))["Y1"]), 79.52, delta=1e-6)  # centre
        self.assertEqual(dict(zip(header, rows[3]))["status"], "failed")
        self.assertIn("outside the fitted region", rows[3][-1])
        again = agri("doe", "sweep", design, "--scenario", scen, "--jobs", "2", "--out", out)
        self.assertIn("2 already done, running 1", again.stderr)


class KnifeCli(Base):
    def test_knife_json_by_hand(self):
        out = self.path("knife.json")
        agri("knife", "--samples", "5", "--json", out)
        with open(out) as f:
            j = json.load(f)
        w = 275 * math.pi / 30
        self.assertAlmostEqual(j["s_m"], 0.75 * 60 / (275 * 4), places=12)
        self.assertAlmostEqual(j["speed_ratio"], 0.227 * w / 0.75, places=9)
        mid = j["stroke"][2]  # the bottom of the stroke: alpha = 270 deg, depth a
        self.assertAlmostEqual(mid["alpha_deg"], 270.0, places=9)
        self.assertAlmostEqual(mid["depth_m"], 0.18, places=12)
        fr = 0.5 * 0.11125 * 1e4 * j["s_m"] * w * (2 * 0.227 * 0.07 - 0.07 ** 2) * math.sin(math.radians(150))
        self.assertAlmostEqual(mid["fr_n"], fr, places=9)
        self.assertFalse(j["edge_scan"][-1]["breaks"])  # a 0.20 m edge
        self.assertTrue(all(e["breaks"] for e in j["edge_scan"] if 0.05 - 1e-9 <= e["edge_length_m"] <= 0.11 + 1e-9))
        best = max(j["bend_scan"], key=lambda b: b["stress_on_the_way_out_pa"])
        self.assertEqual(best["bend_angle_deg"], 150.0)

    def test_knife_bad_input(self):
        self.fails_with(["knife", "--depth", "0.6"], "depth", "0.6", "below the disc diameter")
        self.fails_with(["knife", "--sense", "sideways"], "--sense", "sideways")
        self.fails_with(["knife", "--rpm", "0"], "rpm", "> 0")


class QualityCli(Base):
    def test_spacing_json_by_hand(self):
        # Row 1: 0, 0.1, 0.2, 0.23 (double), 0.33, 0.59 (2.6 Xr gap): 5 spacings.
        csv_path = self.path("pos.csv", "row,position_m\n" + "".join(
            f"1,{x}\n" for x in (0, 0.1, 0.2, 0.23, 0.33, 0.59)) + "2,0\n2,0.1\n2,0.21\n")
        j = json.loads(agri("spacing", csv_path, "--nominal", "0.1", "--json").stdout)
        r1 = j["rows"]["1"]
        self.assertEqual(r1["count"], 5)
        self.assertAlmostEqual(r1["multiple_index"], 20.0)
        self.assertAlmostEqual(r1["miss_index"], 20.0)
        self.assertAlmostEqual(r1["qualified_index"], 60.0)
        self.assertEqual(r1["divisions"], {"I": 1, "II": 3, "III": 0, "IV": 1, "V": 0})
        self.assertEqual(j["count"], 7)
        # Qualified of all rows: 0.1, 0.1, 0.1, 0.1, 0.11 -> CV = 100 * 0.0044721 / 0.102.
        self.assertAlmostEqual(j["cv_qualified_percent"], 100 * 0.00447214 / 0.102, places=3)
        self.assertAlmostEqual(j["precision_percent"], 100 * 0.00447214 / 0.1, places=3)
        sp = self.path("sp.csv", "spacing_m\n0.1\n0.04\n0.16\n")
        k = json.loads(agri("spacing", sp, "--nominal", "0.1", "--json").stdout)
        self.assertAlmostEqual(k["miss_index"], 100 / 3)
        # No data is not zero: one seed per row has no spacing, so no index; one qualified
        # spacing has no CV.
        one = self.path("one.csv", "row,position_m\n1,0\n2,0.5\n3,0\n3,0.1\n3,0.4\n")
        n = json.loads(agri("spacing", one, "--nominal", "0.1", "--json").stdout)
        for k in ("qualified_index", "miss_index", "cv_qualified_percent", "mean_m"):
            self.assertIsNone(n["rows"]["1"][k], k)
        self.assertEqual(n["rows"]["1"]["count"], 0)
        self.assertAlmostEqual(n["rows"]["3"]["qualified_index"], 50.0)
        self.assertIsNone(n["rows"]["3"]["cv_qualified_percent"])
        text = agri("spacing", one, "--nominal", "0.1").stdout
        self.assertIn("row 1: 0 spacings: no index is defined (no data)", text)
        self.assertIn("CV and precision not available (under 2 qualified spacings)", text)

    def test_spacing_bad_lines(self):
        bad = self.path("bad.csv", "spacing_m\n0.1\nx\n")
        self.fails_with(["spacing", bad, "--nominal", "0.1"], "bad.csv:3", "spacing_m")
        back = self.path("back.csv", "position_m\n0\n0.2\n0.1\n")
        self.fails_with(["spacing", back, "--nominal", "0.1"], "back.csv:4", "behind")
        none = self.path("none.csv", "z\n1\n")
        self.fails_with(["spacing", none, "--nominal", "0.1"], "spacing_m or position_m")

    def test_profile_and_meter(self):
        prof = self.path("p.csv", "line,z_m\n1,0.10\n1,0.08\n2,0.50\n2,0.47\n")
        j = json.loads(agri("profile", prof, "--json").stdout)
        self.assertAlmostEqual(j["flatness_mm"], 15.0, places=9)  # hand-computed in test_seedbed_indices
        m = json.loads(agri("meter", "--crop", "soybean", "--ratio", "0.55", "--json").stdout)
        self.assertEqual(round(m["spacing_mm"]), 105)
        c = json.loads(agri("meter", "--crop", "corn", "--spacing-mm", "80", "--json").stdout)
        self.assertAlmostEqual(c["ratio"], 1.98, delta=0.005)
        f = json.loads(agri("meter", "--fertilizer-ratio", "1.12", "--json").stdout)
        self.assertAlmostEqual(f["soybean_g_per_rev"], 68.7, delta=0.05)
        self.assertAlmostEqual(f["corn_kg_per_hm2"], 1035, delta=0.5)
        self.fails_with(["meter", "--crop", "corn"], "exactly one of --ratio or --spacing-mm")

    def test_bag_import(self):
        import rosbag
        gnss = self.path("gnss.csv", "time,x,y,speed\n10.0,0,0,2\n10.5,1,0,2\n11.0,2,0,2\n")
        seeds = self.path("seeds.csv", "time,row\n10.1,1\n10.15,1\n10.2,3\n")
        depth = self.path("depth.csv", "time,depth_m\n10.2,0.045\n")
        prof = self.path("prof.csv", "time,line,y_m,z_m\n10.3,1,-0.1,0.01\n10.3,1,0.1,0.02\n")
        out = self.path("trial.bag")
        agri("bag", "import", "--out", out, "--gnss", gnss, "--seeds", seeds, "--depth", depth,
             "--profiles", prof, "--time-offset", "1000")
        with rosbag.Bag(out) as b:
            msgs = list(b.read_messages())
        topics = {t for t, _, _ in msgs}
        self.assertEqual(topics, {"/ground_speed", "/implement/odom", "/seed_drops",
                                  "/seedbed/tillage_depth", "/seedbed/profile_cloud"})
        seeds_in = [(m.row, m.sensor_time.to_sec(), t.to_sec()) for tp, m, t in msgs if tp == "/seed_drops"]
        self.assertEqual([s[0] for s in seeds_in], [1, 1, 3])
        self.assertAlmostEqual(seeds_in[1][1], 1010.15, places=6)
        self.assertAlmostEqual(seeds_in[1][2], 1010.15, places=6)  # bag time = stamp
        badrow = self.path("badrow.csv", "time,row\n1.0,1\n2.0,0\n")
        self.fails_with(["bag", "import", "--out", self.path("x.bag"), "--seeds", badrow],
                        "badrow.csv:3", "row 0")
        badtime = self.path("badtime.csv", "time,row\n1.0,1\nsoon,2\n")
        self.fails_with(["bag", "import", "--out", self.path("y.bag"), "--seeds", badtime],
                        "badtime.csv:3", '"time" holds "soon"')


class DemCli(Base):

    def test_run_writes_every_output(self):
        out = os.path.join(self.tmp, "a")
        j = json.loads(agri("dem", "run", self.scenario(out)).stdout)
        for k in ("n_particles", "n_straw", "dt", "simulated_s", "wall_s", "flatness_mm", "mean_power_w"):
            self.assertTrue(math.isfinite(j[k]), k)
        self.assertGreater(j["n_straw"], 5)
        # Straw burial: the straw on the worked strip's surface before (all of it lies on top
        # then) is a part of all the straw; the rate is a share of it.
        straw_mass = sum(float(r["mass_kg"]) for r in csv.DictReader(open(os.path.join(out, "straw_before.csv"))))
        self.assertGreater(j["surface_straw_before_kg"], 0.0)
        self.assertLessEqual(j["surface_straw_before_kg"], straw_mass + 1e-12)
        self.assertLessEqual(j["straw_burial_rate_percent"], 100.0)
        # The VRT soil is bonded (its materials file's bonds): the rotor breaks some.
        self.assertGreater(j["bonds"], 100)
        self.assertLessEqual(j["bonds_broken"], j["bonds"])
        for f in ("heightmap_before.csv", "heightmap_after.csv", "tool.csv", "straw_boxes.csv", "tracer_boxes.csv",
                  "straw_before.csv", "straw_after.csv",
                  "clods.csv", "frame_0.vtk", "frame_final.vtk", "summary.json", "final.ckpt"):
            self.assertTrue(os.path.getsize(os.path.join(out, f)) > 0, f)
        with open(os.path.join(out, "tool.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertGreater(len(rows), 50)
        self.assertTrue(any(abs(float(r["axis_torque_nm"])) > 0 for r in rows))  # the blades met soil
        # The demo's soil-bin report on this run: the same numbers, both plots, the study beside.
        rep = os.path.join(self.tmp, "report")
        os.makedirs(rep)
        r = subprocess.run(["/usr/bin/python3", os.path.join(SRC, "scripts", "demo_dem_report.py"), out, rep],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(rep, "report.json")) as f:
            rj = json.load(f)
        self.assertEqual(rj["straw_cleaning_rate_percent"], j["straw_cleaning_rate_percent"])
        self.assertEqual(rj["flatness_mm"], j["flatness_mm"])
        self.assertEqual(rj["strip_soil_kept_percent"], j["strip_soil_kept_percent"])
        self.assertGreater(j["strip_soil_kept_percent"], 0.0)
        self.assertLessEqual(j["strip_soil_kept_percent"], 100.0)
        with open(os.path.join(rep, "report.md")) as f:
            self.assertEqual("**Warning:** only" in f.read(), j["strip_soil_kept_percent"] < 70.0)
        for k in ("n_particles", "simulated_s", "wall_s"):
            self.assertEqual(rj[k], j[k])
        self.assertAlmostEqual(rj["study_straw_cleaning_rate_percent"]["measured"], (79.75 + 78.90 + 79.90) / 3)
        self.assertIn("81.95", r.stdout)
        for png in ("soil_heightmap.png", "straw_before_after.png"):
            self.assertGreater(os.path.getsize(os.path.join(rep, png)), 1000)
        with open(os.path.join(out, "straw_after.csv")) as f:
            self.assertEqual(len(list(csv.DictReader(f))), j["n_straw"])
        missing = subprocess.run(["/usr/bin/python3", os.path.join(SRC, "scripts", "demo_dem_report.py"), rep, rep],
                                 capture_output=True, text=True)
        self.assertNotEqual(missing.returncode, 0)
        self.assertIn("summary.json is missing", missing.stderr)
        # Tracer-layer masses per box; eq 15 recomputed here from them.
        with open(os.path.join(out, "tracer_boxes.csv")) as f:
            tr = list(csv.DictReader(f))
        self.assertEqual(len(tr), 3 * len(j["surface_soil_burial_rate_percent_per_box"]))
        for b, rate in enumerate(j["surface_soil_burial_rate_percent_per_box"]):
            top = [r for r in tr if int(r["box"]) == b and r["layer"] == "0"][0]
            whole = sum(float(top[k]) for k in ("mass_top_third_kg", "mass_middle_third_kg", "mass_bottom_third_kg"))
            if whole > 0:
                self.assertAlmostEqual(rate, 100 * float(top["mass_bottom_third_kg"]) / whole, places=6)
            # The soil the box kept: every layer's mass after over the box's tilled soil before.
            after = sum(float(r[k]) for r in tr if int(r["box"]) == b
                        for k in ("mass_top_third_kg", "mass_middle_third_kg", "mass_bottom_third_kg"))
            before = j["box_tilled_soil_before_kg_per_box"][b]
            self.assertGreater(before, 0.0)
            self.assertAlmostEqual(j["box_tilled_soil_kept_percent_per_box"][b], 100 * after / before, places=6)

    def test_sweep_runs_the_dem_at_each_design_point(self):
        scen = self.path("dem_sweep.yaml", "type: dem\n"
                         f"dem_scenario: {os.path.join(SRC, 'test', 'data', 'dem_tiny.yaml')}\n"
                         "parameters: {speed_mps: 1.09, rotor_rpm: 281.5}\n"
                         "map: {X1: speed_mps, X2: rotor_rpm}\n"
                         "responses: {P: mean_power_w, S: flatness_mm}\n")
        design = self.path("design.csv", "run,X1,X2\n1,0.9,240\n2,1.2,300\n")
        out = self.path("dem_responses.csv")
        p = agri("doe", "sweep", design, "--scenario", scen, "--jobs", "2", "--out", out)
        self.assertIn("2 ok, 0 failed", p.stderr)
        with open(out) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual([r["status"] for r in rows], ["ok", "ok"])
        for r in rows:
            self.assertTrue(math.isfinite(float(r["P"])) and math.isfinite(float(r["S"])))
        self.assertNotEqual(rows[0]["P"], rows[1]["P"])  # the points really differ

    def unbonded_materials(self):
        """materials_vrt.yaml without its bonds list (the same soil, cohesionless)."""
        with open(os.path.join(SRC, "config", "dem", "materials_vrt.yaml")) as f:
            text = f.read()
        self.assertIn("\nbonds:\n", text)
        return self.path("materials_unbonded.yaml", text[:text.index("\nbonds:\n") + 1])

    def firm_materials(self):
        """materials_vrt.yaml with its bonds 8 times as strong. The tiny bin's rotor breaks the
        calibrated VRT clay (c = 22 kPa) wholly into clods under 25 mm; a firmer clay keeps
        some, which is what this test needs to see."""
        with open(os.path.join(SRC, "config", "dem", "materials_vrt.yaml")) as f:
            text = f.read()
        firm, n = re.subn(r"(critical_(?:normal|shear)): ([0-9.eE+-]+)",
                          lambda m: f"{m.group(1)}: {8 * float(m.group(2)):g}", text)
        self.assertEqual(n, 6)  # normal and shear of the three bonded pairs
        return self.path("materials_firm.yaml", firm)

    def test_bonded_soil(self):
        mats = os.path.join(SRC, "config", "dem", "materials_vrt.yaml")
        out = os.path.join(self.tmp, "bonded")
        with open(self.scenario(out)) as f:
            firm = f.read().replace(mats, self.firm_materials())
        bonded = json.loads(agri("dem", "run", self.path("firm.yaml", firm)).stdout)
        loose_out = os.path.join(self.tmp, "loose")
        with open(self.scenario(loose_out)) as f:
            text = f.read()
        loose = json.loads(agri("dem", "run", self.path("loose.yaml", text.replace(mats, self.unbonded_materials()))).stdout)
        # Unbonded soil: every particle is a clod of its own (9-11 mm), all under 25 mm.
        self.assertEqual(loose["bonds"], 0)
        self.assertEqual(loose["worked_soil_breakage_rate_percent"], 100.0)
        self.assertGreater(bonded["bonds"], 100)
        # The rotor breaks some bonds, not all: part of the worked soil stays in clods over
        # 25 mm, where the unbonded soil is all single particles (100 % under 25 mm).
        self.assertGreater(bonded["bonds_broken"], 0)
        self.assertLess(bonded["bonds_broken"], bonded["bonds"])
        self.assertLess(bonded["worked_soil_breakage_rate_percent"], 100.0)
        self.assertLess(bonded["soil_breakage_rate_percent"], 100.0)
        with open(os.path.join(out, "clods.csv")) as f:
            clods = list(csv.DictReader(f))
        self.assertEqual(len(clods), bonded["clods"])
        self.assertTrue(any(float(c["diameter_m"]) > 0.025 for c in clods))
        # The worked volume by clod: its share in clods under 25 mm is the breakage rate.
        with open(os.path.join(out, "worked_clods.csv")) as f:
            worked = [(float(c["diameter_m"]), float(c["mass_in_worked_volume_kg"])) for c in csv.DictReader(f)]
        fine = sum(m for dd, m in worked if dd < 0.025)
        self.assertAlmostEqual(100 * fine / sum(m for _, m in worked), bonded["worked_soil_breakage_rate_percent"],
                               places=6)
        # Across the strip in bands one 10 mm heightmap cell wide: they tile the strip (0.12 m:
        # 12 bands, centres 5 mm in from each edge of y 0 .. 0.12), and their soil, weighted by
        # breakage, gives the whole worked volume's rate. Loose soil: every band 100 %.
        bands = bonded["worked_breakage_by_band"]
        self.assertEqual(len(bands), 12)
        self.assertAlmostEqual(bands[0]["y_m"], 0.005, places=9)
        self.assertAlmostEqual(bands[-1]["y_m"], 0.115, places=9)
        total = sum(b["soil_kg"] for b in bands)
        self.assertGreater(total, 0)
        self.assertAlmostEqual(sum(b["soil_kg"] * (b["percent"] or 0) for b in bands) / total,
                               bonded["worked_soil_breakage_rate_percent"], places=6)
        for b in loose["worked_breakage_by_band"]:
            if b["soil_kg"] > 0:
                self.assertAlmostEqual(b["percent"], 100.0, places=9)

    def test_bed_cache_gives_the_fresh_run(self):
        # The first run pours the bed and stores it; the second takes it from the cache and
        # its every figure equals the first's (only the wall time and the cache flag differ).
        beds = os.path.join(self.tmp, "beds")
        runs = []
        for name in ("cold", "warm"):
            out = os.path.join(self.tmp, name)
            with open(self.scenario(out)) as f:
                text = f.read().replace("output: {", f"output: {{bed_cache: {beds}, ")
            r = agri("dem", "run", self.path(f"{name}.yaml", text))
            runs.append((json.loads(r.stdout), r.stderr))
        (cold, cold_err), (warm, warm_err) = runs
        self.assertFalse(cold["bed_from_cache"])
        self.assertTrue(warm["bed_from_cache"])
        self.assertIn("bed from the cache: " + warm["bed_cache_file"], warm_err)
        self.assertNotIn("layer poured", warm_err)
        self.assertTrue(os.path.exists(cold["bed_cache_file"]))
        for k in cold:
            if k in ("wall_s", "bed_from_cache", "scenario") or "per_s" in k or k.startswith("wall"):
                continue
            self.assertEqual(cold[k], warm[k], k)
        # A corrupt file is refused by name and the bed is poured again, giving the same run.
        with open(cold["bed_cache_file"], "r+b") as f:
            f.seek(64)
            f.write(b"garbage!")
        out = os.path.join(self.tmp, "again")
        with open(self.scenario(out)) as f:
            text = f.read().replace("output: {", f"output: {{bed_cache: {beds}, ")
        r = agri("dem", "run", self.path("again.yaml", text))
        self.assertIn(cold["bed_cache_file"] + " refused", r.stderr)
        self.assertEqual(json.loads(r.stdout)["flatness_mm"], cold["flatness_mm"])

    def test_bad_scenarios(self):
        bad = self.path("bad.yaml", "seed: 1\n")
        self.fails_with(["dem", "run", bad], "bad.yaml", "materials")
        worse = self.path("worse.yaml", "materials: /nonexistent/m.yaml\n")
        self.fails_with(["dem", "run", worse], "/nonexistent/m.yaml")
        num = self.path("num.yaml", f"materials: {SRC}/config/dem/materials_vrt.yaml\nbed: {{length: wide}}\n")
        self.fails_with(["dem", "run", num], "bed.length must be a number")
        typo = self.path("typo.yaml", f"materials: {SRC}/config/dem/materials_vrt.yaml\nbed: {{lenght: 0.2}}\n")
        self.fails_with(["dem", "run", typo], 'unknown key "bed.lenght"')
        # Bonds live in the materials file; a scenario that still has them is told where.
        bond = self.path("bond.yaml", f"materials: {SRC}/config/dem/materials_vrt.yaml\nbonds: {{gap: 0.001}}\n")
        self.fails_with(["dem", "run", bond], "bond.yaml", '"bonds" has moved to the materials file')
        with open(os.path.join(SRC, "config", "dem", "materials_vrt.yaml")) as f:
            mats = f.read()
        first = re.search(r"critical_normal: [0-9.e+]+", mats[mats.index("\nbonds:\n"):]).group(0)
        for bad, needle in (("critical_normal: -1.0e5", "bonds[0]: bond tilled-tilled: critical_normal must be > 0"),
                            ("critical_normal: .nan", "bonds[0].critical_normal must be a finite number, not .nan"),
                            ("critical_normal: strong", 'bonds[0].critical_normal must be a number, not "strong"'),
                            (first + ", glue: 1", 'bonds[0]: unknown key "glue"'),
                            (first + ", moment_contribution: 1.5",
                             "bonds[0]: bond tilled-tilled: moment_contribution must lie in [0, 1], not 1.5")):
            m = self.path("bad_materials.yaml", mats.replace(first, bad, 1))
            scen = self.path("badbond.yaml", f"materials: {m}\n")
            self.fails_with(["dem", "run", scen], "bad_materials.yaml", needle)
        seeds = self.path("seeds.yaml", f"materials: {SRC}/config/dem/materials_plant.yaml\nseeding: {{diameter: 0}}\n")
        self.fails_with(["dem", "run", seeds], "seeds.yaml", "seeding needs 0 < diameter")
        nospecies = self.path("nospecies.yaml", f"materials: {SRC}/config/dem/materials_vrt.yaml\nseeding: {{}}\n")
        self.fails_with(["dem", "run", nospecies], "nospecies.yaml", 'seeding needs a "seed" species', "materials_vrt.yaml")
        # A tool from the URDF must not also be typed in; a rotor the URDF lacks is named.
        out = os.path.join(self.tmp, "u")
        with open(self.scenario(out)) as f:
            base = f.read()
        typed = base.replace("tool: {radius: 0.05,", f"tool: {{urdf: {SRC}/urdf/vrt.urdf, radius: 0.05,")
        self.fails_with(["dem", "run", self.path("typed.yaml", typed)], "tool.radius is given by the URDF")
        tool = "tool: {urdf: %s/urdf/vrt.urdf, rotor: rotor_99, rpm: 281.5, speed: 1.09, depth: 0.02}" % SRC
        lines = [tool if ln.startswith("tool:") else ln for ln in base.splitlines()]
        self.fails_with(["dem", "run", self.path("r99.yaml", "\n".join(lines))], "rotor_99")

    def test_blow_up_keeps_the_last_good_checkpoint(self):
        # A speed limit below the blades' tip speed (about 1.5 m/s) stands in for a blow-up:
        # the run stops, names the particle, and keeps the periodic checkpoint before it.
        out = os.path.join(self.tmp, "blow")
        with open(self.scenario(out)) as f:
            text = f.read().replace("output: {", "timestep: {max_speed: 1.2}\noutput: {checkpoint_every_s: 0.004, ")
        r = subprocess.run([AGRI, "dem", "run", self.path("blow.yaml", text)], capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("blow-up at step", r.stderr)
        self.assertIn("limit 1.2", r.stderr)
        self.assertIn("last good checkpoint is " + os.path.join(out, "checkpoint.ckpt"), r.stderr)
        self.assertGreater(os.path.getsize(os.path.join(out, "checkpoint.ckpt")), 0)
        self.assertFalse(os.path.exists(os.path.join(out, "summary.json")))

    def test_active_region_window(self):
        out = os.path.join(self.tmp, "win")
        with open(self.scenario(out)) as f:
            text = f.read() + "active_region: {margin: 0.02, rest_speed: 0.01, update_every: 50}\n"
        j = json.loads(agri("dem", "run", self.path("win.yaml", text)).stdout)
        self.assertTrue(j["active_region"])
        self.assertLess(j["mean_active_fraction"], 1.0)
        self.assertGreater(j["mean_active_fraction"], 0.0)
        bad = text.replace("margin: 0.02", "margin: -1")
        self.fails_with(["dem", "run", self.path("badwin.yaml", bad)], "active_region needs margin > 0")

    def test_tool_from_the_urdf(self):
        # The VRT rotor from urdf/vrt.urdf (R = 0.10 m, two helical blades) in a tiny bin as wide
        # as its tip circle and 30 mm more: its blades meet the soil and the summary names
        # where they came from.
        out = os.path.join(self.tmp, "urdf")
        tool = ("tool: {urdf: %s/urdf/vrt.urdf, rotor: rotor_1, rpm: 281.5, speed: 1.09, depth: 0.02, "
                "start_x: -0.11, y: 0.115}" % SRC)
        with open(self.scenario(out)) as f:
            lines = [tool if ln.startswith("tool:") else ln for ln in f.read().splitlines()]
        lines = [ln.replace("distance: 0.2", "distance: 0.25").replace("width: 0.12", "width: 0.23")
                 .replace("strip_width: 0.12", "strip_width: 0.23") for ln in lines]
        j = json.loads(agri("dem", "run", self.path("urdf.yaml", "\n".join(lines))).stdout)
        self.assertIn("vrt.urdf rotor_1 (2 blades)", j["tool"])
        self.assertTrue(math.isfinite(j["mean_power_w"]))
        with open(os.path.join(out, "tool.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertTrue(any(abs(float(r["axis_torque_nm"])) > 0 for r in rows))


if __name__ == "__main__":
    unittest.main(verbosity=2)
