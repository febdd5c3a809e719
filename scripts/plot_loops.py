#!/usr/bin/env python3
"""Plots the C_l-alpha and C_m-alpha loops of moving-airfoil runs as SVG, from their series.csv.

    scripts/plot_loops.py RUN_DIR [RUN_DIR ...] [--experiment FILE] [--out FILE]

Each RUN_DIR is the output directory of a flow run with a harmonic motion (`aeroel run
--preset agard-ct3 --out out/ct3`): series.csv (t,alpha_deg,h_over_c,cl,cd,cm, one row per
physical step) and summary.json (steps_per_cycle). The last cycle is drawn, closed, with an
arrow giving its direction; a run without cycles (ramp, constant-speed plunge) is drawn
whole. One SVG per run, RUN_DIR/loops.svg unless --out names it (one run only).

--experiment FILE overlays measured points: a CSV with `#` comment lines and the columns
alpha_deg, CL, CM, such as ../shared/data/landon_ct3_M0.6_clcm_vs_alpha.csv (Landon,
AGARD-R-702, case CT3; C_M about the quarter chord). That file does not state the sign of
C_M; read as positive nose up, our convention (method notes sec. 2), its loop turns the same
way as the computed one (higher on the down stroke), so the points are drawn as given;
--experiment-cm-sign -1 flips them. The points are numbered in the file's order.

Standard library only, so it runs wherever the project builds.
"""
import argparse
import csv
import json
import math
import os

RUN_COLOR = "#1f77b4"
EXPERIMENT_COLOR = "#d62728"


def load_run(run_dir):
    with open(os.path.join(run_dir, "series.csv")) as f:
        rows = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
    summary = {}
    summary_path = os.path.join(run_dir, "summary.json")
    if os.path.exists(summary_path):
        with open(summary_path) as f:
            summary = json.load(f)
    case = {}
    case_path = os.path.join(run_dir, "case.json")
    if os.path.exists(case_path):
        with open(case_path) as f:
            case = json.load(f)
    per_cycle = summary.get("steps_per_cycle") or case.get("motion", {}).get("steps_per_cycle")
    cycle = rows
    if per_cycle and len(rows) > per_cycle:
        cycle = rows[-(per_cycle + 1):]  # N steps and the row that closes the loop
    return summary, case, cycle


def load_experiment(path, cm_sign):
    points = []
    with open(path) as f:
        lines = [line for line in f if line.strip() and not line.lstrip().startswith("#")]
    for row in csv.DictReader(lines):
        points.append((float(row["alpha_deg"]), float(row["CL"]), cm_sign * float(row["CM"])))
    return points


def nice_ticks(lo, hi, count=5):
    """Round tick values covering [lo, hi], and the widened range."""
    if hi <= lo:
        lo, hi = lo - 0.5, hi + 0.5
    raw = (hi - lo) / count
    magnitude = 10.0 ** math.floor(math.log10(raw))
    step = next(m * magnitude for m in (1, 2, 2.5, 5, 10) if m * magnitude >= raw)
    first = math.floor(lo / step) * step
    last = math.ceil(hi / step) * step
    ticks = []
    value = first
    while value <= last + step * 1e-9:
        ticks.append(0.0 if abs(value) < step * 1e-9 else value)
        value += step
    return ticks, first, last


def label(value):
    return f"{value:.6g}"


def panel(x0, y0, w, h, title, y_name, computed, measured):
    """One loop: computed [(alpha, y)] as a closed line, measured [(alpha, y)] as points."""
    xs = [a for a, _ in computed] + [a for a, _ in measured]
    ys = [v for _, v in computed] + [v for _, v in measured]
    x_ticks, x_lo, x_hi = nice_ticks(min(xs), max(xs))
    y_ticks, y_lo, y_hi = nice_ticks(min(ys), max(ys))

    def px(a):
        return w * (a - x_lo) / (x_hi - x_lo)

    def py(v):
        return h * (y_hi - v) / (y_hi - y_lo)

    out = [f'<g transform="translate({x0},{y0})">',
           f'<text x="{w / 2}" y="-10" text-anchor="middle" font-size="14">{title}</text>']
    for t in x_ticks:
        out.append(f'<line x1="{px(t):.1f}" y1="0" x2="{px(t):.1f}" y2="{h}" stroke="#e3e3e3"/>')
        out.append(f'<text x="{px(t):.1f}" y="{h + 15}" text-anchor="middle" font-size="10">'
                   f'{label(t)}</text>')
    for t in y_ticks:
        out.append(f'<line x1="0" y1="{py(t):.1f}" x2="{w}" y2="{py(t):.1f}" stroke="#e3e3e3"/>')
        out.append(f'<text x="-5" y="{py(t) + 3.5:.1f}" text-anchor="end" font-size="10">'
                   f'{label(t)}</text>')
    out.append(f'<rect width="{w}" height="{h}" fill="none" stroke="#333"/>')
    out.append(f'<text x="{w / 2}" y="{h + 34}" text-anchor="middle" font-size="12">'
               f'alpha (deg)</text>')
    out.append(f'<text x="-48" y="{h / 2}" text-anchor="middle" font-size="12" '
               f'transform="rotate(-90 -48 {h / 2})">{y_name}</text>')
    if computed:
        pts = " ".join(f"{px(a):.1f},{py(v):.1f}" for a, v in computed)
        out.append(f'<polyline fill="none" stroke="{RUN_COLOR}" stroke-width="1.6" points="{pts}"/>')
        # The direction of travel, an eighth of the way round.
        i = len(computed) // 8
        if 0 < i < len(computed) - 1:
            (a0, v0), (a1, v1) = computed[i - 1], computed[i + 1]
            angle = math.degrees(math.atan2(py(v1) - py(v0), px(a1) - px(a0)))
            out.append(f'<path d="M -7 -4 L 3 0 L -7 4 z" fill="{RUN_COLOR}" '
                       f'transform="translate({px(computed[i][0]):.1f},{py(computed[i][1]):.1f}) '
                       f'rotate({angle:.1f})"/>')
    for n, (a, v) in enumerate(measured, start=1):
        out.append(f'<circle cx="{px(a):.1f}" cy="{py(v):.1f}" r="4" fill="white" '
                   f'stroke="{EXPERIMENT_COLOR}" stroke-width="1.6"/>')
        out.append(f'<text x="{px(a) + 6:.1f}" y="{py(v) - 5:.1f}" font-size="9" '
                   f'fill="{EXPERIMENT_COLOR}">{n}</text>')
    out.append("</g>")
    return out


