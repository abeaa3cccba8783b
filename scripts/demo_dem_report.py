"""The soil-bin part of the demo report: reads an `agri dem run` output folder, plots the
surface heightmap and the straw before and after the pass, prints the straw cleaning rate
and flatness beside the VRT study's, and merges them into report.json / report.md.

Usage: demo_dem_report.py DEM_DIR OUT_DIR
"""
import csv
import json
import math
import os
import sys

from scenario_report import STRIP_KEPT_WARN_PERCENT  # one bound for the demo and the scenario reports

# Spec 6: the optimum's predicted values (eq 11) and the mean of its three verification runs.
STUDY = {"predicted": (81.95, 8.67), "measured": ((79.75 + 78.90 + 79.90) / 3, (8.90 + 8.81 + 9.03) / 3)}


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(ln for ln in f if not ln.startswith("#")))


def grid(rows):
    xs = sorted({float(r["x_m"]) for r in rows})
    ys = sorted({float(r["y_m"]) for r in rows})
    z = [[math.nan] * len(xs) for _ in ys]
    ix = {x: i for i, x in enumerate(xs)}
    iy = {y: j for j, y in enumerate(ys)}
    for r in rows:
        if r["z_m"] != "":
            z[iy[float(r["y_m"])]][ix[float(r["x_m"])]] = 1000.0 * float(r["z_m"])
    return xs, ys, z


