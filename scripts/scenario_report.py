"""A machine scenario's report from an `agri dem run` or dem_soil_node output folder: the
figures the study reports, beside the study's values, with the bin, particle count, simulated
and wall time and the departures listed in the scenario file's header. For PLANT through the
ROS stack (sim_plant_soil_bin.launch) also the seeding of the cleared band: the seeds' rest
positions in the bin and the seeding monitor's figures from the run's bag (DEM_DIR/pass.bag).

Usage: scenario_report.py MACHINE DEM_DIR [OUT_DIR]     MACHINE: plant | vrt | cult | plow
Writes OUT_DIR/report.json and OUT_DIR/report.md (OUT_DIR defaults to DEM_DIR).
"""
import csv
import json
import math
import os
import sys

# A strip tiller loosens its strip; a pass that keeps less of the strip's soil than this dug it out.
STRIP_KEPT_WARN_PERCENT = 70.0
# Chen et al. 2025 (PLANT optimum: 3 starts, 90 deg plates, 9.9 km/h, 625 r/min) and Wei et al. 2024 (VRT eq 11).
STUDY = {
    "plant": {"straw_cleaning_rate_percent": 91.03, "equivalent_power_kw": 9.79},
    "vrt": {"straw_cleaning_rate_percent": 81.95, "flatness_mm": 8.67},
    "cult": {"soil_breakage_rate_percent": 93.8},
    "plow": {"surface_soil_burial_rate_percent": 91.7},
}


def plow_slices(s, path):
    """PLOW: where each body's furrow slice went (summary's slice_* lists), and a warning for
    each body that did not turn its slice: aside by at least half a working width towards the
    furrow, on by less than one, its top layer ending below the slice's middle."""
    keys = ("slice_lateral_displacement_m", "slice_forward_displacement_m", "slice_top_layer_z_m",
            "slice_middle_z_m")
    for k in keys + ("plough_working_width_m",):
        if k not in s:
            fail(f"{path} gives no {k} (a summary from before the slices were followed?)")
    w = s["plough_working_width_m"]
    out = {"slice_lateral_displacement_m": s[keys[0]], "slice_forward_displacement_m": s[keys[1]],
           "warnings": []}
    for b, (lat, fwd, top, mid) in enumerate(zip(*(s[k] for k in keys))):
        if lat is None:
            out["warnings"].append(f"body {b + 1}: none of its slice's soil is left in the bin")
            continue
        why = []
        if lat < 0.5 * w:
            why.append(f"it moved {1000 * lat:.0f} mm towards the furrow, under half the {1000 * w:.0f} mm "
                       "working width")
        if fwd >= w:
            why.append(f"it was pushed {1000 * fwd:.0f} mm on, a working width or more")
        if top >= mid:
            why.append(f"its top layer lies at {1000 * top:.0f} mm, not below the slice's middle "
                       f"({1000 * mid:.0f} mm)")
        if why:
            out["warnings"].append(f"body {b + 1} did not turn its slice: " + "; ".join(why))
    return out


def plow_fitted_burial(theta, dtheta):
    """PLOW eq (16), the fitted surface-soil burial rate (%), angles in degrees."""
    return (-133.4 + 2.92 * theta + 36.5 * dtheta - 0.012 * theta * dtheta - 0.11 * theta ** 2
            - 1.61 * dtheta ** 2)
HERE = os.path.dirname(os.path.abspath(__file__))
AGRI = os.environ.get("AGRI", os.path.join(HERE, "..", "_build", "devel", "lib", "agri_machine_stack", "agri"))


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


