#!/usr/bin/python3
"""`agri dem run` stopped by SIGTERM or SIGINT and resumed, from the interrupt and from the
periodic checkpoint before it: the same summary, tool.csv, tool_parts.csv, frames and final
state as the uninterrupted pass, byte for byte; a resume that cannot go on is refused."""
import json
import os
import queue
import re
import shutil
import subprocess
import sys
import threading
import time
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_agri_cli import AGRI, TIMEOUT_SCALE, Base, agri  # noqa: E402


class Resume(Base):
    # The files of a pass that a resume must give exactly as the uninterrupted pass does.
    PASS_FILES = ("tool.csv", "tool_parts.csv", "frame_0.vtk", "frame_1.vtk", "frame_final.vtk",
                  "final.ckpt", "heightmap_after.csv", "straw_after.csv", "clods.csv")
    # Summary keys that may differ: the wall clock, the file names, what says it resumed, and
    # whether this run poured the bed or found it in the cache.
    RUN_KEYS = ("wall_s", "pass_particle_steps_per_s", "resumed_from", "scenario", "bed_from_cache")

    def assert_same_pass(self, full, cut):
        for name in self.PASS_FILES:
            with open(os.path.join(full, name), "rb") as a, open(os.path.join(cut, name), "rb") as b:
                self.assertTrue(a.read() == b.read(), f"{name} differs after the resume")
        with open(os.path.join(full, "summary.json")) as a, open(os.path.join(cut, "summary.json")) as b:
            ja, jb = json.load(a), json.load(b)
        self.assertIsNone(ja["resumed_from"])
        self.assertIn(".ckpt", jb["resumed_from"])
        for k in self.RUN_KEYS:
            ja.pop(k), jb.pop(k)
        self.assertEqual(ja, jb)
        # The pass was cut in the middle: the sums before the cut count in the means.
        self.assertGreater(ja["pass_steps"], 1000)
        self.assertEqual(ja["vtk_frames_written"], 2)

    def interrupt(self, scen, out, sig):
        """Starts a pass and sends `sig` once its first periodic checkpoint is written and the
        progress shows the pass past it (so tool.csv has rows after the checkpoint)."""
        p = subprocess.Popen([AGRI, "dem", "run", scen], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                             text=True)
        progress = queue.Queue()
        err = []

        def read():
            for line in p.stderr:
                err.append(line)
                m = re.match(r"\[dem\] t = ([0-9.]+) s \(pass\)", line)
                if m:
                    progress.put(float(m.group(1)))

        reader = threading.Thread(target=read, daemon=True)
        reader.start()
        state = os.path.join(out, "checkpoint.pass.json")
        deadline = time.monotonic() + 90 * TIMEOUT_SCALE
        tool_bytes = None
        while tool_bytes is None and p.poll() is None and time.monotonic() < deadline:
            try:  # the file is written whole (renamed into place)
                with open(state) as f:
                    tool_bytes = json.load(f)["tool_csv_bytes"]
            except (FileNotFoundError, ValueError):
                time.sleep(0.05)
        self.assertIsNotNone(tool_bytes, "no periodic checkpoint in time")
        # The last tool.csv row the checkpoint holds gives its pass time. Rows come every 2 ms
        # and the progress lines round to 1 ms: a progress line more than 4 ms later means a
        # row after the checkpoint (the periodic-checkpoint resume below needs one).
        with open(os.path.join(out, "tool.csv")) as f:
            last = f.read(tool_bytes).splitlines()[-1].split(",")[0]
        last_row_t = 0.0 if last == "t_s" else float(last)
        t = -1.0
        while t <= last_row_t + 0.004:
            t = progress.get(timeout=60 * TIMEOUT_SCALE)
        p.send_signal(sig)
        p.wait(timeout=60 * TIMEOUT_SCALE)
        reader.join(timeout=60 * TIMEOUT_SCALE)
        err = "".join(err)
        self.assertEqual(p.returncode, 130, err)
        ckpt = os.path.join(out, "interrupted.ckpt")
        self.assertIn(f"checkpoint {ckpt}", err)
        with open(os.path.join(out, "interrupted.pass.json")) as f:
            self.assertEqual(json.load(f)["phase"], "pass")
        return ckpt

    def test_interrupt_and_resume_equals_an_uninterrupted_run(self):
        import signal
        full = os.path.join(self.tmp, "full")
        agri("dem", "run", self.scenario(full))
        for sig in (signal.SIGTERM, signal.SIGINT):
            cut = os.path.join(self.tmp, f"cut{int(sig)}")
            scen = self.scenario(cut)
            ckpt = self.interrupt(scen, cut, sig)
            kept = cut + "_as_interrupted"
            shutil.copytree(cut, kept)
            agri("dem", "run", scen, "--resume", ckpt)
            self.assert_same_pass(full, cut)
            if sig != signal.SIGTERM:
                continue
            # From the periodic checkpoint before the cut (a run killed outright): the rows
            # tool.csv got after it are cut off and written again.
            shutil.rmtree(cut)
            shutil.copytree(kept, cut)
            with open(os.path.join(cut, "checkpoint.pass.json")) as f:
                self.assertLess(json.load(f)["tool_csv_bytes"], os.path.getsize(os.path.join(cut, "tool.csv")))
            agri("dem", "run", scen, "--resume", os.path.join(cut, "checkpoint.ckpt"))
            self.assert_same_pass(full, cut)
            # Without its pass state a checkpoint is refused, naming the file, before the bed.
            os.remove(os.path.join(cut, "checkpoint.pass.json"))
            r = agri("dem", "run", scen, "--resume", os.path.join(cut, "checkpoint.ckpt"), ok=False)
            self.assertEqual(r.returncode, 2)
            self.assertIn(os.path.join(cut, "checkpoint.pass.json") + ": missing", r.stderr)
            self.assertNotIn("bed from the cache", r.stderr)
            # Into another run's output (its tool.csv shorter than the state says): refused.
            other = os.path.join(self.tmp, "other")
            os.makedirs(other)
            shutil.copy(os.path.join(kept, "interrupted.ckpt"), other)
            shutil.copy(os.path.join(kept, "interrupted.pass.json"), other)
            with open(os.path.join(other, "tool.csv"), "w") as f:
                f.write("t_s\n")
            shutil.copy(os.path.join(kept, "tool_parts.csv"), other)
            r = agri("dem", "run", self.scenario(other), "--resume", os.path.join(other, "interrupted.ckpt"),
                     ok=False)
            self.assertEqual(r.returncode, 2)
            self.assertIn(os.path.join(other, "tool.csv") + ": 4 bytes", r.stderr)



if __name__ == "__main__":
    unittest.main(verbosity=2)
