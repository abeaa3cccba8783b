#!/usr/bin/python3
"""Checks a sim_vrt_soil_bin.launch run on the tiny bin against the engine's own counts.

  check_dem_soil_bag.py run BAG OUT_DIR SPEED RPM   the recorded topics and the report
  check_dem_soil_bag.py restart FULL_DIR CUT_DIR    a pass stopped and resumed from its checkpoint
  check_dem_soil_bag.py replay FULL_DIR REPORT_DIR  replay_field_trial.launch on the run's bag
  check_dem_soil_bag.py repeat FULL_BAG LATE_BAG SETTLE
                                                    a run whose tractor stood SETTLE s first
                                                    gives the same pass, bit for bit

Every soil/* topic must have arrived with finite values; seedbed/quality (seedbed_quality_node
on soil/profile and soil/straw) must give the report's flatness and straw cleaning rate, and
the flatness is recomputed here from the published profile lines (GB/T 5668: each line's
highest point as reference, sample standard deviation of all depths)."""
import csv
import json
import math
import os
import sys

import rosbag
import yaml
import sensor_msgs.point_cloud2 as pc2

TOPICS = ["/soil/surface", "/soil/heightmap", "/soil/profile", "/soil/straw", "/soil/tool_wrench",
          "/soil/tool_power", "/soil/clods", "/seedbed/quality"]


def fail(msg):
    sys.exit("check_dem_soil_bag: " + msg)


def finite(x, what):
    if isinstance(x, (list, tuple)):
        for v in x:
            finite(v, what)
    elif isinstance(x, float) and not math.isfinite(x):
        fail(f"{what} holds a non-finite value")


def all_fields(m, what):
    for slot in getattr(m, "__slots__", []):
        v = getattr(m, slot)
        if hasattr(v, "__slots__"):
            all_fields(v, what + "." + slot)
        elif slot != "data":
            finite(v, what + "." + slot)


def summary(d):
    with open(os.path.join(d, "summary.json")) as f:
        return json.load(f)


def boxes(d):
    with open(os.path.join(d, "straw_boxes.csv")) as f:
        return [(float(r["straw_before"]), float(r["straw_after"])) for r in csv.DictReader(f)]


def flatness(lines):
    h = [max(line) - z for line in lines for z in line]
    m = sum(h) / len(h)
    return 1000.0 * math.sqrt(sum((x - m) ** 2 for x in h) / (len(h) - 1))


