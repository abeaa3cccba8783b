#!/usr/bin/python3
"""Contour plots of a fitted response surface for every pair of factors (the others held at
the centre of the fitted region). Called by `agri doe fit --plots DIR`.

usage: doe_plots.py MODEL.json OUTDIR
"""
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def term_value(name, factors, values):
    if name == "intercept":
        return np.ones_like(next(iter(values.values())))
    out = None
    for part in name.split("*"):
        m = re.fullmatch(r"(.+?)(?:\^(\d+))?", part)
        base, power = m.group(1), int(m.group(2) or 1)
        if base not in factors:
            sys.exit(f"term {name!r} names an unknown factor {base!r}")
        v = values[base] ** power
        out = v if out is None else out * v
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as fh:
        model = json.load(fh)
    out = sys.argv[2]
    os.makedirs(out, exist_ok=True)
    factors = model["factors"]
    lo, hi = model["region_lo"], model["region_hi"]
    centre = {f: 0.5 * (a + b) for f, a, b in zip(factors, lo, hi)}
    for i in range(len(factors)):
        for j in range(i + 1, len(factors)):
            gx = np.linspace(lo[i], hi[i], 81)
            gy = np.linspace(lo[j], hi[j], 81)
            X, Y = np.meshgrid(gx, gy)
            values = {f: np.full_like(X, centre[f]) for f in factors}
            values[factors[i]], values[factors[j]] = X, Y
            Z = sum(c * term_value(t, factors, values) for t, c in model["coefficients"].items())
            fig, ax = plt.subplots(figsize=(5.5, 4.5))
            cs = ax.contourf(X, Y, Z, levels=14, cmap="viridis")
            ax.contour(X, Y, Z, levels=14, colors="k", linewidths=0.4)
            fig.colorbar(cs, ax=ax, label=model["response"])
            ax.set_xlabel(factors[i])
            ax.set_ylabel(factors[j])
            others = ", ".join(f"{f} = {centre[f]:.3g}" for f in factors if f not in (factors[i], factors[j]))
            ax.set_title(f"{model['response']} ({others})" if others else model["response"], fontsize=9)
            fig.tight_layout()
            path = os.path.join(out, f"{model['response']}_{factors[i]}_{factors[j]}.png")
            fig.savefig(path, dpi=110)
            plt.close(fig)
            print(f"wrote {path}")


if __name__ == "__main__":
    main()
