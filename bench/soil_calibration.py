#!/usr/bin/python3
"""Virtual soil tests of the four materials files (bench/soil_columns/*.yaml: each
study's soil column) with `agri dem calibrate`: density, repose, shear, cone, tension and strength, the bond
strength fits where a study gives a target, and a table of target, measured and parameters
written into bench/soil_columns/README.md between the soil-calibration markers, with a PNG and JSON per test in
bench/soil_columns/ and every figure in bench/soil_calibration.json.

    bench/soil_calibration [--only vrt,cult] [--tests density,cone] [--agri PATH]

Figures are printed, never asserted. Each test's output streams to the terminal (progress).
"""
import argparse
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.dirname(HERE)
README = os.path.join(HERE, "soil_columns", "README.md")
START, END = "<!-- soil-calibration:start -->", "<!-- soil-calibration:end -->"

# Targets the studies print (spec section 5); the PLANT target is CHOSEN (the VRT firmness,
# the only one the studies give), PLOW takes CULT's fitted bonds (both the region's heavy clay).
# CULT's tensile strength is [sigma] / 3: a saturated clay's unconfined compressive strength
# is about 6 times its tensile strength (Tamrakar et al. 2005, Soils and Foundations 45(6)),
# and c = q_u / 2 for it. VRT's and PLANT's bonds took that ratio first, by hand
# (`agri dem calibrate strength --fit cohesion_pa=C,tensile_strength_pa=C/3` at
# moment_contribution 0; soil_columns/README.md): their cone fit below scales both strengths
# together, so it keeps the ratio.
FITS = {
    "vrt": ("cone", "cone_index_pa=3.21e5", "VRT firmness"),
    "cult": ("strength", "cohesion_pa=1.66e5,tensile_strength_pa=5.53e4",
             "CULT heavy-clay shear strength [sigma] as cohesion, and [sigma] / 3 in tension"),
    "plant": ("cone", "cone_index_pa=3.21e5", "CHOSEN: the VRT firmness"),
}
# The heavy clays' shear boxes at the normal stresses of a laboratory test on clay.
CLAY_BOX = ["--normal-stress", "5e4", "1e5", "2e5"]
EXTRA = {"cult": {"shear": CLAY_BOX, "strength": CLAY_BOX},
         "plow": {"shear": CLAY_BOX, "strength": CLAY_BOX}}
SOILS = ("vrt", "plow", "cult", "plant")
TESTS = ("density", "repose", "shear", "cone", "tension", "strength")


def run(agri, soil, test, fit=None):
    scen = os.path.join(HERE, "soil_columns", soil + ".yaml")
    out = os.path.join(HERE, "soil_columns", f"{soil}_{test}")
    args = [agri, "dem", "calibrate", test, scen, "--json", out + ".json", "--plot", out + ".png"]
    if fit:
        args += ["--fit", fit[1]]
    args += EXTRA.get(soil, {}).get(test, [])
    print("[soil_calibration] " + " ".join(args), flush=True)
    t0 = time.time()
    p = subprocess.run(args, stdout=subprocess.PIPE, text=True)
    if p.returncode != 0:
        print(f"[soil_calibration] {soil} {test} failed ({p.returncode})", flush=True)
        return {"failed": True, "wall_s": time.time() - t0}
    return json.loads(p.stdout)


def fmt(v, unit="", digits=3):
    if v is None:
        return "-"
    return f"{v:.{digits}g}{unit}"


