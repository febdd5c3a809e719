#!/usr/bin/env python3
"""Plots the growth rate sigma of each run of a flutter search against U*, as an SVG.

    scripts/plot_flutter.py RUNS.csv [RUNS.csv ...] --out docs/flutter.svg [--theodorsen U]

Each RUNS.csv has the columns u_star, growth_rate (sigma of the alpha envelope, per unit t in
c/a_inf), classification (damped, limit_cycle, divergent), and optionally mach and
hit_alpha_limit (1 when the run stopped at the alpha limit: its sigma is the mean growth
from release, drawn hollow). One colour per file (per Mach number); the flutter speed is where
sigma crosses zero. Standard library only.
"""
import argparse
import csv
import os

COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd"]


def load(path):
    rows = []
    with open(path) as f:
        for r in csv.DictReader(f):
            rows.append((float(r["u_star"]), float(r["growth_rate"]), r.get("classification", ""),
                         r.get("hit_alpha_limit", "0") in ("1", "true"), r.get("mach", "")))
    rows.sort()
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--out", required=True)
    ap.add_argument("--theodorsen", type=float, help="incompressible flutter U* to mark")
    args = ap.parse_args()
    sets = [(p, load(p)) for p in args.runs]
    all_u = [u for _, rows in sets for u, *_ in rows] + ([args.theodorsen] if args.theodorsen else [])
    all_s = [s for _, rows in sets for _, s, *_ in rows] + [0.0]
    u_lo, u_hi = min(all_u) - 0.2, max(all_u) + 0.2
    s_lo, s_hi = min(all_s) * 1.15, max(all_s) * 1.15
    W, H, L, T = 560, 340, 70, 30
    w, h = W - L - 20, H - T - 50

    def px(u):
        return L + w * (u - u_lo) / (u_hi - u_lo)

    def py(s):
        return T + h * (s_hi - s) / (s_hi - s_lo)

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif">',
           f'<rect x="{L}" y="{T}" width="{w}" height="{h}" fill="none" stroke="#333"/>',
           f'<line x1="{L}" y1="{py(0):.1f}" x2="{L + w}" y2="{py(0):.1f}" stroke="#888" stroke-dasharray="4,3"/>',
           f'<text x="{L + w / 2}" y="{H - 10}" text-anchor="middle" font-size="12">U* = U / (b omega_alpha)</text>',
           f'<text x="16" y="{T + h / 2}" text-anchor="middle" font-size="12" '
           f'transform="rotate(-90 16 {T + h / 2})">sigma (per unit t, c/a_inf)</text>',
           f'<text x="{L + w / 2}" y="18" text-anchor="middle" font-size="13">Flutter search: growth rate of the alpha envelope</text>']
    for k in range(6):
        u = u_lo + (u_hi - u_lo) * k / 5
        out.append(f'<text x="{px(u):.1f}" y="{T + h + 14}" text-anchor="middle" font-size="10">{u:.2f}</text>')
        s = s_lo + (s_hi - s_lo) * k / 5
        out.append(f'<text x="{L - 4}" y="{py(s) + 4:.1f}" text-anchor="end" font-size="10">{s:.3f}</text>')
    if args.theodorsen:
        x = px(args.theodorsen)
        out.append(f'<line x1="{x:.1f}" y1="{T}" x2="{x:.1f}" y2="{T + h}" stroke="#2ca02c" stroke-dasharray="2,2"/>')
        out.append(f'<text x="{x + 4:.1f}" y="{T + 12}" font-size="10" fill="#2ca02c">Theodorsen, incompressible: {args.theodorsen:.2f}</text>')
    for n, (path, rows) in enumerate(sets):
        color = COLORS[n % len(COLORS)]
        pts = " ".join(f"{px(u):.1f},{py(s):.1f}" for u, s, *_ in rows)
        out.append(f'<polyline fill="none" stroke="{color}" stroke-width="1" points="{pts}"/>')
        for u, s, cls, limit, mach in rows:
            fill = "none" if limit else color
            out.append(f'<circle cx="{px(u):.1f}" cy="{py(s):.1f}" r="4" fill="{fill}" stroke="{color}">'
                       f'<title>U* {u:.4f}: {cls}, sigma {s:.5f}</title></circle>')
        label = f"M = {rows[0][4]}" if rows and rows[0][4] else os.path.basename(path)
        out.append(f'<text x="{L + 8}" y="{T + 16 + 14 * n}" font-size="11" fill="{color}">{label}</text>')
    out.append(f'<text x="{L + w - 4}" y="{T + h - 6}" text-anchor="end" font-size="10">hollow: stopped at the alpha limit</text>')
    out.append("</svg>")
    with open(args.out, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