def knife_torque(dem_dir, s, depth, radius=0.227, discs=4, knives=4):
    """The analytic rotor torque over one revolution (Lü et al. 2017 eqs 5-9 per knife, `agri knife`
    at the run's speeds and depth): R times the sum of Fs over the knives in the soil, knives
    90 deg apart on each disc and the discs in phase. Returns (angles, torque N m, DEM angles,
    DEM torque N m, knife stats) and writes knife_force.png; with tool_parts.csv also each
    knife's cutting force (its driving torque / R) beside one knife's Fs, and their peak and
    mean over the revolution in the stats."""
    import subprocess
    out = os.path.join(dem_dir, "knife.json")
    r = subprocess.run([AGRI, "knife", "--rpm", str(s["rotor_rpm"]), "--speed", str(s["forward_speed_mps"]),
                        "--depth", str(depth), "--samples", "721", "--json", out], capture_output=True, text=True)
    if r.returncode != 0:
        fail("agri knife: " + r.stderr.strip())
    with open(out) as f:
        stroke = json.load(f)["stroke"]
    a0, a1 = stroke[0]["alpha_deg"], stroke[-1]["alpha_deg"]

    def fs(alpha):
        alpha %= 360.0
        if alpha < a0 or alpha > a1:
            return 0.0
        k = min(len(stroke) - 2, int((alpha - a0) / (a1 - a0) * (len(stroke) - 1)))
        u = (alpha - stroke[k]["alpha_deg"]) / (stroke[k + 1]["alpha_deg"] - stroke[k]["alpha_deg"])
        return stroke[k]["fs"] * (1 - u) + stroke[k + 1]["fs"] * u

    angles = [float(a) for a in range(0, 360, 2)]
    per_knife = [fs(a) for a in angles]
    torque = [radius * discs * sum(fs(a + 360.0 / knives * k) for k in range(knives)) for a in angles]
    with open(os.path.join(dem_dir, "tool.csv")) as f:
        rows = list(csv.DictReader(f))
    period = 60.0 / s["rotor_rpm"]
    t_end = float(rows[-1]["t_s"])
    rev = [r for r in rows if float(r["t_s"]) > t_end - period]
    dem_a = [(float(r["t_s"]) - (t_end - period)) / period * 360.0 for r in rev]
    dem_t = [-float(r["axis_torque_nm"]) for r in rev]
    # Each knife's cutting force from the DEM: its driving torque about the axis over R (the
    # tangential force the soil opposes to it), over the same last revolution.
    knife_f = {}
    parts_csv = os.path.join(dem_dir, "tool_parts.csv")
    if os.path.exists(parts_csv):
        with open(parts_csv) as f:
            for r in csv.DictReader(f):
                t = float(r["t_s"])
                if t > t_end - period and t <= t_end:
                    knife_f.setdefault((int(r["part"]), r["link"]), []).append((t, -float(r["axis_torque_nm"]) / radius))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(2 if knife_f else 1, 1, figsize=(8, 7 if knife_f else 4), squeeze=False)
        ax = axes[0][0]
        ax.plot(dem_a, dem_t, label="DEM: driving torque over the pass's last revolution")
        ax.plot(angles, torque, label="eqs (5)-(9): R x sum of Fs over the knives in the soil")
        ax.set_xlabel("rotor angle over one revolution (deg)")
        ax.set_ylabel("torque (N m)")
        ax.legend()
        if knife_f:
            ax = axes[1][0]
            for (_, name), series in sorted(knife_f.items())[:knives]:  # four of the knives, by part
                ax.plot([(t - (t_end - period)) / period * 360.0 for t, _ in series], [v for _, v in series],
                        lw=0.8, label=f"DEM: {name}")
            ax.plot(angles, per_knife, "k", lw=2, label="eqs (5)-(9): Fs of one knife (its phase not matched)")
            ax.set_xlabel("rotor angle over one revolution (deg)")
            ax.set_ylabel("knife cutting force (N)")
            ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(dem_dir, "knife_force.png"), dpi=110)
        plt.close(fig)
    except ImportError:
        pass
    stats = {}
    if knife_f:
        stats = {"dem_peak_n": max(v for series in knife_f.values() for _, v in series),
                 "dem_mean_n": sum(v for series in knife_f.values() for _, v in series)
                 / sum(len(series) for series in knife_f.values()),
                 "analytic_peak_n": max(per_knife), "analytic_mean_n": sum(per_knife) / len(per_knife),
                 "knives": len(knife_f)}
    return angles, torque, dem_a, dem_t, stats


