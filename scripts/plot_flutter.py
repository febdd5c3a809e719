#!/usr/bin/python3
"""Plots the growth rate sigma of each run of a flutter search against U*.

    scripts/plot_flutter.py RUNS.csv [RUNS.csv ...] --out docs/flutter.svg [--theodorsen U]

Each RUNS.csv has the columns u_star, growth_rate (sigma of the alpha envelope, per unit t in
c/a_inf), classification (damped, limit_cycle, divergent), and optionally mach and
hit_alpha_limit (1 when the run stopped at the alpha limit: its sigma is the mean growth
from release, drawn hollow). One colour per file (per Mach number); the flutter speed is where
sigma crosses zero. Drawn by aeroel.plots (matplotlib); --out's extension (.svg, .png, .pdf)
chooses the format.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "clients", "python"))
from aeroel import outputs, plots  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--out", required=True)
    ap.add_argument("--theodorsen", type=float, help="incompressible flutter U* to mark")
    args = ap.parse_args()
    plots.save(plots.flutter([outputs.flutter_runs(p) for p in args.runs], args.theodorsen),
               args.out)


if __name__ == "__main__":
    main()
