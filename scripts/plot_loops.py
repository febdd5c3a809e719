#!/usr/bin/python3
"""Plots the C_l-alpha and C_m-alpha loops of moving-airfoil runs, from their series.csv.

    scripts/plot_loops.py RUN_DIR [RUN_DIR ...] [--experiment FILE] [--out FILE]

Each RUN_DIR is the output directory of a flow run with a harmonic motion (`aeroel run
--preset agard-ct3 --out out/ct3`): series.csv (t,alpha_deg,h_over_c,cl,cd,cm, one row per
physical step) and summary.json (steps_per_cycle). The last cycle is drawn, closed, with an
arrow giving its direction; a run without cycles (ramp, constant-speed plunge) is drawn
whole. One figure per run, RUN_DIR/loops.svg unless --out names it (one run only; its
extension, .svg, .png or .pdf, chooses the format).

--experiment FILE overlays measured points: a CSV with `#` comment lines and the columns
alpha_deg, CL, CM, such as ../shared/data/landon_ct3_M0.6_clcm_vs_alpha.csv (Landon,
AGARD-R-702, case CT3; C_M about the quarter chord). That file does not state the sign of
C_M; read as positive nose up, our convention (method notes sec. 2), its loop turns the same
way as the computed one (higher on the down stroke), so the points are drawn as given;
--experiment-cm-sign -1 flips them. The points are numbered in the file's order.

Drawn by aeroel.plots (matplotlib).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "clients", "python"))
from aeroel import outputs, plots  # noqa: E402


def describe(summary, case, rows_label):
    parts = [summary.get("name") or case.get("name") or "run"]
    mach = summary.get("mach") or case.get("flow", {}).get("mach")
    motion = case.get("motion", {})
    if mach is not None:
        parts.append(f"$M$ = {mach:g}")
    if motion.get("type") == "pitch":
        parts.append(rf"$\alpha$ = {motion['alpha_mean_deg']:g} + {motion['alpha_amplitude_deg']:g} "
                     rf"sin($\varpi t$) deg, $k$ = {motion['reduced_frequency']:g}, "
                     f"pivot x/c = {motion['pivot_x']:g}")
    elif "reduced_frequency" in motion:
        parts.append(f"$k$ = {motion['reduced_frequency']:g}")
    parts.append(rows_label)
    return ", ".join(parts)


def plot(run_dir, out_path, experiment, experiment_label):
    summary, case, cycle, harmonic = outputs.loop(run_dir)
    rows_label = "last cycle" if harmonic else "whole run"
    figure = plots.loops(describe(summary, case, rows_label), cycle,
                         f"Euler ({rows_label}, {len(cycle.alpha_deg)} rows)", experiment,
                         experiment_label)
    return plots.save(figure, out_path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", help="output directories of flow runs")
    parser.add_argument("--experiment", help="CSV of measured alpha_deg, CL, CM to overlay")
    parser.add_argument("--experiment-cm-sign", type=float, default=1.0, choices=(1.0, -1.0),
                        help="multiply the measured CM by this (default 1: positive nose up)")
    parser.add_argument("--out", help="the figure to write (one run only); default RUN_DIR/loops.svg")
    args = parser.parse_args()
    if args.out and len(args.runs) != 1:
        parser.error("--out names the figure of one run; give one RUN_DIR or leave --out out")
    experiment, experiment_label = None, ""
    if args.experiment:
        experiment = outputs.measured_loop(args.experiment, args.experiment_cm_sign)
        experiment_label = f"experiment ({os.path.basename(args.experiment)}), in file order"
    for run in args.runs:
        print(plot(run, args.out or os.path.join(run, "loops.svg"), experiment, experiment_label))


if __name__ == "__main__":
    main()
