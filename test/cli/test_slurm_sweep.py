#!/usr/bin/python3
"""`agri doe sweep --backend slurm` against a real single-node Slurm cluster (slurm_cluster.py):
a tiny DEM sweep of 4 points gives the same table as the local backend, with the bed poured
once by the setup job; a point with a bad parameter is recorded as failed while the others
finish, and it is kept failed on a rerun unless --retry-failed; Ctrl-C cancels the array, and
the same command then resumes, keeping the points that were done; --status tells each
point's state and log."""
import csv
import glob
import os
import signal
import subprocess
import sys
import time
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from slurm_cluster import SlurmCluster  # noqa: E402
from test_agri_cli import AGRI, SRC, Base  # noqa: E402

DESIGN = "run,X1,X2\n1,0.9,240\n2,1.2,300\n3,1.5,180\n4,1.09,281.5\n"


class SlurmSweep(Base):
    @classmethod
    def setUpClass(cls):
        cls.cluster = SlurmCluster()
        cls.cluster.start()

    @classmethod
    def tearDownClass(cls):
        cls.cluster.stop()

    def agri(self, *args, ok=True, timeout=300):
        p = subprocess.run([AGRI, *args], capture_output=True, text=True, timeout=timeout, env=self.env())
        if ok and p.returncode != 0:
            raise AssertionError(f"agri {' '.join(args)} failed ({p.returncode}):\n{p.stdout}\n{p.stderr}\n"
                                 f"{self.cluster.logs()}")
        return p

    def env(self):
        e = dict(self.cluster.env)
        e.pop("AGRI_BED_CACHE", None)  # the sweep's own cache on its folder
        # The local backend's default cache is under XDG_CACHE_HOME: the test's own, so a bed
        # left in the user's cache by another build is never read.
        e["XDG_CACHE_HOME"] = os.path.join(self.tmp, "xdg_cache")
        e["OMP_NUM_THREADS"] = "1"
        return e

    def scenario(self):
        with open(os.path.join(SRC, "test", "data", "dem_tiny.yaml")) as f:
            dem = f.read().replace("../../config/dem/", os.path.join(SRC, "config", "dem") + "/")
        dem = dem.replace("vtk_frames: 2", "vtk_frames: 0")
        tiny = self.path("tiny.yaml", dem)
        return self.path("sweep.yaml", "type: dem\n"
                         f"dem_scenario: {tiny}\n"
                         "parameters: {speed_mps: 1.09, rotor_rpm: 281.5}\n"
                         "map: {X1: speed_mps, X2: rotor_rpm}\n"
                         "responses: {P: mean_power_w, S: flatness_mm}\n")

    def table(self, path):
        with open(path) as f:
            return list(csv.DictReader(f))

    def test_same_table_as_local_with_the_bed_poured_once(self):
        scen, design = self.scenario(), self.path("design.csv", DESIGN)
        local, slurm = self.path("local.csv"), self.path("slurm.csv")
        self.agri("doe", "sweep", design, "--scenario", scen, "--jobs", "2", "--out", local)
        p = self.agri("doe", "sweep", design, "--scenario", scen, "--backend", "slurm", "--max-parallel", "2",
                      "--poll", "0.2", "--out", slurm)
        self.assertIn("Slurm array", p.stderr)  # the progress line
        self.assertIn("4 ok, 0 failed", p.stderr)
        a, b = self.table(local), self.table(slurm)
        self.assertEqual([r["status"] for r in b], ["ok"] * 4)
        self.assertEqual(a, b)  # the same numbers, to the digit
        work = slurm + ".points"
        self.assertEqual(len(glob.glob(os.path.join(work, "bed_cache", "bed-*.ckpt"))), 1)
        for i in range(1, 5):
            with open(os.path.join(work, f"point_{i}", "log.txt")) as f:
                self.assertIn("bed from the cache", f.read())  # none poured its own
        st = self.agri("doe", "sweep", "--status", work).stdout
        self.assertIn("4 points: 4 done;", st)

    def test_a_failed_point_is_recorded_and_kept_until_retried(self):
        scen = self.scenario()
        design = self.path("design.csv", "run,X1,X2\n1,0.9,240\n2,-0.5,300\n3,1.5,180\n")
        out = self.path("r.csv")
        p = self.agri("doe", "sweep", design, "--scenario", scen, "--backend", "slurm", "--poll", "0.2", "--out", out)
        self.assertIn("2 ok, 1 failed", p.stderr)
        rows = self.table(out)
        self.assertEqual([r["status"] for r in rows], ["ok", "failed", "ok"])
        self.assertIn("FAILED", rows[1]["error"])
        self.assertIn("tool.speed must be > 0", rows[1]["error"])  # the point's own message, from its log
        st = self.agri("doe", "sweep", "--status", out + ".points").stdout
        self.assertIn("failed", st)
        self.assertIn("point_2/log.txt", st)
        again = self.agri("doe", "sweep", design, "--scenario", scen, "--backend", "slurm", "--poll", "0.2",
                          "--out", out)
        self.assertIn("3 kept from an earlier run, submitting 0", again.stderr)
        retry = self.agri("doe", "sweep", design, "--scenario", scen, "--backend", "slurm", "--poll", "0.2",
                          "--retry-failed", "--out", out)
        self.assertIn("submitting 1 to Slurm", retry.stderr)

    def test_ctrl_c_cancels_and_the_same_command_resumes(self):
        scen, design = self.scenario(), self.path("design.csv", DESIGN)
        out = self.path("c.csv")
        args = [AGRI, "doe", "sweep", design, "--scenario", scen, "--backend", "slurm", "--max-parallel", "1",
                "--poll", "0.2", "--out", out]
        p = subprocess.Popen(args, stderr=subprocess.PIPE, text=True, env=self.env())
        work = out + ".points"
        end = time.time() + 120
        while time.time() < end and not os.path.exists(os.path.join(work, "point_1", "result.json")):
            time.sleep(0.2)
        self.assertTrue(os.path.exists(os.path.join(work, "point_1", "result.json")), self.cluster.logs())
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=60)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("interrupted: cancelled Slurm jobs", err)
        end = time.time() + 20
        while self.cluster.running() and time.time() < end:
            time.sleep(0.2)
        self.assertEqual(self.cluster.running(), [])  # scancel took the array off the cluster
        done = sum(os.path.exists(os.path.join(work, f"point_{i}", "result.json")) for i in range(1, 5))
        again = self.agri("doe", "sweep", design, "--scenario", scen, "--backend", "slurm", "--poll", "0.2",
                          "--out", out)
        self.assertIn(f"{done} kept from an earlier run, submitting {4 - done} to Slurm", again.stderr)
        self.assertIn("4 ok, 0 failed", again.stderr)

    def test_bad_options_and_no_sbatch(self):
        scen, design = self.scenario(), self.path("design.csv", DESIGN)
        self.fails_with(["doe", "sweep", "--status", self.path("nowhere")], "no such sweep folder")
        self.fails_with(["doe", "sweep", design], "--scenario")
        env = dict(self.env(), PATH="/nonexistent")
        p = subprocess.run([AGRI, "doe", "sweep", design, "--scenario", scen, "--backend", "slurm", "--out",
                            self.path("x.csv")], capture_output=True, text=True, env=env)
        self.assertEqual(p.returncode, 2)
        self.assertIn("sbatch not found on PATH", p.stderr)


if __name__ == "__main__":
    unittest.main()