def table(results):
    lines = ["| soil | test | target | measured | bond strength (tilled-tilled, Pa: normal / shear, beta where they differ) | wall time |",
             "| --- | --- | --- | --- | --- | --- |"]
    for soil in SOILS:
        for test in TESTS:
            r = results.get(soil, {}).get(test)
            if r is None:
                continue
            if r.get("failed"):
                lines.append(f"| {soil} | {test} | | failed | | {r['wall_s']:.0f} s |")
                continue
            tt = [b for b in r.get("fit", r)["bonds"] if b["a"] == "tilled" and b["b"] == "tilled"]
            bond = fmt(tt[0]["critical_normal"]) if tt else "none"
            if tt and (tt[0]["critical_shear"] != tt[0]["critical_normal"] or tt[0].get("moment_contribution", 1) != 1):
                bond += f" / {fmt(tt[0]['critical_shear'])}, beta {tt[0].get('moment_contribution', 1):g}"
            target = "-"
            if test == "density":
                meas = (f"bulk density {r['bulk_density_kg_m3']:.0f} kg/m^3, porosity {r['porosity']:.3f}"
                        + (f"; pan {r['pan_bulk_density_kg_m3']:.0f} kg/m^3, {r['pan_porosity']:.3f}"
                           if r.get("pan_porosity") is not None else ""))
            elif test == "repose":
                meas = f"angle {r['angle_deg']:.1f} deg"
            elif test == "shear":
                peak = max(p["peak_displacement_m"] for p in r["points"])
                meas = (f"c {r['cohesion_pa'] / 1e3:.1f} kPa, phi {r['friction_angle_deg']:.1f} deg, "
                        f"peaks by {1e3 * peak:.0f} mm" + ("" if r.get("peaked") else " (NOT all peaked)"))
            elif test == "tension":
                shear = results.get(soil, {}).get("shear", {})
                ratio = (f", {r['tensile_strength_pa'] / shear['cohesion_pa']:.2f} c"
                         if shear.get("cohesion_pa") else "")
                meas = (f"tensile strength {r['tensile_strength_pa'] / 1e3:.1f} kPa{ratio}, at "
                        f"{100 * r['peak_displacement_m'] / r['height_m']:.1f} % strain"
                        + (f", modulus {r['tensile_modulus_pa'] / 1e6:.1f} MPa" if r.get("tensile_modulus_pa") else "")
                        + ("" if r.get("peaked") else " (NOT peaked)"))
            elif test == "strength":
                meas = (f"c {r['cohesion_pa'] / 1e3:.1f} kPa, phi {r['friction_angle_deg']:.1f} deg, tensile "
                        f"{r['tensile_strength_pa'] / 1e3:.1f} kPa = {r['tensile_to_cohesion']:.2f} c")
            else:
                meas = f"cone index {r['cone_index_pa'] / 1e3:.0f} kPa (base {1e3 * r['base_diameter_m']:.0f} mm)"
            if "fit" in r and "targets" in r["fit"]:
                f = r["fit"]
                target = ", ".join(f"{k} = {v:g}" for k, v in f["targets"].items())
                meas += (f"; fit: normal x {f['normal_factor']:.3g}, shear x {f['shear_factor']:.3g} in "
                         f"{len(f['fits']) // 2} rounds" + ("" if f["converged"] else " (NOT converged)"))
            elif "fit" in r:
                f = r["fit"]
                target = f"{f['key']} = {f['target']:g}"
                meas += f"; fit x {f['factor']:.3g} in {len(f['steps'])} runs" + ("" if f["converged"] else " (NOT converged)")
            lines.append(f"| {soil} | {test} | {target} | {meas} | {bond} | {r['wall_s']:.0f} s |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--only", default=",".join(SOILS))
    ap.add_argument("--tests", default=",".join(TESTS))
    ap.add_argument("--agri", default=os.path.join(SRC, "_build", "devel", "lib", "agri_machine_stack", "agri"))
    a = ap.parse_args()
    soils = [s for s in a.only.split(",") if s]
    tests = [t for t in a.tests.split(",") if t]
    for s in soils:
        if s not in SOILS:
            sys.exit(f"--only: unknown soil {s} (one of {', '.join(SOILS)})")
    for t in tests:
        if t not in TESTS:
            sys.exit(f"--tests: unknown test {t} (one of {', '.join(TESTS)})")
    if not os.access(a.agri, os.X_OK):
        sys.exit(f"--agri {a.agri}: not an executable (build with scripts/setup first)")
    store = os.path.join(HERE, "soil_calibration.json")
    results = json.load(open(store)) if os.path.exists(store) else {}
    for soil in soils:
        for test in tests:
            fit = FITS.get(soil)
            r = run(a.agri, soil, test, fit if fit and fit[0] == test else None)
            results.setdefault(soil, {})[test] = r
            with open(store, "w") as f:
                json.dump(results, f, indent=1)
    text = table(results)
    print(text)
    with open(README) as f:
        md = f.read()
    if START in md and END in md:
        md = md[:md.index(START) + len(START)] + "\n" + text + "\n" + md[md.index(END):]
        with open(README, "w") as f:
            f.write(md)
        print(f"[soil_calibration] table written into {README}")
    else:
        print(f"[soil_calibration] {README} has no {START} ... {END} markers: table not written")


if __name__ == "__main__":
    main()
