#!/usr/bin/python3
"""Compares two field-trial reports (report.json) figure for figure: the rows, planter and
seedbed sections, every number and null. Prints the differences and exits 1 when there are
any, 0 when all figures are equal.

usage: report_compare.py A/report.json B/report.json
"""
import json
import sys

SECTIONS = ("rows", "planter", "seedbed")


def numbers(x, path=""):
    """(path, value) of every number and null under x."""
    if isinstance(x, dict):
        for k, v in x.items():
            yield from numbers(v, f"{path}.{k}")
    elif isinstance(x, list):
        for i, v in enumerate(x):
            yield from numbers(v, f"{path}[{i}]")
    elif isinstance(x, (int, float)) or x is None:
        yield path, x


def figures(report):
    return {f"{s}{k}": v for s in SECTIONS for k, v in numbers(report.get(s, {}))}


def differences(a, b):
    """Lines naming each figure that differs (relative 1e-9), or is in one report only."""
    fa, fb = figures(a), figures(b)
    out = []
    for k in sorted(set(fa) | set(fb)):
        if k not in fa or k not in fb:
            out.append(f"{k}: only in the {'first' if k in fa else 'second'} report")
            continue
        x, y = fa[k], fb[k]
        if (x is None) != (y is None) or (x is not None and abs(x - y) > 1e-9 * max(1, abs(y))):
            out.append(f"{k}: {x} against {y}")
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    a, b = (json.load(open(p)) for p in sys.argv[1:3])
    d = differences(a, b)
    for line in d:
        print(line)
    print(f"{len(figures(a)) - len(d)} of {len(figures(a))} figures equal")
    sys.exit(1 if d else 0)


if __name__ == "__main__":
    main()
