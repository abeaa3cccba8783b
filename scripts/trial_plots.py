#!/usr/bin/python3
"""PNG plots of a field-trial report (written by field_trial_report_node):
spacing histogram with divisions I-V, indices along the pass, singulation per row.

usage: trial_plots.py REPORT_DIR
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    d = sys.argv[1]
    with open(os.path.join(d, "plot_data.json")) as fh:
        data = json.load(fh)
    rows = data["rows"]
    # The rows' histograms (counted by the report, in bins of Xr) summed over the planter.
    counts, edges, outside = None, None, 0
    for r in rows.values():
        h = r["histogram_xr"]
        if counts is None:
            counts = [0] * len(h["counts"])
            edges = [i * h["bin"] for i in range(len(h["counts"]) + 1)]
        counts = [a + b for a, b in zip(counts, h["counts"])]
        outside += h["outside"]
    total = sum(r["count"] for r in rows.values())

    fig, ax = plt.subplots(figsize=(7, 4))
    if total:
        ax.stairs(counts, edges, fill=True, color="tab:green", edgecolor="k", lw=0.3)
    for edge, label in ((0.5, "I | II"), (1.5, "II | III"), (2.5, "III | IV"), (3.5, "IV | V")):
        ax.axvline(edge, color="tab:red", ls="--", lw=1)
        ax.text(edge, ax.get_ylim()[1] * 0.95, label, rotation=90, va="top", ha="right", fontsize=8)
    ax.set_xlabel("spacing / theoretical spacing Xr")
    ax.set_ylabel("spacings")
    more = f", {outside} beyond {edges[-1]:g} Xr" if outside else ""
    ax.set_title(f"Seed spacing, all rows ({total} spacings{more})")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "spacing_histogram.png"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4))
    along = [a for a in data["along"] if a["count"] > 0]
    if along:
        t0 = along[0]["t"]
        ts = [a["t"] - t0 for a in along]
        for key, colour in (("qualified", "tab:green"), ("multiple", "tab:blue"), ("miss", "tab:red")):
            ax.plot(ts, [a[key] for a in along], label=f"{key} index", color=colour)
    ax.set_xlabel("time in the pass (s)")
    ax.set_ylabel("% over the rolling window")
    ax.set_title("Indices along the pass")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "indices_along_pass.png"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4))
    names = list(rows.keys())
    ax.bar([f"{n}\n{rows[n]['crop']}" for n in names], [rows[n]["singulation_percent"] or 0 for n in names], color="tab:olive")
    ax.set_ylim(0, 100)
    ax.set_ylabel("singulation (%)")
    ax.set_title("Singulation per row")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "singulation_per_row.png"), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