def describe(summary, case, cycle, rows_label):
    name = summary.get("name") or case.get("name") or "run"
    mach = summary.get("mach") or case.get("flow", {}).get("mach")
    motion = case.get("motion", {})
    parts = [name]
    if mach is not None:
        parts.append(f"M = {mach:g}")
    if motion.get("type") == "pitch":
        parts.append(f"alpha = {motion['alpha_mean_deg']:g} + {motion['alpha_amplitude_deg']:g} "
                     f"sin(varpi t) deg, k = {motion['reduced_frequency']:g}, "
                     f"pivot x/c = {motion['pivot_x']:g}")
    elif "reduced_frequency" in motion:
        parts.append(f"k = {motion['reduced_frequency']:g}")
    parts.append(rows_label)
    return ", ".join(parts)


def plot(run_dir, out_path, experiment, experiment_label):
    summary, case, cycle = load_run(run_dir)
    harmonic = summary.get("steps_per_cycle") or case.get("motion", {}).get("steps_per_cycle")
    rows_label = "last cycle" if harmonic else "whole run"
    cl = [(r["alpha_deg"], r["cl"]) for r in cycle]
    cm = [(r["alpha_deg"], r["cm"]) for r in cycle]
    exp_cl = [(a, c) for a, c, _ in experiment]
    exp_cm = [(a, m) for a, _, m in experiment]
    w, h, left, gap, top = 360, 280, 70, 90, 70
    width = left + 2 * w + gap + 30
    height = top + h + 100
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'font-family="sans-serif">',
           f'<rect width="{width}" height="{height}" fill="white"/>',
           f'<text x="{width / 2}" y="24" text-anchor="middle" font-size="13">'
           f'{describe(summary, case, cycle, rows_label)}</text>']
    svg += panel(left, top, w, h, "C_l against alpha", "C_l", cl, exp_cl)
    svg += panel(left + w + gap, top, w, h, "C_m against alpha", "C_m (nose up)", cm, exp_cm)
    legend_y = top + h + 70
    svg.append(f'<line x1="{left}" y1="{legend_y}" x2="{left + 30}" y2="{legend_y}" '
               f'stroke="{RUN_COLOR}" stroke-width="2"/>')
    svg.append(f'<text x="{left + 36}" y="{legend_y + 4}" font-size="12">Euler ({rows_label}, '
               f'{len(cycle)} rows)</text>')
    if experiment:
        x = left + 300
        svg.append(f'<circle cx="{x + 15}" cy="{legend_y}" r="4" fill="white" '
                   f'stroke="{EXPERIMENT_COLOR}" stroke-width="1.6"/>')
        svg.append(f'<text x="{x + 36}" y="{legend_y + 4}" font-size="12">{experiment_label}'
                   f'</text>')
    svg.append("</svg>")
    with open(out_path, "w") as f:
        f.write("\n".join(svg) + "\n")
    return out_path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", help="output directories of flow runs")
    parser.add_argument("--experiment", help="CSV of measured alpha_deg, CL, CM to overlay")
    parser.add_argument("--experiment-cm-sign", type=float, default=1.0, choices=(1.0, -1.0),
                        help="multiply the measured CM by this (default 1: positive nose up)")
    parser.add_argument("--out", help="the SVG to write (one run only); default RUN_DIR/loops.svg")
    args = parser.parse_args()
    if args.out and len(args.runs) != 1:
        parser.error("--out names the SVG of one run; give one RUN_DIR or leave --out out")
    experiment = load_experiment(args.experiment, args.experiment_cm_sign) if args.experiment else []
    experiment_label = ""
    if args.experiment:
        experiment_label = f"experiment ({os.path.basename(args.experiment)}), in file order"
    for run in args.runs:
        print(plot(run, args.out or os.path.join(run, "loops.svg"), experiment, experiment_label))


if __name__ == "__main__":
    main()
