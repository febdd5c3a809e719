#!/usr/bin/python3
"""Plots alpha(t) and h(t) of aeroelastic runs, from their series.csv.

    scripts/plot_response.py RUN_DIR [RUN_DIR ...] --out docs/response.svg

Each RUN_DIR is the output of `aeroel run` on an "aeroelastic" case (series.csv with the
columns t, alpha_deg, h_over_c, ...; summary.json, optional, for the name, U*, the
classification and the growth rate). Two panels: alpha in degrees (nose up) and h/c
(positive down) against t in c/a_inf, one line per run. Drawn by aeroel.plots (matplotlib);
--out's extension (.svg, .png, .pdf) chooses the format.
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
    plots.save(plots.response([outputs.response(r) for r in args.runs]), args.out)


if __name__ == "__main__":
    main()
