#!/usr/bin/python3
"""bench/replay_soak: a one-hour trial offline and live at rate 20 (see bench/replay_soak)."""
import argparse
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

SRC = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
AGRI = os.path.join(SRC, "_build", "devel", "lib", "agri_machine_stack", "agri")
sys.path.insert(0, os.path.join(SRC, "scripts"))
from report_compare import differences, figures  # noqa: E402

NODES = ("seeding_monitor_node", "seedbed_quality_node", "field_trial_report_node")


def rss_mb():
    """Resident memory (MB) of each monitor node now running."""
    found = {}
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            cmd = open(f"/proc/{pid}/cmdline", "rb").read().split(b"\0")[0].decode()
            name = os.path.basename(cmd)
            if name in NODES:
                for line in open(f"/proc/{pid}/status"):
                    if line.startswith("VmRSS:"):
                        found[name] = int(line.split()[1]) / 1024
        except OSError:
            continue
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--duration", type=float, default=3600.0, help="s driven")
    ap.add_argument("--rate", type=float, default=20.0, help="live replay rate")
    ap.add_argument("--keep", default="", help="keep the bag and reports in this folder")
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="replay_soak_")
    os.makedirs(work, exist_ok=True)
    bag = os.path.join(work, "trial.bag")
    try:
        print(f"[soak] making a {a.duration:.0f} s trial bag", flush=True)
        subprocess.run([AGRI, "bag", "sample", "--duration", str(a.duration), "--out", bag], check=True,
                       stdout=subprocess.DEVNULL)
        t0 = time.perf_counter()
        subprocess.run([AGRI, "bag", "report", bag, "--out", os.path.join(work, "offline")], check=True,
                       stderr=subprocess.DEVNULL)
        print(f"[soak] agri bag report: {time.perf_counter() - t0:.1f} s", flush=True)

        s = socket.socket()
        s.bind(("", 0))
        port = s.getsockname()[1]
        s.close()
        env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{port}", ROS_HOSTNAME="localhost",
                   ROS_HOME=os.path.join(work, "ros_home"))
        live_dir = os.path.join(work, "live")
        expected = (a.duration + 6.0) / a.rate
        log = open(os.path.join(work, "live.log"), "w")
        p = subprocess.Popen(["roslaunch", "-p", str(port), "agri_machine_stack", "replay_field_trial.launch",
                              f"bag:={bag}", f"report_dir:={live_dir}", f"rate:={a.rate:g}"],
                             stdout=log, stderr=subprocess.STDOUT, env=env, start_new_session=True)
        print(f"[soak] live replay at rate {a.rate:g}: about {expected:.0f} s", flush=True)
        samples = []  # (s since start, {node: MB})
        start = time.time()
        while p.poll() is None:
            now = time.time() - start
            if now > expected + 240:
                os.killpg(p.pid, signal.SIGINT)
                p.wait(30)
                sys.exit(f"[soak] the live replay ran past {expected + 240:.0f} s: see {work}/live.log")
            m = rss_mb()
            if m:
                samples.append((now, m))
            time.sleep(5)
        if p.returncode != 0 or not os.path.exists(os.path.join(live_dir, "report.json")):
            sys.exit(f"[soak] the live replay failed ({p.returncode}): see {work}/live.log")
        wall = time.time() - start
        off = json.load(open(os.path.join(work, "offline", "report.json")))
        live = json.load(open(os.path.join(live_dir, "report.json")))
        lost = {t: m.get("lost", 0) for t, m in live["messages"].items()}
        diffs = differences(off, live)
        n = len(figures(off))
        print(f"\n| run | wall (s) | messages | lost | figures equal to the offline report |")
        print("| --- | ---: | ---: | ---: | --- |")
        inbag = sum(m["in_bag"] for m in live["messages"].values())
        print(f"| live, rate {a.rate:g} | {wall:.0f} | {inbag} | {sum(lost.values())} | "
              f"{n - len(diffs)} of {n} |")
        print("\n| node | RSS at 25 % (MB) | at 50 % | at the end | growth 25 % to end |")
        print("| --- | ---: | ---: | ---: | ---: |")
        flat = True
        for node in NODES:
            series = [(t, m[node]) for t, m in samples if node in m]
            if len(series) < 4:
                continue
            at = lambda f: min(series, key=lambda s: abs(s[0] - f * series[-1][0]))[1]
            growth = series[-1][1] - at(0.25)
            flat = flat and growth < 50.0
            print(f"| {node} | {at(0.25):.0f} | {at(0.5):.0f} | {series[-1][1]:.0f} | {growth:+.0f} |")
        ok = True
        if diffs and not any(lost.values()):
            print("\n[soak] FAILED: the live report differs and counts no loss:\n  " + "\n  ".join(diffs[:10]))
            ok = False
        elif diffs:
            print(f"\n[soak] the live report lost {sum(lost.values())} messages and says so; "
                  f"{len(diffs)} figures differ")
        else:
            print("\n[soak] the live report equals the offline one")
        if not flat:
            print("[soak] FAILED: a monitor's memory grew by 50 MB or more from 25 % to the end")
            ok = False
        sys.exit(0 if ok else 1)
    finally:
        if not a.keep:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