# Spec 3 field results, soybean at 7.2 km/h (the monitor's figures are set beside them).
SOY_72 = {"qualified_index": 79.50, "multiple_index": 4.03, "miss_index": 16.48, "cv_qualified_percent": 28.49}


def power_from_summary(s, rpm, speed_mps):
    """PLANT eq (14) for one rotor: M n / 9550 + F v / 3600 (M in N m, n in r/min, F in N, v in
    km/h), M and F the mean driving torque and draught over every step of the pass (the soil's
    axis torque and force on the rotor in summary.json, reversed)."""
    m, fx = -s["mean_axis_torque_nm"], -s["mean_force_n"][0]
    return m * rpm / 9550.0 + fx * speed_mps * 3.6 / 3600.0, m, fx


def monitor_figures(bag_path, row):
    """The seeding monitor's last seeding/uniformity on the run: row `row` and all rows, cumulative."""
    import rosbag
    last = None
    with rosbag.Bag(bag_path) as bag:
        for _, m, _ in bag.read_messages(topics=["/seeding/uniformity"]):
            last = m
    if last is None:
        fail(f"{bag_path} holds no seeding/uniformity")
    keys = ["count", "qualified_index", "multiple_index", "miss_index", "cv_qualified_percent"]
    rows = [r for r in last.rows if r.row == row]
    if not rows:
        fail(f"the seeding monitor has no row {row}")
    return ({k: getattr(rows[0].cumulative, k) for k in keys}, {k: getattr(last.cumulative, k) for k in keys},
            last.ground_speed)


# The CULT breakage rate's limit (clods under 25 mm) and the size classes of the report's table.
CLOD_FINE_MM = 25.0
CLOD_CLASSES_MM = ((0.0, 25.0), (25.0, 50.0), (50.0, 100.0), (100.0, math.inf))


def worked_clods(dem_dir):
    """The worked volume's soil by clod (worked_clods.csv: diameter_m, mass_in_worked_volume_kg);
    None when the run wrote none."""
    path = os.path.join(dem_dir, "worked_clods.csv")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        rows = [(1000.0 * float(r["diameter_m"]), float(r["mass_in_worked_volume_kg"])) for r in csv.DictReader(f)]
    if not rows:
        fail(f"{path} lists no clod (no soil in the worked volume)")
    return sorted(rows)


def clod_figures(rows):
    """Mass shares (%) of the worked volume's soil by size class, and the share under 25 mm."""
    total = sum(m for _, m in rows)
    classes = [100.0 * sum(m for d, m in rows if lo <= d < hi) / total for lo, hi in CLOD_CLASSES_MM]
    return classes, 100.0 * sum(m for d, m in rows if d < CLOD_FINE_MM) / total


def band_plot(bands, out):
    """breakage_by_band.png: the worked volume's breakage (%) in lateral bands across the strip."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 3.5))
    width = 1000.0 * (bands[1]["y_m"] - bands[0]["y_m"]) if len(bands) > 1 else 10.0
    ax.bar([1000.0 * b["y_m"] for b in bands if b["percent"] is not None],
           [b["percent"] for b in bands if b["percent"] is not None], width=0.9 * width, color="tab:brown")
    ax.set_xlabel("across the bin, y (mm)")
    ax.set_ylabel("soil in clods under 25 mm (%)")
    ax.set_ylim(0, 100)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "breakage_by_band.png"), dpi=110)
    plt.close(fig)


def clod_plot(rows, out):
    """clod_sizes.png: the worked volume's sieve curve (mass % in clods at most d) with the 25 mm limit."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    total = sum(m for _, m in rows)
    xs, ys, acc = [], [], 0.0
    for d, m in rows:
        acc += m
        xs.append(d)
        ys.append(100.0 * acc / total)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.step(xs, ys, where="post", color="tab:brown", label="worked volume, DEM")
    ax.axvline(CLOD_FINE_MM, color="k", ls="--", lw=1, label="25 mm (breakage limit)")
    ax.set_xscale("log")
    ax.set_xlabel("clod equivalent diameter (mm)")
    ax.set_ylabel("soil mass in clods this size or smaller (%)")
    ax.set_ylim(0, 100)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "clod_sizes.png"), dpi=110)
    plt.close(fig)


