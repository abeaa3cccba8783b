#!/usr/bin/python3
"""Checks a sim_plant_soil_bin.launch run on a tiny bin: the planter's row seeded the cleared
band on the same run.

  check_dem_seeding.py BAG OUT_DIR [REPORT_JSON]

The seeds in the bin must be exactly the row's seed_drops whose landing point (odom, moved
into the bin by the recorded odom -> soil_bin transform) lies in the bin, at those points;
they must have come to rest inside the bin; the spacing indices of summary.json "seeding"
are recomputed here from seeds.csv (GB/T 6973: multiple x <= 0.5 Xr, qualified
0.5 Xr < x <= 1.5 Xr, miss x > 1.5 Xr); soil/seeds must carry the rest positions; and the
seeding monitor must have reported on the same run with finite figures. With REPORT_JSON
(scripts/scenario_report.py plant on OUT_DIR), the report must carry the monitor's last
figures, the seeding section and eq (14) worked by hand from the node's mean torque and force."""
import csv
import json
import math
import os
import sys

import rosbag

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_dem_soil_bag import all_fields, fail  # noqa: E402


def quat_matrix(q):
    x, y, z, w = q.x, q.y, q.z, q.w
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]


def indices(xs, xr):
    xs = sorted(xs)
    sp = [b - a for a, b in zip(xs, xs[1:])]
    if not sp:
        return None
    n = len(sp)
    return {"count": n,
            "multiple_index": 100.0 * sum(1 for x in sp if x <= 0.5 * xr) / n,
            "qualified_index": 100.0 * sum(1 for x in sp if 0.5 * xr < x <= 1.5 * xr) / n,
            "miss_index": 100.0 * sum(1 for x in sp if x > 1.5 * xr) / n}


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    bag_path, out = sys.argv[1], sys.argv[2]
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    if "seeding" not in s:
        fail("summary.json has no seeding section")
    sd = s["seeding"]
    row, xr, n = sd["row"], sd["nominal_spacing_m"], sd["seeds_in_bin"]
    with open(os.path.join(out, "seeds.csv")) as f:
        seeds = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    if len(seeds) != n or n < 3:
        fail(f"seeds.csv has {len(seeds)} seeds, summary {n} (a tiny bin at Xr {xr} m should hold at least 3)")

    drops, seeds_msgs, monitor, bin_tf = [], [], [], None
    with rosbag.Bag(bag_path) as bag:
        for topic, m, _ in bag.read_messages(topics=["/seed_drops", "/soil/seeds", "/seeding/uniformity", "/tf_static"]):
            if topic == "/tf_static":
                for t in m.transforms:
                    if t.child_frame_id == "soil_bin":
                        bin_tf = t.transform
            elif topic == "/seed_drops" and m.row == row and m.position_valid:
                drops.append(m)
            elif topic == "/soil/seeds":
                seeds_msgs.append(m)
            elif topic == "/seeding/uniformity":
                monitor.append(m)
    if bin_tf is None:
        fail("no odom -> soil_bin transform in the bag")
    R, t = quat_matrix(bin_tf.rotation), bin_tf.translation
    length, width = s["bin_m"][0], s["bin_m"][1]
    r = 0.5 * 0.0065
    inside = []
    for d in drops:
        p = [d.position.x - t.x, d.position.y - t.y, d.position.z - t.z]
        q = [sum(R[k][i] * p[k] for k in range(3)) for i in range(3)]  # R^T (p - t)
        if r <= q[0] <= length - r and r <= q[1] <= width - r:
            inside.append(q)
    if len(inside) != n:
        fail(f"{len(inside)} of row {row}'s drops land in the bin, but {n} seeds are in it")
    for q, sdd in zip(inside, seeds):
        if abs(q[0] - sdd["landing_x_m"]) > 1e-6 or abs(q[1] - sdd["landing_y_m"]) > 1e-6:
            fail(f"seed at ({sdd['landing_x_m']}, {sdd['landing_y_m']}) was dropped at ({q[0]}, {q[1]})")
    for sdd in seeds:
        inside_bin = r <= sdd["rest_x_m"] <= length - r and r <= sdd["rest_y_m"] <= width - r and sdd["rest_z_m"] > 0
        if inside_bin != (sdd["in_bin"] == 1):
            fail(f"seeds.csv in_bin does not say where the seed rests: {sdd}")
        if sdd["speed_mps"] > 0.05:
            fail(f"a seed is still moving at {sdd['speed_mps']} m/s when measured")
    if sd["seeds_left_bin"] != sum(1 for x in seeds if x["in_bin"] == 0):
        fail("seeds_left_bin is not the count of seeds.csv's in_bin = 0")
    for key, col in (("rest", "rest_x_m"), ("landing", "landing_x_m")):
        want = indices([x[col] for x in seeds if key == "landing" or x["in_bin"] == 1], xr)
        for k, v in want.items():
            if abs(sd[key][k] - v) > 1e-9:
                fail(f"seeding.{key}.{k} = {sd[key][k]}, recomputed {v}")
    if sd["seeds_on_straw"] != sum(1 for x in seeds if x["on_straw"] == 1):
        fail("seeds_on_straw is not the count of seeds.csv's on_straw")
    if len(seeds_msgs) != n:
        fail(f"soil/seeds carried {len(seeds_msgs)} seeds, the bin holds {n}")
    for m, sdd in zip(seeds_msgs, seeds):
        if m.header.frame_id != "soil_bin" or abs(m.position.x - sdd["rest_x_m"]) > 1e-6:
            fail("soil/seeds does not carry the rest positions in soil_bin")
    if not monitor:
        fail("the seeding monitor published nothing on the run")
    last = monitor[-1]
    all_fields(last, "seeding/uniformity")
    rows = [x for x in last.rows if x.row == row]
    if not rows or rows[0].seeds < n or rows[0].cumulative.count < 1:
        fail(f"the seeding monitor has no spacings of row {row}")
    if not 0.0 <= rows[0].cumulative.qualified_index <= 100.0 or not math.isfinite(last.ground_speed):
        fail("the seeding monitor's figures are out of range")
    if len(sys.argv) == 4:
        with open(sys.argv[3]) as f:
            fig = json.load(f)["figures"]
        for k in ("qualified_index", "multiple_index", "miss_index", "cv_qualified_percent", "count"):
            if abs(fig["monitor_row"][k] - getattr(rows[0].cumulative, k)) > 1e-9:
                fail(f"report monitor_row.{k} is not the monitor's last figure")
            if abs(fig["monitor_all_rows"][k] - getattr(last.cumulative, k)) > 1e-9:
                fail(f"report monitor_all_rows.{k} is not the monitor's last figure")
        if fig["seeding"] != sd:
            fail("the report's seeding section is not summary.json's")
        # eq (14): M n / 9550 + F v / 3600, M and F the driving torque and draught (the soil's, reversed).
        m, fx = -s["mean_axis_torque_nm"], -s["mean_force_n"][0]
        want = m * s["rotor_rpm"] / 9550.0 + fx * s["forward_speed_mps"] * 3.6 / 3600.0
        if abs(fig["equivalent_power_kw"] - want) > 1e-9:
            fail(f"report equivalent_power_kw {fig['equivalent_power_kw']}, by hand {want}")
    print(f"check_dem_seeding: {n} seeds in the bin = the drops landing there; indices, soil/seeds and the monitor agree")


if __name__ == "__main__":
    main()
