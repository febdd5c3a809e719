#!/usr/bin/env python3
"""Plots the energy balance error of structure runs as an SVG, from their series.csv.

    scripts/plot_energy.py RUN_DIR [RUN_DIR ...] --out docs/energy.svg

Each RUN_DIR is an `aeroel run` output directory (series.csv and summary.json). One panel
per case name, one line per integrator: |E(t) - E(0) - W_ext(t)| / max E on a log axis,
where max E is the summary's energy scale (largest kinetic + strain + |gravity| energy).
Standard library only, so it runs wherever the project builds.
"""
import argparse
import csv
import json
import math
import os

COLORS = {"icec": "#1f77b4", "trapezoidal": "#d62728"}
FLOOR = 1e-17  # where exact zeros are drawn on the log axis


def load(run_dir):
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    scale = summary["energy"]["scale_J"] or 1.0
    t, err = [], []
    with open(os.path.join(run_dir, "series.csv")) as f:
        for row in csv.DictReader(f):
            t.append(float(row["t_s"]))
            e = abs(float(row["energy_error_J"])) / scale
            err.append(e if math.isfinite(e) else 1e6)
    return summary["name"], summary["integrator"], t, err


def panel(x0, y0, w, h, title, lines, y_lo=-16, y_hi=2):
    out = [f'<g transform="translate({x0},{y0})">',
           f'<rect width="{w}" height="{h}" fill="none" stroke="#333"/>',
           f'<text x="{w / 2}" y="-8" text-anchor="middle" font-size="14">{title}</text>']
    t_max = max(max(t) for _, t, _ in lines) or 1.0

    def px(t):
        return w * t / t_max

    def py(v):
        lv = math.log10(max(v, FLOOR))
        lv = min(max(lv, y_lo), y_hi)
        return h * (y_hi - lv) / (y_hi - y_lo)

    for decade in range(y_lo, y_hi + 1, 2):
        y = py(10.0 ** decade)
        out.append(f'<line x1="0" y1="{y:.1f}" x2="{w}" y2="{y:.1f}" stroke="#ddd"/>')
        out.append(f'<text x="-4" y="{y + 4:.1f}" text-anchor="end" font-size="10">1e{decade}</text>')
    for k in range(5):
        t = t_max * k / 4
        out.append(f'<text x="{px(t):.1f}" y="{h + 14}" text-anchor="middle" font-size="10">{t:g}</text>')
    out.append(f'<text x="{w / 2}" y="{h + 30}" text-anchor="middle" font-size="11">t (s)</text>')
    for integrator, t, err in lines:
        step = max(1, len(t) // 1500)  # keep the SVG small
        pts = " ".join(f"{px(t[i]):.1f},{py(err[i]):.1f}" for i in range(0, len(t), step))
        out.append(f'<polyline fill="none" stroke="{COLORS.get(integrator, "#000")}" '
                   f'stroke-width="1.2" points="{pts}"/>')
    out.append("</g>")
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    cases = {}
    for run in args.runs:
        name, integrator, t, err = load(run)
        cases.setdefault(name, []).append((integrator, t, err))
    w, h, margin = 300, 220, 60
    width = margin + len(cases) * (w + margin)
    height = h + 120
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'font-family="sans-serif">',
           f'<rect width="{width}" height="{height}" fill="white"/>',
           f'<text x="12" y="{40 + h / 2}" font-size="11" transform="rotate(-90 12 {40 + h / 2})" '
           f'text-anchor="middle">|E - E0 - W| / max E</text>']
    for i, (name, lines) in enumerate(sorted(cases.items())):
        svg += panel(margin + i * (w + margin), 40, w, h, name, lines)
    legend_y = h + 100
    for j, (integrator, color) in enumerate(COLORS.items()):
        x = margin + j * 160
        svg.append(f'<line x1="{x}" y1="{legend_y}" x2="{x + 30}" y2="{legend_y}" stroke="{color}" stroke-width="2"/>')
        svg.append(f'<text x="{x + 36}" y="{legend_y + 4}" font-size="12">{integrator}</text>')
    svg.append("</svg>")
    with open(args.out, "w") as f:
        f.write("\n".join(svg) + "\n")


if __name__ == "__main__":
    main()