def seeding_lines(fig):
    sd, row_fig, all_fig = fig["seeding"], fig["monitor_row"], fig["monitor_all_rows"]
    lines = ["", f"## Seeding the cleared band (row {sd['row']}, {sd['crop']}, Xr {1000 * sd['nominal_spacing_m']:.0f} mm)",
             "", f"The seeding monitor on the same run (cumulative, {fig['monitor_speed_kmh']:.1f} km/h) beside the "
             "study's soybean field figures at 7.2 km/h; then the seeds dropped into the DEM bin: where the planter "
             "put them and where they came to rest on what the rotor left.", "",
             "| figure | monitor, row | monitor, all rows | bin, landing | bin, at rest | study 7.2 km/h |",
             "| --- | --- | --- | --- | --- | --- |"]
    for k, v in SOY_72.items():
        lines.append(f"| {k} | {row_fig[k]:.2f} | {all_fig[k]:.2f} | {sd['landing'][k]:.2f} | {sd['rest'][k]:.2f} | {v:.2f} |")
    lines.append(f"| spacings | {row_fig['count']} | {all_fig['count']} | {sd['landing']['count']} | "
                 f"{sd['rest']['count']} | 3 x 250 seeds |")
    lines += ["", f"{sd['seeds_in_bin']} seeds dropped into the bin ({sd['seeds_on_straw']} resting on straw, "
              f"{sd['seeds_left_bin']} rolled or thrown out of it); mean shift from "
              f"landing to rest {1000 * sd['mean_shift_m']:.1f} mm, lateral sd {1000 * sd['lateral_sd_m']:.1f} mm; "
              f"{sd['simulated_s']:.2f} s simulated after the pass (DEM step {sd['dem_step_s']:.2e} s)."]
    return lines


# PLANT field test (Chen et al. 2025): the soybean depth pass band 3-5 cm passed 90 % at 7.2 km/h,
# and the exposed-seed rate (eq 15) was 0; the layout's seed depth is 30-70 mm.
SOY_DEPTH_PASS_PERCENT = 90.0


def soil_seeding_figures(sd):
    """The seeds in the soil of `agri dem run`'s seeding run (summary "seeding", with "depth")."""
    d, c = sd["depth"], sd["cover"]
    if not d["seeds"]:
        fail("the seeding run left no seed in the bin")
    return {"seeds_in_bin": sd["seeds_in_bin"], "seed_depth_mean_mm": d["mean_mm"],
            "seed_depth_sd_mm": d["sd_mm"] if d["sd_mm"] is not None else 0.0,
            "seed_depth_in_layout_band_percent": d["in_layout_band_percent"],
            "seed_depth_in_crop_band_percent": d["in_crop_band_percent"],
            "seed_cover_mean_mm": c["mean_mm"], "exposed_seed_rate_percent": c["exposed_seed_rate_percent"],
            "seed_qualified_index_percent": sd["rest"]["qualified_index"],
            "opener_mean_draught_n": sd["opener"]["mean_draught_n"]}


