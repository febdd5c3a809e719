#!/usr/bin/python3
"""Plots a flutter boundary, the flutter speed index V_f against Mach.

    scripts/plot_boundary.py DIR [--out boundary.svg]

DIR is the output of a flutter_boundary case: boundary.csv (mach, flutter_speed_index,
u_star, frequency_ratio, branch; one row per crossing of the growth rate sigma), runs.csv
(every run: mach, u_star, growth_rate, ...) and summary.json (mu, for V_f = U* / sqrt(mu),
and the dip). The lowest crossing at each Mach number is joined by a line; higher branches
(where the section turns stable again, then unstable again) are drawn as open diamonds.
Every run is marked at its (M, V_f): filled red where sigma > 0 (growing), open blue where
it decays. The dip (the lowest V_f) is labelled. Drawn by aeroel.plots (matplotlib);
--out's extension (.svg, .png, .pdf) chooses the format.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "clients", "python"))
from aeroel import outputs, plots  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir")
    ap.add_argument("--out", help="the figure to write (default DIR/boundary.svg)")
    args = ap.parse_args()
    b = outputs.boundary(args.dir)
    if not b.runs and not b.crossings:
        raise SystemExit(f"{args.dir}: no runs to plot")
    path = plots.save(plots.boundary(b), args.out or os.path.join(args.dir, "boundary.svg"))
    print(f"wrote {path}: {len(b.crossings)} crossings, {len(b.runs)} runs")


if __name__ == "__main__":
    main()
