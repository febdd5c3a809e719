#!/usr/bin/python3
"""Plots the energy balance error of structure runs, from their series.csv.

    scripts/plot_energy.py RUN_DIR [RUN_DIR ...] --out docs/energy.svg

Each RUN_DIR is an `aeroel run` output directory (series.csv and summary.json). One panel
per case name, one line per integrator: |E(t) - E(0) - W_ext(t)| / max E on a log axis,
where max E is the summary's energy scale (largest kinetic + strain + |gravity| energy).
Drawn by aeroel.plots (matplotlib); --out's extension (.svg, .png, .pdf) chooses the format.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "clients", "python"))
from aeroel import outputs, plots  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    plots.save(plots.energy([outputs.energy_history(r) for r in args.runs]), args.out)


if __name__ == "__main__":
    main()