def soil_seeding_lines(fig, sd):
    d, c = sd["depth"], sd["cover"]
    band, lay = d["crop_band_mm"], d["layout_band_mm"]
    return ["", f"## Seeds in the soil (row {sd['row']}, {sd['crop']}, Xr {1000 * sd['nominal_spacing_m']:.0f} mm)", "",
            f"The row's opener ({sd['opener']['source']}) cut its furrow along the cleared band at "
            f"{sd['opener']['speed_mps']:.2f} m/s, its sole {1000 * sd['opener']['sole_depth_m']:.0f} mm below the band's "
            f"level after the pass ({1000 * sd['opener']['ground_z_m']:.0f} mm above the floor); the meter dropped "
            f"{sd['seeds_dropped']} seeds into it, and the furrow was left to close by itself. Depth: {d['definition']}. "
            f"Cover: {c['definition']} ({1000 * c['around_m']:.0f} mm).", "",
            "| figure | this run | study |", "| --- | --- | --- |",
            f"| seeds at rest in the bin | {sd['seeds_in_bin']} | 3 x 250 |",
            f"| seed depth, mean +/- sd (min .. max), mm | {fig['seed_depth_mean_mm']:.1f} +/- {fig['seed_depth_sd_mm']:.1f} "
            f"({d['min_mm']:.1f} .. {d['max_mm']:.1f}) | layout {lay[0]:.0f}-{lay[1]:.0f} |",
            f"| in the layout's {lay[0]:.0f}-{lay[1]:.0f} mm, % | {fig['seed_depth_in_layout_band_percent']:.1f} | |",
            f"| in the {sd['crop']} pass band {band[0]:.0f}-{band[1]:.0f} mm, % | {fig['seed_depth_in_crop_band_percent']:.1f} | "
            + (f"{SOY_DEPTH_PASS_PERCENT:.0f} (7.2 km/h) |" if sd["crop"] == "soybean" else "|"),
            f"| soil cover over the seeds, mean (min .. max), mm | {fig['seed_cover_mean_mm']:.1f} "
            f"({c['min_mm']:.1f} .. {c['max_mm']:.1f}) | |",
            f"| exposed-seed rate, eq (15), % | {fig['exposed_seed_rate_percent']:.1f} | 0 |",
            f"| qualified index of the seeds at rest / where they landed, % | {fig['seed_qualified_index_percent']:.1f} / "
            f"{sd['landing']['qualified_index']:.1f} | {SOY_72['qualified_index']:.2f} (7.2 km/h) |",
            f"| opener draught, N | {fig['opener_mean_draught_n']:.0f} | |", "",
            "![seed depth](seed_depth.png)"]