def check_run(bag, out, speed, rpm):
    s = summary(out)
    got = {t: [] for t in TOPICS}
    with rosbag.Bag(bag) as b:
        for topic, m, _ in b.read_messages(topics=TOPICS):
            got[topic].append(m)
            all_fields(m, topic)
    for t in TOPICS:
        if not got[t]:
            fail(f"no message on {t}")
    for c in got["/soil/surface"]:
        for p in pc2.read_points(c, field_names=("x", "y", "z")):
            finite(list(p), "/soil/surface")
    if got["/soil/surface"][-1].header.frame_id != "soil_bin":
        fail("soil/surface is not in the soil_bin frame")
    # The final surface: the Heightmap's valid cells are the report's non-empty cells.
    hm = got["/soil/heightmap"][-1]
    with open(os.path.join(out, "heightmap_after.csv")) as f:
        cells = [r for r in csv.DictReader(ln for ln in f if not ln.startswith("#"))]
    if sum(hm.valid) != sum(1 for r in cells if r["z_m"] != "") or len(hm.height) != hm.nx * hm.ny:
        fail("soil/heightmap differs from heightmap_after.csv")
    for r, v, z in zip(cells, hm.valid, hm.height):
        if v and abs(float(r["z_m"]) - z) > 1e-6:
            fail("a soil/heightmap cell differs from heightmap_after.csv")
    # Profiles: one per measuring line; their flatness is the report's.
    lines = [[p[0] for p in pc2.read_points(c, field_names=("z",))] for c in got["/soil/profile"]]
    if len(lines) != s["flatness_lines"]:
        fail(f"{len(lines)} profiles published, the report has {s['flatness_lines']} lines")
    if abs(flatness(lines) - s["flatness_mm"]) > 1e-3:
        fail(f"flatness from the profiles {flatness(lines)} mm, report {s['flatness_mm']} mm")
    q = got["/seedbed/quality"][-1]
    if q.profile_lines != s["flatness_lines"] or abs(q.flatness_mm - s["flatness_mm"]) > 1e-3:
        fail(f"seedbed/quality flatness {q.flatness_mm} mm over {q.profile_lines} lines, report "
             f"{s['flatness_mm']} mm over {s['flatness_lines']}")
    # Straw: the last counts are the report's boxes; eq (7) recomputed from them.
    st = got["/soil/straw"][-1]
    bx = boxes(out)
    if list(st.before) != [b for b, _ in bx] or list(st.after) != [a for _, a in bx]:
        fail(f"soil/straw {st.before} / {st.after} differs from straw_boxes.csv {bx}")
    # VRT eq (7) per box, averaged over the boxes that held straw (Wei et al. 2024).
    rates = [1.0 - a / b for b, a in zip(st.before, st.after) if b > 0]
    eta = 100.0 * sum(rates) / len(rates)
    if abs(eta - s["straw_cleaning_rate_percent"]) > 1e-9 or abs(q.straw_cleaning_rate_percent - eta) > 1e-9:
        fail(f"straw cleaning: eq 7 gives {eta}, report {s['straw_cleaning_rate_percent']}, "
             f"seedbed/quality {q.straw_cleaning_rate_percent}")
    if not 0.0 < eta <= 100.0:
        fail(f"straw cleaning rate {eta} %: the rotor did not work the strip")
    clods = got["/soil/clods"][-1]
    if len(clods.diameter_m) != s["clods"]:
        fail(f"soil/clods has {len(clods.diameter_m)} clods, the report {s['clods']}")
    # The tool: driven at the launch's speeds (through tf), loaded while in the soil.
    if abs(s["forward_speed_mps"] - speed) > 0.01 * speed or abs(s["rotor_rpm"] - rpm) > 0.01 * rpm:
        fail(f"tool at {s['forward_speed_mps']} m/s, {s['rotor_rpm']} r/min; launched at {speed}, {rpm}")
    power = [m.power_w for m in got["/soil/tool_power"]]
    if max(power) <= 0.0:
        fail("the rotor never delivered power to the soil")
    # Each message is the mean over its steps: weighted by their duration, the messages give
    # the report's mean over every step of the pass.
    span = [m.duration_s for m in got["/soil/tool_power"]]
    if min(span) <= 0.0:
        fail(f"a soil/tool_power message covers {min(span)} s")
    mean = sum(p * d for p, d in zip(power, span)) / sum(span)
    if abs(mean - s["mean_power_w"]) > 1e-6 * max(1.0, abs(s["mean_power_w"])):
        fail(f"duration-weighted mean of soil/tool_power {mean} W, report {s['mean_power_w']} W")
    if abs(sum(span) - s["pass_steps"] * s["dt"]) > 1e-9:
        fail(f"soil/tool_power covers {sum(span)} s, the pass {s['pass_steps']} steps of {s['dt']} s")
    print(f"run ok: {len(lines)} profiles, flatness {s['flatness_mm']:.3f} mm, straw cleaning {eta:.2f} %, "
          f"{s['n_particles']} particles")


def check_restart(full, cut):
    a, b = summary(full), summary(cut)
    if not b.get("resumed_from") or "node.ckpt" not in b["resumed_from"]:
        fail(f"the resumed run does not say it resumed: {b.get('resumed_from')}")
    with open(os.path.join(cut, "node_state.json")) as f:
        state = json.load(f)
    if state["why"] not in ("stop_after", "periodic"):
        fail(f"last checkpoint written for {state['why']}")
    # The same settled bed and straw before the pass, and the pass carried on to its end.
    if [x for x, _ in boxes(full)] != [x for x, _ in boxes(cut)]:
        fail("the resumed run's straw before the pass differs")
    # The resumed pass takes the uninterrupted one's steps: the checkpoint holds the engine's
    # state, the pass clock of the next tick and the rotor's last two samples, so the figures
    # come out the same to the last bit (a stop-and-resume that only came close would be a
    # different pass: the DEM is chaotic).
    for k in ("pass_s", "straw_cleaning_rate_percent", "flatness_mm", "mean_power_w", "mean_axis_torque_nm", "mean_force_n",
              "n_particles", "clods", "strip_soil_kept_percent", "strip_surface_level_after_m"):
        if b.get(k) is None or b[k] != a[k]:
            fail(f"resumed run: {k} = {b.get(k)}, uninterrupted {a.get(k)}")
    if boxes(full) != boxes(cut):
        fail(f"resumed run's straw boxes {boxes(cut)} differ from the uninterrupted {boxes(full)}")
    if not 0.0 < b["straw_cleaning_rate_percent"] <= 100.0:
        fail(f"resumed run: straw cleaning {b['straw_cleaning_rate_percent']} %")
    print(f"restart ok: resumed from {b['resumed_from']}; cleaning {b['straw_cleaning_rate_percent']:.2f} %, "
          f"flatness {b['flatness_mm']:.4f} mm, power {b['mean_power_w']:.4f} W, as uninterrupted")