def plots(dem, out, s):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    maps = [grid(read_csv(os.path.join(dem, "heightmap_%s.csv" % name))) for name in ("before", "after")]
    # One colour scale for both maps, so that a colour is the same height before and after.
    finite = [v for _, _, z in maps for row in z for v in row if v == v]
    lo, hi = (min(finite), max(finite)) if finite else (0.0, 1.0)
    for k, name in enumerate(("before", "after")):
        xs, ys, z = maps[k]
        im = ax[k].imshow(z, origin="lower", extent=(xs[0], xs[-1], ys[0], ys[-1]), aspect="equal", cmap="terrain",
                          vmin=lo, vmax=hi)
        fig.colorbar(im, ax=ax[k], label="surface height (mm)")
        (x0, x1), (y0, y1) = s["worked_x_m"], s["strip_y_m"]
        ax[k].plot([x0, x1, x1, x0, x0], [y0, y0, y1, y1, y0], "k--", lw=1, label="measured strip")
        ax[k].set_title("soil surface %s the pass" % name)
        ax[k].set_ylabel("y (m)")
    ax[1].set_xlabel("x, travel (m)")
    ax[0].legend(loc="upper right")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "soil_heightmap.png"), dpi=110)
    plt.close(fig)
    fig, ax = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for k, name in enumerate(("before", "after")):
        for r in read_csv(os.path.join(dem, "straw_%s.csv" % name)):
            ax[k].plot([float(r["x0_m"]), float(r["x1_m"])], [float(r["y0_m"]), float(r["y1_m"])], "-",
                       color="goldenrod", lw=2)
        (y0, y1) = s["strip_y_m"]
        ax[k].axhline(y0, color="k", ls="--", lw=1)
        ax[k].axhline(y1, color="k", ls="--", lw=1)
        ax[k].set_xlim(0, s["bin_m"][0])
        ax[k].set_ylim(0, s["bin_m"][1])
        ax[k].set_aspect("equal")
        ax[k].set_title("straw %s the pass (plan view; dashed: the worked strip)" % name)
        ax[k].set_ylabel("y (m)")
    ax[1].set_xlabel("x, travel (m)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "straw_before_after.png"), dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    dem, out = sys.argv[1], sys.argv[2]
    path = os.path.join(dem, "summary.json")
    if not os.path.exists(path):
        raise SystemExit("demo_dem_report: %s is missing (did agri dem run finish?)" % path)
    with open(path) as f:
        s = json.load(f)
    for key in ("straw_cleaning_rate_percent", "flatness_mm", "strip_soil_kept_percent"):
        if s.get(key) is None or not math.isfinite(s[key]):
            raise SystemExit("demo_dem_report: %s: %s is not a finite number" % (path, key))
    plots(dem, out, s)
    cl, fl, kept = s["straw_cleaning_rate_percent"], s["flatness_mm"], s["strip_soil_kept_percent"]
    (pc, pf), (mc, mf) = STUDY["predicted"], STUDY["measured"]
    lines = [
        "## VRT soil bin (DEM) at the study's optimum",
        "",
        "%.2f m/s, %.1f r/min; bin %.2f x %.2f x %.2f m, %d particles, %d straws; simulated %.3f s in %.0f s of wall time."
        % (s["forward_speed_mps"], s["rotor_rpm"], s["bin_m"][0], s["bin_m"][1], s["bin_m"][2], s["n_particles"],
           s["n_straw"], s["simulated_s"], s["wall_s"]),
        "",
        "| | straw cleaning rate (%) | flatness (mm) |",
        "| --- | --- | --- |",
        "| this DEM run | %.1f | %.1f |" % (cl, fl),
        "| study, predicted (eq 11) | %.2f | %.2f |" % (pc, pf),
        "| study, measured (mean of 3) | %.2f | %.2f |" % (mc, mf),
        "",
        "The strip's tilled soil still in the strip after the pass: %.1f %%." % kept,
        "",
        "Departures from the study: see the header of config/dem/vrt_soil_bin_node.yaml (a reduced bin:"
        " 60 mm tilled layer, 50 mm blade depth); why the values differ: bench/README.md (vrt_trends).",
        "",
        "The pass ran through the ROS stack (sim_vrt_soil_bin.launch: tractor_kinematics_node -> tf -> "
        "dem_soil_node -> seedbed_quality_node); its bag `soil_bin.bag` replays with "
        "`roslaunch agri_machine_stack replay_field_trial.launch bag:=$PWD/results/demo/soil_bin.bag`.",
        "",
        "![surface](soil_heightmap.png) ![straw](straw_before_after.png)",
        "",
    ]
    if kept < STRIP_KEPT_WARN_PERCENT:
        warning = ("only %.0f %% of the strip's tilled soil is still in the strip: the rotor dug the strip out "
                   "(a strip tiller loosens it), so the cleaning rate and flatness are those of a trench" % kept)
        at = next(k for k, ln in enumerate(lines) if ln.startswith("The strip's tilled soil")) + 2
        lines[at:at] = ["**Warning:** %s." % warning, ""]
        print("[demo] warning: " + warning, file=sys.stderr)
    report = os.path.join(out, "report.json")
    summary = {}
    if os.path.exists(report):
        with open(report) as f:
            summary = json.load(f)
    summary.update({"straw_cleaning_rate_percent": cl, "flatness_mm": fl, "strip_soil_kept_percent": kept,
                    "n_particles": s["n_particles"],
                    "simulated_s": s["simulated_s"], "wall_s": s["wall_s"],
                    "study_straw_cleaning_rate_percent": {"predicted": pc, "measured": mc},
                    "study_flatness_mm": {"predicted": pf, "measured": mf},
                    "soil_bin": {k: s[k] for k in ("n_straw", "bin_m", "dt", "mean_power_w", "mean_axis_torque_nm", "tool")}})
    with open(report, "w") as f:
        json.dump(summary, f, indent=2, allow_nan=False)
    with open(os.path.join(out, "report.md"), "a") as f:
        f.write("\n" + "\n".join(lines))
    print("[demo] soil bin: straw cleaning %.1f %% (study %.2f predicted, %.2f measured); flatness %.1f mm "
          "(study %.2f predicted, %.2f measured); %d particles, %.3f s simulated in %.0f s"
          % (cl, pc, mc, fl, pf, mf, s["n_particles"], s["simulated_s"], s["wall_s"]))


if __name__ == "__main__":
    main()
