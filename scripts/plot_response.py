#!/usr/bin/env python3
"""Plots alpha(t) and h(t) of aeroelastic runs as an SVG, from their series.csv.

    scripts/plot_response.py RUN_DIR [RUN_DIR ...] --out docs/response.svg

Each RUN_DIR is the output of `aeroel run` on an "aeroelastic" case (series.csv with the
columns t, alpha_deg, h_over_c, ...; summary.json, optional, for the name, U*, the
classification and the growth rate). Two panels: alpha in degrees (nose up) and h/c
(positive down) against t in c/a_inf, one line per run. Standard library only.
"""
import argparse
import csv
import json
import os

COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"]


def load(run_dir):
    t, alpha, h = [], [], []
    with open(os.path.join(run_dir, "series.csv")) as f:
        for row in csv.DictReader(f):
            t.append(float(row["t"]))
            alpha.append(float(row["alpha_deg"]))
            h.append(float(row["h_over_c"]))
    label = os.path.basename(os.path.normpath(run_dir))
    summary_path = os.path.join(run_dir, "summary.json")
    if os.path.exists(summary_path):
        with open(summary_path) as f:
            s = json.load(f)
        label = s.get("name", label)
        if isinstance(s.get("u_star"), (int, float)):
            label += f"  U* = {s['u_star']:g}"
        if s.get("classification"):
            label += f"  {s['classification']}"
        if isinstance(s.get("growth_rate"), (int, float)):
            label += f", sigma = {s['growth_rate']:.3g}"
    return label, t, alpha, h


def nice_range(values):
    lo, hi = min(values), max(values)
    if hi - lo < 1e-12:
        lo, hi = lo - 1.0, hi + 1.0
    pad = 0.05 * (hi - lo)
    return lo - pad, hi + pad


def panel(x0, y0, w, h, ylabel, t_max, series):
    """series: [(color, t, y)]"""
    y_lo, y_hi = nice_range([v for _, _, ys in series for v in ys])
    out = [f'<g transform="translate({x0},{y0})">',
           f'<rect width="{w}" height="{h}" fill="none" stroke="#333"/>']

    def px(t):
        return w * t / t_max

    def py(v):
        return h * (y_hi - v) / (y_hi - y_lo)

    for k in range(5):
        v = y_lo + (y_hi - y_lo) * k / 4
        out.append(f'<line x1="0" y1="{py(v):.1f}" x2="{w}" y2="{py(v):.1f}" stroke="#eee"/>')
        out.append(f'<text x="-4" y="{py(v) + 4:.1f}" text-anchor="end" font-size="10">{v:.3g}</text>')
        t = t_max * k / 4
        out.append(f'<text x="{px(t):.1f}" y="{h + 14}" text-anchor="middle" font-size="10">{t:.4g}</text>')
    if y_lo < 0 < y_hi:
        out.append(f'<line x1="0" y1="{py(0):.1f}" x2="{w}" y2="{py(0):.1f}" stroke="#999"/>')
    out.append(f'<text x="-46" y="{h / 2}" font-size="11" text-anchor="middle" '
               f'transform="rotate(-90 -46 {h / 2})">{ylabel}</text>')
    out.append(f'<text x="{w / 2}" y="{h + 30}" text-anchor="middle" font-size="11">t (c/a_inf)</text>')
    for color, t, ys in series:
        step = max(1, len(t) // 2000)  # keep the SVG small
        pts = " ".join(f"{px(t[i]):.1f},{py(ys[i]):.1f}" for i in range(0, len(t), step))
        out.append(f'<polyline fill="none" stroke="{color}" stroke-width="1.2" points="{pts}"/>')
    out.append("</g>")
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    runs = [load(r) for r in args.runs]
    t_max = max((max(t) for _, t, _, _ in runs if t), default=1.0) or 1.0
    w, h, left, top = 520, 200, 80, 40
    legend = 18 * len(runs)
    width, height = left + w + 30, top + 2 * (h + 60) + legend
    colors = [COLORS[i % len(COLORS)] for i in range(len(runs))]
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'font-family="sans-serif">',
           f'<rect width="{width}" height="{height}" fill="white"/>',
           f'<text x="{left + w / 2}" y="22" text-anchor="middle" font-size="14">'
           f'Typical-section response</text>']
    svg += panel(left, top, w, h, "alpha (deg)", t_max,
                 [(c, t, a) for c, (_, t, a, _) in zip(colors, runs)])
    svg += panel(left, top + h + 60, w, h, "h/c (positive down)", t_max,
                 [(c, t, hh) for c, (_, t, _, hh) in zip(colors, runs)])
    y = top + 2 * (h + 60) + 4
    for c, (label, *_) in zip(colors, runs):
        text = label.replace("&", "&amp;").replace("<", "&lt;")
        svg.append(f'<line x1="{left}" y1="{y - 4}" x2="{left + 24}" y2="{y - 4}" stroke="{c}" '
                   f'stroke-width="2"/>')
        svg.append(f'<text x="{left + 30}" y="{y}" font-size="11">{text}</text>')
        y += 18
    svg.append("</svg>")
    with open(args.out, "w") as f:
        f.write("\n".join(svg) + "\n")


if __name__ == "__main__":
    main()