def check_replay(full, report):
    s = summary(full)
    with open(os.path.join(report, "report.json")) as f:
        text = f.read()
    if "nan" in text.lower().replace("nan_", ""):
        fail("the replay report holds NaN")
    rep = json.loads(text)["seedbed"]
    if abs(rep["straw_cleaning_rate_percent"] - s["straw_cleaning_rate_percent"]) > 1e-6:
        fail(f"replayed straw cleaning {rep['straw_cleaning_rate_percent']}, run {s['straw_cleaning_rate_percent']}")
    if not math.isfinite(rep["flatness_mm"]) or rep["flatness_mm"] <= 0.0:
        fail(f"replayed flatness {rep['flatness_mm']}")
    # The replay's seedbed_quality_node keeps its default 10 lines: all of a tiny bin's.
    if s["flatness_lines"] <= 10 and abs(rep["flatness_mm"] - s["flatness_mm"]) > 1e-3:
        fail(f"replayed flatness {rep['flatness_mm']} mm, run {s['flatness_mm']} mm")
    print(f"replay ok: straw cleaning {rep['straw_cleaning_rate_percent']:.2f} %, flatness {rep['flatness_mm']:.3f} mm")


def tool_series(bag):
    with rosbag.Bag(bag) as b:
        power = [(m.header.stamp.to_sec(), m.power_w, m.axis_torque_nm)
                 for _, m, _ in b.read_messages(topics=["/soil/tool_power"])]
        wrench = [(m.wrench.force.x, m.wrench.force.y, m.wrench.force.z, m.wrench.torque.z)
                  for _, m, _ in b.read_messages(topics=["/soil/tool_wrench"])]
    return power, wrench


def check_repeat(full_bag, late_bag, settle):
    # The pass starts when the rotor travels, with the blades at their start phase, and the
    # poses are snapped and timed from the pass's first tick: the tractor standing first
    # (the clock, the blade joint angle and the stamps all later) changes nothing.
    (pa, wa), (pb, wb) = tool_series(full_bag), tool_series(late_bag)
    if len(pb) < 3 or len(pb) > len(pa) or len(wb) != len(pb):
        fail(f"the late run has {len(pb)} tool_power and {len(wb)} tool_wrench messages, the full run {len(pa)}")
    if not any(abs(b[1]) > 0.0 for b in pb):
        fail("the late run's rotor met no soil before its stop: nothing to compare")
    # The late tractor stood `settle` s of clock from the node's start_time on, so its pass
    # cannot have begun earlier (each run's driver also comes up after its own lag).
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "config",
                           "dem_soil_node.yaml")) as f:
        start = float(yaml.safe_load(f)["start_time"])
    if pb[0][0] < start + settle - 1e-6:
        fail(f"the late run's pass began at t = {pb[0][0]} s, but its tractor stood {settle} s from {start} s")
    shift = pb[0][0] - pa[0][0]
    for k, (a, b) in enumerate(zip(pa, pb)):
        if abs((b[0] - a[0]) - shift) > 1e-6:
            fail(f"tool_power {k}: stamp {b[0]} s in the late run, {a[0]} + {shift} s expected")
        if a[1:] != b[1:]:
            fail(f"tool_power {k} (t = {a[0] - pa[0][0]:.3f} s into the pass): power, torque {b[1:]} "
                 f"in the late run, {a[1:]} in the full run")
        if wa[k] != wb[k]:
            fail(f"tool_wrench {k}: {wb[k]} in the late run, {wa[k]} in the full run")
    print(f"repeat ok: {len(pb)} tool samples identical with the tractor setting off {shift:.2f} s later")


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    mode = sys.argv[1]
    if mode == "run" and len(sys.argv) == 6:
        check_run(sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5]))
    elif mode == "restart":
        check_restart(sys.argv[2], sys.argv[3])
    elif mode == "replay":
        check_replay(sys.argv[2], sys.argv[3])
    elif mode == "repeat" and len(sys.argv) == 5:
        check_repeat(sys.argv[2], sys.argv[3], float(sys.argv[4]))
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