def seed_depth_plot(sd, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    d, c = sd["depth"], sd["cover"]
    edges = d["histogram_edges_mm"]
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.bar([e + 3 for e in edges], d["histogram_counts"], width=4.5, color="tab:brown", label="depth below the band")
    ax.bar([e + 7 for e in edges], c["histogram_counts"], width=4.5, color="tab:olive", label="soil cover")
    lo, hi = d["crop_band_mm"]
    ax.axvspan(lo, hi, color="tab:green", alpha=0.2, label=f"{sd['crop']} pass band")
    ax.axvline(d["layout_band_mm"][0], color="k", ls="--", lw=1, label="layout 30-70 mm")
    ax.axvline(d["layout_band_mm"][1], color="k", ls="--", lw=1)
    ax.set_xlabel("mm (10 mm bins; the last bar: 100 mm and more)")
    ax.set_ylabel("seeds")
    ax.set_title(f"Seeds of row {sd['row']}: {c['below_zero']} above the surface, {c['exposed_seeds']} exposed")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "seed_depth.png"), dpi=110)
    plt.close(fig)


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
    warnings = []
    if machine == "plow":
        import yaml
        with open(s["scenario"]) as f:
            pl = yaml.safe_load(f)["tool"]["plough"]
        boxes = [b for b in s["surface_soil_burial_rate_percent_per_box"] if b is not None]
        if not boxes:
            fail("no box held top-layer soil")
        fig = {"surface_soil_burial_rate_percent": sum(boxes) / len(boxes), "boxes": len(boxes),
               "eq16_fitted_percent": plow_fitted_burial(float(pl.get("theta", 12)), float(pl.get("delta_theta", 11)))}
        if s.get("straw_burial_rate_percent") is not None:
            fig["straw_burial_rate_percent"] = s["straw_burial_rate_percent"]
        # Eq (15) is a share of the top layer's soil in the box: it means a turned slice only
        # where the box still holds its soil; a box the bodies emptied keeps crumbs on its floor.
        kept = [k for k in s.get("box_tilled_soil_kept_percent_per_box", []) if k is not None]
        if kept:
            fig["box_soil_kept_percent"] = sum(kept) / len(kept)
            if fig["box_soil_kept_percent"] < 50.0:
                warnings.append(f"the measured boxes keep only {fig['box_soil_kept_percent']:.0f} % of their soil: "
                                "the bodies pushed it on instead of turning it into the furrows, and eq (15) here is "
                                "the share of the crumbs left on the furrow floor, not a burial of turned slices")
        slices = plow_slices(s, path)
    elif machine == "cult":
        import yaml
        with open(s["scenario"]) as f:
            depth = float(yaml.safe_load(f)["tool"]["depth"])
        _, torque, _, dem_t, knife = knife_torque(dem, s, depth)
        fig = {"soil_breakage_rate_percent": s["worked_soil_breakage_rate_percent"],
               "bonds_broken_percent": 100.0 * s["bonds_broken"] / max(1, s["bonds"]),
               "dem_mean_drive_torque_nm": sum(dem_t) / len(dem_t),
               "analytic_mean_drive_torque_nm": sum(torque) / len(torque)}
        fig["mean_driving_torque_nm"] = fig["dem_mean_drive_torque_nm"]  # the key: the DEM's
        for k, v in knife.items():
            fig["knife_" + k] = v
        clods = worked_clods(dem)
        if clods is not None:
            classes, fine = clod_figures(clods)
            for (lo, hi), share in zip(CLOD_CLASSES_MM, classes):
                fig[f"clods_{lo:.0f}_{'up' if math.isinf(hi) else f'{hi:.0f}'}_mm_percent"] = share
            fig["worked_clods"] = len(clods)
            if abs(fine - fig["soil_breakage_rate_percent"]) > 1e-6:
                fail(f"worked_clods.csv gives {fine:.6f} % under 25 mm, the summary "
                     f"{fig['soil_breakage_rate_percent']:.6f} %: the files are of two runs")
    elif machine == "plant":
        y3, m, fx = power_from_summary(s, s["rotor_rpm"], s["forward_speed_mps"])
        fig.update({"equivalent_power_kw": y3, "mean_drive_torque_nm": m, "mean_draught_n": fx,
                    "dem_power_kw": s["mean_power_w"] / 1000.0})
        bag = os.path.join(dem, "pass.bag")
        if "seeding" in s and "depth" in s["seeding"]:  # agri dem run's seeding run
            fig.update(soil_seeding_figures(s["seeding"]))
            sd, sc = s["seeding"]["depth"], s["seeding"]["cover"]
            if sc["exposed_seeds"]:
                warnings.append(f"{sc['exposed_seeds']} of {sc['seeds']} seeds lie exposed (the study's exposed-seed "
                                "rate is 0)")
            lo, hi = sd["layout_band_mm"]
            if not lo <= fig["seed_depth_mean_mm"] <= hi:
                warnings.append(f"the mean seed depth {fig['seed_depth_mean_mm']:.1f} mm is outside the layout's "
                                f"{lo:.0f}-{hi:.0f} mm")
        elif "seeding" in s and os.path.exists(bag):
            row_fig, all_fig, v = monitor_figures(bag, s["seeding"]["row"])
            extra = {"seeding": s["seeding"], "monitor_row": row_fig, "monitor_all_rows": all_fig,
                     "monitor_speed_kmh": 3.6 * v}
    else:
        fig["flatness_mm"] = s["flatness_mm"]
        if s.get("strip_soil_kept_percent") is None:
            fail(f"{path} gives no strip_soil_kept_percent (no tilled soil in the worked strip, or a "
                 "summary from before the strip's soil was counted)")
        fig["strip_soil_kept_percent"] = s["strip_soil_kept_percent"]
        for when in ("before", "after"):
            level = s.get(f"strip_surface_level_{when}_m")
            if level is not None:
                fig[f"strip_surface_level_{when}_mm"] = 1000.0 * level
        for when in ("before", "after"):
            if s.get(f"strip_soil_porosity_{when}") is not None:
                fig[f"strip_soil_porosity_{when}"] = s[f"strip_soil_porosity_{when}"]
        # Where the rest went (summaries from before 2026-12-24 do not give it).
        for side in ("beside_plus_y", "beside_minus_y", "out_of_bin"):
            if s.get(f"strip_soil_{side}_percent") is not None:
                fig[f"strip_soil_{side}_percent"] = s[f"strip_soil_{side}_percent"]
    if machine == "vrt" and fig["strip_soil_kept_percent"] < STRIP_KEPT_WARN_PERCENT:
        warnings.append(f"only {fig['strip_soil_kept_percent']:.0f} % of the strip's tilled soil is still in the strip "
                        f"(a strip tiller keeps it; below {STRIP_KEPT_WARN_PERCENT:.0f} % the rotor dug the strip out, "
                        "and the cleaning rate and flatness are those of a dug-out strip)")
    for k, v in fig.items():
        if v is None or not math.isfinite(v):
            fail(f"{k} is not a finite number ({v})")
    if machine == "plow":
        fig.update({k: slices[k] for k in ("slice_lateral_displacement_m", "slice_forward_displacement_m")})
        warnings += slices["warnings"]
    if machine == "plant" and "seeding" in s and os.path.exists(os.path.join(dem, "pass.bag")):
        fig.update(extra)
    rep = {"machine": machine, "scenario": s["scenario"], "bin_m": s["bin_m"], "n_particles": s["n_particles"],
           "n_straw": s["n_straw"], "simulated_s": s["simulated_s"], "wall_s": s["wall_s"],
           "forward_speed_mps": s["forward_speed_mps"], "rotor_rpm": s["rotor_rpm"], "tool": s["tool"],
           "figures": fig, "study": STUDY[machine], "departures": departures(s["scenario"]),
           "warnings": warnings}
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
    if machine == "plow":
        lines.append(f"| eq (16) fitted at this theta, delta_theta | | {fig['eq16_fitted_percent']:.2f} |")
        if "straw_burial_rate_percent" in fig:
            lines.append(f"| straw burial rate | {fig['straw_burial_rate_percent']:.2f} | |")
        if "box_soil_kept_percent" in fig:
            lines.append(f"| tilled soil left in the measured boxes, % of before | {fig['box_soil_kept_percent']:.1f} | |")
    if machine == "plow":
        for b, (lat, fwd) in enumerate(zip(fig["slice_lateral_displacement_m"], fig["slice_forward_displacement_m"])):
            if lat is not None:
                lines.append(f"| body {b + 1}'s furrow slice: aside towards the furrow / on, mm | "
                             f"{1000 * lat:.0f} / {1000 * fwd:.0f} | |")
    if machine == "vrt":
        lines.append(f"| tilled soil of the strip still in it, % | {fig['strip_soil_kept_percent']:.1f} | |")
        if "strip_surface_level_before_mm" in fig and "strip_surface_level_after_mm" in fig:
            lines.append(f"| mean surface level of the strip, before / after, mm | "
                         f"{fig['strip_surface_level_before_mm']:.1f} / {fig['strip_surface_level_after_mm']:.1f} | |")
        if "strip_soil_porosity_before" in fig and "strip_soil_porosity_after" in fig:
            lines.append(f"| porosity of the strip's soil, pan to surface, before / after | "
                         f"{fig['strip_soil_porosity_before']:.3f} / {fig['strip_soil_porosity_after']:.3f} | |")
        if "strip_soil_beside_plus_y_percent" in fig:
            lines.append(f"| the rest: beside the strip to +y / to -y / out of the bin, % | "
                         f"{fig['strip_soil_beside_plus_y_percent']:.1f} / {fig['strip_soil_beside_minus_y_percent']:.1f}"
                         f" / {fig['strip_soil_out_of_bin_percent']:.1f} | |")
        d = s.get("strip_soil_displacement_p10_p50_p90_m")
        if d:
            for axis in ("x", "y", "z"):
                lines.append(f"| the strip's soil moved along {axis} (10th / 50th / 90th percentile by mass), mm | "
                             + " / ".join(f"{1000 * v:.0f}" for v in d[axis]) + " | |")
    if machine == "cult":
        lines.append(f"| broken bonds | {fig['bonds_broken_percent']:.1f} % | |")
        lines.append(f"| mean driving torque, DEM / eqs (5)-(9) | {fig['dem_mean_drive_torque_nm']:.1f} / "
                     f"{fig['analytic_mean_drive_torque_nm']:.1f} N m | |")
        if "knife_dem_peak_n" in fig:
            lines.append(f"| one knife's cutting force over the revolution, peak: DEM (any of the {fig['knife_knives']} "
                         f"knives) / eqs (5)-(9) | {fig['knife_dem_peak_n']:.1f} / {fig['knife_analytic_peak_n']:.1f} N | |")
            lines.append(f"| one knife's cutting force, mean over the revolution: DEM / eqs (5)-(9) | "
                         f"{fig['knife_dem_mean_n']:.1f} / {fig['knife_analytic_mean_n']:.1f} N | |")
    if machine == "plant":
        lines.append(f"| DEM power -(F.v + T.w), kW | {fig['dem_power_kw']:.3f} | |")
    if s.get("lost_particles"):
        lines.append(f"| particles thrown out of the bin (lost) | {s['lost_particles']} ({s['lost_mass_kg']:.2f} kg) | |")
    if machine == "cult" and "worked_clods" in fig:
        lines += ["", f"Clods of the worked volume ({fig['worked_clods']} clods), by mass:", "",
                  "| clod size | share of the soil, % |", "| --- | --- |"]
        for lo, hi in CLOD_CLASSES_MM:
            key = f"clods_{lo:.0f}_{'up' if math.isinf(hi) else f'{hi:.0f}'}_mm_percent"
            size = f"{lo:.0f} mm and more" if math.isinf(hi) else f"{lo:.0f}-{hi:.0f} mm"
            lines.append(f"| {size} | {fig[key]:.1f} |")
        clod_plot(worked_clods(dem), out)
        lines += ["", "![clod sizes](clod_sizes.png)"]
    every = s.get("worked_breakage_by_band", [])
    bands = [b for b in every if b["percent"] is not None]
    if machine == "cult" and bands:
        width = 1000.0 * (every[1]["y_m"] - every[0]["y_m"]) if len(every) > 1 else 0.0
        half = sum(1 for b in bands if b["percent"] > 50.0)
        lines += ["", f"Across the strip, in {len(bands)} bands {width:.0f} mm wide, the breakage runs from "
                  f"{min(b['percent'] for b in bands):.1f} to {max(b['percent'] for b in bands):.1f} %; "
                  f"{half} bands are over 50 %.", "", "![breakage by band](breakage_by_band.png)"]
        band_plot(every, out)
    if machine == "cult":
        lines += ["", "![knife force](knife_force.png)"]
    if "seeding" in fig:
        lines += seeding_lines(fig)
    if machine == "plant" and "seeding" in s and "depth" in s["seeding"]:
        lines += soil_seeding_lines(fig, s["seeding"])
        seed_depth_plot(s["seeding"], out)
    for w in warnings:
        lines += ["", f"**Warning:** {w}."]
        print(f"[{machine}] warning: {w}", file=sys.stderr)
    lines += ["", rep["departures"], ""]
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(lines))
    print(f"[{machine}] " + ", ".join(f"{k} {fig[k]:.2f} (study {v})" for k, v in STUDY[machine].items()))


if __name__ == "__main__":
    main()
