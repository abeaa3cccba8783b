"""A machine scenario's report from an `agri dem run` output folder: the figures the study
reports, beside the study's values, with the bin, particle count, simulated and wall time and
the departures listed in the scenario file's header.

Usage: scenario_report.py MACHINE DEM_DIR [OUT_DIR]     MACHINE: plant | vrt
Writes OUT_DIR/report.json and OUT_DIR/report.md (OUT_DIR defaults to DEM_DIR).
"""
import csv
import json
import math
import os
import sys

# Spec 3 (PLANT optimum: 3 starts, 90 deg plates, 9.9 km/h, 625 r/min) and spec 6 (VRT eq 11).
STUDY = {
    "plant": {"straw_cleaning_rate_percent": 91.03, "equivalent_power_kw": 9.79},
    "vrt": {"straw_cleaning_rate_percent": 81.95, "flatness_mm": 8.67},
}


def fail(msg):
    sys.exit("scenario_report: " + msg)


def departures(scenario):
    """The header's comment lines from the one starting 'Departures' to the first key."""
    out, on = [], False
    with open(scenario) as f:
        for line in f:
            if not line.startswith("#"):
                break
            text = line[1:].strip()
            on = on or text.startswith("Departures")
            if on:
                out.append(text)
    return " ".join(out)


def equivalent_power_kw(dem_dir, rpm, speed_mps):
    """PLANT eq (14) for one rotor: M n / 9550 + F v / 3600 (M in N m, n in r/min, F in N,
    v in km/h), M and F the mean driving torque and draught over the pass (the soil's torque
    and force on the rotor, reversed)."""
    with open(os.path.join(dem_dir, "tool.csv")) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        fail(f"{dem_dir}/tool.csv has no samples")
    m = -sum(float(r["axis_torque_nm"]) for r in rows) / len(rows)
    fx = -sum(float(r["force_x_n"]) for r in rows) / len(rows)
    return m * rpm / 9550.0 + fx * speed_mps * 3.6 / 3600.0, m, fx


def main():
    if len(sys.argv) not in (3, 4) or sys.argv[1] not in STUDY:
        raise SystemExit(__doc__)
    machine, dem = sys.argv[1], sys.argv[2]
    out = sys.argv[3] if len(sys.argv) == 4 else dem
    path = os.path.join(dem, "summary.json")
    if not os.path.exists(path):
        fail(f"{path} is missing (did agri dem run finish?)")
    with open(path) as f:
        s = json.load(f)
    if not os.path.exists(s["scenario"]):
        fail(f"the scenario {s['scenario']} named in {path} is missing")
    fig = {"straw_cleaning_rate_percent": s["straw_cleaning_rate_percent"]}
    if machine == "plant":
        y3, m, fx = equivalent_power_kw(dem, s["rotor_rpm"], s["forward_speed_mps"])
        fig.update({"equivalent_power_kw": y3, "mean_drive_torque_nm": m, "mean_draught_n": fx,
                    "dem_power_kw": s["mean_power_w"] / 1000.0})
    else:
        fig["flatness_mm"] = s["flatness_mm"]
    for k, v in fig.items():
        if v is None or not math.isfinite(v):
            fail(f"{k} is not a finite number ({v})")
    rep = {"machine": machine, "scenario": s["scenario"], "bin_m": s["bin_m"], "n_particles": s["n_particles"],
           "n_straw": s["n_straw"], "simulated_s": s["simulated_s"], "wall_s": s["wall_s"],
           "forward_speed_mps": s["forward_speed_mps"], "rotor_rpm": s["rotor_rpm"], "tool": s["tool"],
           "figures": fig, "study": STUDY[machine], "departures": departures(s["scenario"])}
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "report.json"), "w") as f:
        json.dump(rep, f, indent=2, allow_nan=False)
    lines = [f"# {machine.upper()} soil-bin scenario", "",
             f"{s['forward_speed_mps']:.2f} m/s, {s['rotor_rpm']:.1f} r/min, {s['tool']}; bin "
             f"{s['bin_m'][0]:.2f} x {s['bin_m'][1]:.2f} x {s['bin_m'][2]:.2f} m, {s['n_particles']} particles, "
             f"{s['n_straw']} straws; simulated {s['simulated_s']:.3f} s in {s['wall_s']:.0f} s of wall time.", "",
             "| figure | this run | study |", "| --- | --- | --- |"]
    for k, v in STUDY[machine].items():
        lines.append(f"| {k} | {fig[k]:.2f} | {v:.2f} |")
    if machine == "plant":
        lines.append(f"| DEM power -(F.v + T.w), kW | {fig['dem_power_kw']:.3f} | |")
    lines += ["", rep["departures"], ""]
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(lines))
    print(f"[{machine}] " + ", ".join(f"{k} {fig[k]:.2f} (study {v})" for k, v in STUDY[machine].items()))


if __name__ == "__main__":
    main()
