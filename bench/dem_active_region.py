"""Full run against the moving active region (see bench/dem_active_region)."""
import argparse
import csv
import json
import math
import os
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
AGRI = os.path.join(ROOT, "_build", "devel", "lib", "agri_machine_stack", "agri")


def scenario(length, out, margin):
    with open(os.path.join(ROOT, "config", "dem", "vrt_soil_bin.yaml")) as f:
        text = f.read()
    text = text.replace("materials: materials_vrt.yaml", "materials: %s/config/dem/materials_vrt.yaml" % ROOT)
    text = text.replace("urdf: ../../urdf/vrt.urdf", "urdf: %s/urdf/vrt.urdf" % ROOT)
    text = text.replace("  length: 0.55 ", "  length: %g " % length)
    text = text.replace("  distance: 0.55 ", "  distance: %g " % length)
    text = text.replace("  dir: results/dem/vrt ", "  dir: %s " % out)
    text = text.replace("  vtk_frames: 4 ", "  vtk_frames: 0 ")
    if margin is not None:
        text += "active_region: {margin: %g, rest_speed: 0.01, update_every: 50}\n" % margin
    return text


def heights(path):
    with open(path) as f:
        rows = [r for r in csv.reader(ln for ln in f if not ln.startswith("#"))][1:]
    return {(r[0], r[1]): float(r[2]) for r in rows if r[2] != ""}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--length", type=float, default=1.0)
    ap.add_argument("--margin", type=float, default=0.08)
    ap.add_argument("--json")
    a = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="dem_window_")
    res = {}
    for name, margin in (("full", None), ("window", a.margin)):
        out = os.path.join(tmp, name)
        path = os.path.join(tmp, name + ".yaml")
        with open(path, "w") as f:
            f.write(scenario(a.length, out, margin))
        print("[bench] %s run (%s)" % (name, path), flush=True)
        r = subprocess.run([AGRI, "dem", "run", path], capture_output=True, text=True, check=True)
        res[name] = json.loads(r.stdout)
        res[name]["heights"] = heights(os.path.join(out, "heightmap_after.csv"))
    f, w = res["full"], res["window"]
    common = sorted(set(f["heights"]) & set(w["heights"]))
    rms = math.sqrt(sum((f["heights"][k] - w["heights"][k]) ** 2 for k in common) / max(1, len(common)))
    keys = ("straw_cleaning_rate_percent", "flatness_mm", "mean_axis_torque_nm", "mean_power_w",
            "soil_breakage_rate_percent")
    print("%-30s %14s %14s %12s" % ("result", "full", "window", "difference"))
    for k in keys:
        print("%-30s %14.4g %14.4g %12.3g" % (k, f[k], w[k], w[k] - f[k]))
    print("%-30s %14.4g %14.4g %12.3g" % ("wall_s", f["wall_s"], w["wall_s"], w["wall_s"] / f["wall_s"]))
    print("mean active fraction in the pass: %.3f; heightmap RMS difference %.2f mm over %d cells; N = %d"
          % (w["mean_active_fraction"], 1000 * rms, len(common), f["n_particles"]))
    if a.json:
        with open(a.json, "w") as fh:
            json.dump({"length_m": a.length, "margin_m": a.margin, "n_particles": f["n_particles"],
                       "mean_active_fraction": w["mean_active_fraction"],
                       "wall_s": {"full": f["wall_s"], "window": w["wall_s"]},
                       "heightmap_rms_difference_mm": 1000 * rms,
                       "results": {k: {"full": f[k], "window": w[k]} for k in keys}}, fh, indent=2)


if __name__ == "__main__":
    main()
