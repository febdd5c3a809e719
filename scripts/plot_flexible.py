#!/usr/bin/env python3
"""Plots flexible-airfoil runs as SVG: deformed shapes, alpha phase plots, rigid vs flexible.

    scripts/plot_flexible.py shapes OUT --amplify A [--times t1,t2,...] --out FILE.svg
    scripts/plot_flexible.py phase OUT [OUT ...] --out FILE.svg
    scripts/plot_flexible.py compare RIGID_OUT FLEX_OUT --out FILE.svg
    scripts/plot_flexible.py normal OUT --out FILE.svg

Each OUT is the output directory of `aeroel run` on a flexible-airfoil case: series.csv
(t,alpha_deg,h_over_c,cl,cm,energy,work; t in c/a_inf, the dimensionless time t*; alpha
nose up, h/c positive down), summary.json (name, structure_type "flexible" or "rigid",
u_star; optional, the directory name stands in for a missing name) and, for flexible runs,
skin.csv (t,node,x,y,x_rigid,y_rigid: skin node positions in chords at snapshot times, nodes
in chain order from the trailing edge over the upper surface to the leading edge and back
under the lower surface, the chain closed; x_rigid,y_rigid is where the rigid-body motion
alone carries the node, so x - x_rigid is the elastic deformation; the first snapshot is
t = 0, the undeformed airfoil at its initial position).

shapes   the undeformed t = 0 shape (grey, dashed) and, at each requested time (the nearest
         snapshot; by default 4 snapshots spread evenly over the run, t = 0 excluded), the
         shape rigid + A * (current - rigid), closed, equal x and y scales.
phase    d alpha / dt* (central differences of series.csv, one-sided at the ends) against
         alpha, one curve per run (the circle marks the start).
compare  alpha(t*) of a rigid and a flexible run on the same axes.
normal   the mean outward normal elastic displacement of the upper and of the lower surface
         against t*: each node's displacement (x - x_rigid, y - y_rigid) projected on the
         outward normal of the t = 0 shape at that node (from its two neighbours, not
         rotated with the airfoil), averaged over the nodes of each surface. Upper / lower:
         nodes above / below the t = 0 chord line (trailing edge = node 0, leading edge =
         the node farthest from it), leaving out the nodes within 0.02 chord of either end
         of the chord; with the airfoil at alpha = 0 and the leading edge at x = 0 this is
         y > 0 / y < 0 with 0.02 <= x <= 0.98.

Standard library only.
"""
import argparse
import csv
import json
import math
import os
import sys
from xml.sax.saxutils import escape

COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2"]
MAX_POINTS = 2000  # polylines are thinned to about this many points to keep the SVG small


# ---------------------------------------------------------------------------- input

def load_series(run_dir):
    t, alpha = [], []
    with open(os.path.join(run_dir, "series.csv")) as f:
        for row in csv.DictReader(f):
            t.append(float(row["t"]))
            alpha.append(float(row["alpha_deg"]))
    if not t:
        sys.exit(f"{run_dir}/series.csv: no rows")
    return t, alpha


def load_summary(run_dir):
    """summary.json as a dict, with "name" always set (the directory name when missing)."""
    summary = {}
    path = os.path.join(run_dir, "summary.json")
    if os.path.exists(path):
        try:
            with open(path) as f:
                summary = json.load(f)
        except (OSError, ValueError) as e:
            print(f"warning: {path}: {e}", file=sys.stderr)
        if not isinstance(summary, dict):
            summary = {}
    if not isinstance(summary.get("name"), str) or not summary["name"]:
        summary["name"] = os.path.basename(os.path.normpath(run_dir))
    return summary


def u_star_of(summary):
    u = summary.get("u_star")
    return u if isinstance(u, (int, float)) and not isinstance(u, bool) else None


def load_skin(run_dir):
    """[(t, {node: (x, y, x_rigid, y_rigid)})] in file order, one entry per snapshot."""
    path = os.path.join(run_dir, "skin.csv")
    if not os.path.exists(path):
        sys.exit(f"{path}: not found (skin.csv is written by flexible runs only)")
    snapshots = []
    with open(path) as f:
        for row in csv.DictReader(f):
            t = float(row["t"])
            if not snapshots or snapshots[-1][0] != t:
                snapshots.append((t, {}))
            snapshots[-1][1][int(row["node"])] = (float(row["x"]), float(row["y"]),
                                                  float(row["x_rigid"]), float(row["y_rigid"]))
    if not snapshots:
        sys.exit(f"{path}: no rows")
    return snapshots


def chain(nodes):
    """The node indices of one snapshot in chain order."""
    return sorted(nodes)


# ---------------------------------------------------------------------------- drawing

def nice_range(values):
    lo, hi = min(values), max(values)
    if hi - lo < 1e-12 * max(1.0, abs(lo), abs(hi)):
        d = max(abs(lo) * 0.1, 1e-6) if lo else 1.0
        lo, hi = lo - d, hi + d
    pad = 0.05 * (hi - lo)
    return lo - pad, hi + pad


def ticks(lo, hi, n=5):
    """Round tick values inside [lo, hi] and their labels."""
    raw = (hi - lo) / n
    mag = 10 ** math.floor(math.log10(raw))
    for m in (1, 2, 2.5, 5, 10):
        step = m * mag
        if step >= raw:
            break
    k0, k1 = math.ceil(lo / step - 1e-9), math.floor(hi / step + 1e-9)
    decimals = max(0, -math.floor(math.log10(step) + 1e-9) + (1 if m == 2.5 else 0))
    out = []
    for k in range(k0, k1 + 1):
        v = k * step
        if step >= 1e-4 or v == 0:
            label = f"{v:.{decimals}f}"
        else:
            label = f"{v:.3g}"
        if label.startswith("-") and float(label) == 0:
            label = label[1:]
        out.append((v, label))
    return out


def thin(n):
    return max(1, n // MAX_POINTS)


def points(xs, ys, px, py, closed=False):
    idx = list(range(0, len(xs), thin(len(xs))))
    if idx and idx[-1] != len(xs) - 1:
        idx.append(len(xs) - 1)
    if closed and idx:
        idx.append(idx[0])
    return " ".join(f"{px(xs[i]):.1f},{py(ys[i]):.1f}" for i in idx)


def figure(title, xlabel, ylabel, curves, legend, x_range=None, y_range=None, w=490, h=300,
           zero_lines=True):
    """A single panel of curves.

    curves: [dict(x=, y=, color=, dash=None, width=1.2, closed=False, start_marker=False)]
    legend: [(color, dash, label)], drawn under the panel.
    x_range, y_range: (lo, hi) or None for the padded data range.
    """
    left, top, right = 80, 40, 30
    x_lo, x_hi = x_range or nice_range([v for c in curves for v in c["x"]])
    y_lo, y_hi = y_range or nice_range([v for c in curves for v in c["y"]])
    width = left + w + right
    height = top + h + 50 + 18 * len(legend) + 10

    def px(v):
        return left + w * (v - x_lo) / (x_hi - x_lo)

    def py(v):
        return top + h * (y_hi - v) / (y_hi - y_lo)

    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0f}" height="{height:.0f}" '
           f'font-family="sans-serif">',
           f'<rect width="{width:.0f}" height="{height:.0f}" fill="white"/>',
           f'<text x="{left + w / 2:.1f}" y="22" text-anchor="middle" font-size="14">'
           f'{escape(title)}</text>']
    for v, label in ticks(y_lo, y_hi):
        svg.append(f'<line x1="{left}" y1="{py(v):.1f}" x2="{left + w:.1f}" y2="{py(v):.1f}" '
                   f'stroke="#eee"/>')
        svg.append(f'<text x="{left - 4}" y="{py(v) + 4:.1f}" text-anchor="end" '
                   f'font-size="10">{label}</text>')
    for v, label in ticks(x_lo, x_hi):
        svg.append(f'<line x1="{px(v):.1f}" y1="{top}" x2="{px(v):.1f}" y2="{top + h:.1f}" '
                   f'stroke="#eee"/>')
        svg.append(f'<text x="{px(v):.1f}" y="{top + h + 14:.1f}" text-anchor="middle" '
                   f'font-size="10">{label}</text>')
    if zero_lines and y_lo < 0 < y_hi:
        svg.append(f'<line x1="{left}" y1="{py(0):.1f}" x2="{left + w:.1f}" y2="{py(0):.1f}" '
                   f'stroke="#999"/>')
    if zero_lines and x_lo < 0 < x_hi:
        svg.append(f'<line x1="{px(0):.1f}" y1="{top}" x2="{px(0):.1f}" y2="{top + h:.1f}" '
                   f'stroke="#999"/>')
    svg.append(f'<rect x="{left}" y="{top}" width="{w:.1f}" height="{h:.1f}" fill="none" '
               f'stroke="#333"/>')
    svg.append(f'<text x="{left + w / 2:.1f}" y="{top + h + 32:.1f}" text-anchor="middle" '
               f'font-size="11">{escape(xlabel)}</text>')
    yl = left - 56
    svg.append(f'<text x="{yl}" y="{top + h / 2:.1f}" text-anchor="middle" font-size="11" '
               f'transform="rotate(-90 {yl} {top + h / 2:.1f})">{escape(ylabel)}</text>')
    svg.append(f'<clipPath id="plot"><rect x="{left}" y="{top}" width="{w:.1f}" '
               f'height="{h:.1f}"/></clipPath>')
    svg.append('<g clip-path="url(#plot)">')
    for c in curves:
        dash = f' stroke-dasharray="{c["dash"]}"' if c.get("dash") else ""
        svg.append(f'<polyline fill="none" stroke="{c["color"]}" stroke-width="{c.get("width", 1.2)}"'
                   f'{dash} points="{points(c["x"], c["y"], px, py, c.get("closed", False))}"/>')
        if c.get("start_marker") and c["x"]:
            svg.append(f'<circle cx="{px(c["x"][0]):.1f}" cy="{py(c["y"][0]):.1f}" r="3" '
                       f'fill="none" stroke="{c["color"]}"><title>start</title></circle>')
    svg.append("</g>")
    y = top + h + 56
    for color, dash, label in legend:
        d = f' stroke-dasharray="{dash}"' if dash else ""
        svg.append(f'<line x1="{left}" y1="{y - 4}" x2="{left + 24}" y2="{y - 4}" stroke="{color}" '
                   f'stroke-width="2"{d}/>')
        svg.append(f'<text x="{left + 30}" y="{y}" font-size="11">{escape(label)}</text>')
        y += 18
    svg.append("</svg>")
    return svg


def write(path, svg):
    with open(path, "w") as f:
        f.write("\n".join(svg) + "\n")


# ---------------------------------------------------------------------------- subcommands

def fmt_t(t):
    return f"{t:.4g}"


def default_snapshots(snapshots, count=4):
    """Indices of `count` snapshots spread evenly in time over the run, t = 0 excluded."""
    later = list(range(1, len(snapshots)))
    if len(later) <= count:
        return later
    t0, t1 = snapshots[later[0]][0], snapshots[later[-1]][0]
    chosen = []
    for k in range(count):
        target = t1 if count == 1 else t0 + (t1 - t0) * k / (count - 1)
        i = min(later, key=lambda j: abs(snapshots[j][0] - target))
        if i not in chosen:
            chosen.append(i)
    return chosen


def cmd_shapes(args):
    snapshots = load_skin(args.run)
    summary = load_summary(args.run)
    if args.times:
        try:
            wanted = [float(s) for s in args.times.split(",") if s.strip()]
        except ValueError:
            sys.exit(f"--times {args.times!r}: expected comma-separated numbers")
        chosen = []
        for t in wanted:
            i = min(range(len(snapshots)), key=lambda j: abs(snapshots[j][0] - t))
            if abs(snapshots[i][0] - t) > 1e-9 * max(1.0, abs(t)):
                print(f"t = {t:g}: nearest snapshot t = {snapshots[i][0]:g}", file=sys.stderr)
            if i not in chosen:
                chosen.append(i)
    else:
        chosen = default_snapshots(snapshots)
    if not chosen:
        print("warning: skin.csv has only the t = 0 snapshot", file=sys.stderr)
    a = args.amplify
    t0, base = snapshots[0]
    curves = [dict(x=[base[n][0] for n in chain(base)], y=[base[n][1] for n in chain(base)],
                   color="#888", dash="5,3", width=1.2, closed=True)]
    legend = [("#888", "5,3", f"undeformed, t = {fmt_t(t0)}")]
    for k, i in enumerate(chosen):
        t, nodes = snapshots[i]
        order = chain(nodes)
        color = COLORS[k % len(COLORS)]
        curves.append(dict(x=[nodes[n][2] + a * (nodes[n][0] - nodes[n][2]) for n in order],
                           y=[nodes[n][3] + a * (nodes[n][1] - nodes[n][3]) for n in order],
                           color=color, width=1.4, closed=True))
        legend.append((color, None, f"t = {fmt_t(t)} c/a_inf"))
    # Equal scales: one pixel per chord length on both axes.
    x_lo, x_hi = nice_range([v for c in curves for v in c["x"]])
    y_lo, y_hi = nice_range([v for c in curves for v in c["y"]])
    w_max, h_min, h_max = 560.0, 160.0, 520.0
    scale = w_max / (x_hi - x_lo)
    w, h = w_max, scale * (y_hi - y_lo)
    if h < h_min:  # thin airfoil: widen the y range rather than squash the panel
        mid, half = (y_lo + y_hi) / 2, h_min / scale / 2
        y_lo, y_hi, h = mid - half, mid + half, h_min
    elif h > h_max:  # large motion: fewer pixels per chord, widen the x range
        scale = h_max / (y_hi - y_lo)
        mid, half = (x_lo + x_hi) / 2, w_max / scale / 2
        x_lo, x_hi, h = mid - half, mid + half, h_max
    title = f"{summary['name']}: skin shapes, deformation amplified {a:g} times"
    write(args.out, figure(title, "x (chords)", "y (chords)", curves, legend,
                           x_range=(x_lo, x_hi), y_range=(y_lo, y_hi), w=w, h=h,
                           zero_lines=False))


def derivative(t, y):
    """dy/dt: central differences inside, one-sided at the two ends."""
    n = len(y)
    if n < 2:
        return [0.0] * n
    d = [0.0] * n
    d[0] = (y[1] - y[0]) / (t[1] - t[0])
    d[-1] = (y[-1] - y[-2]) / (t[-1] - t[-2])
    for i in range(1, n - 1):
        d[i] = (y[i + 1] - y[i - 1]) / (t[i + 1] - t[i - 1])
    return d


def run_label(summary):
    label = summary["name"]
    if isinstance(summary.get("structure_type"), str) and summary["structure_type"]:
        label += f" ({summary['structure_type']})"
    u = u_star_of(summary)
    if u is not None:
        label += f", U* = {u:g}"
    return label


def cmd_phase(args):
    curves, legend = [], []
    for k, run in enumerate(args.runs):
        t, alpha = load_series(run)
        color = COLORS[k % len(COLORS)]
        curves.append(dict(x=alpha, y=derivative(t, alpha), color=color, start_marker=True))
        legend.append((color, None, run_label(load_summary(run))))
    write(args.out, figure("Pitch phase plot (circle: start)", "alpha (deg, nose up)",
                           "d alpha / dt* (deg per c/a_inf)", curves, legend))


def cmd_compare(args):
    runs = [(args.rigid, "rigid", COLORS[0], None), (args.flexible, "flexible", COLORS[1], None)]
    curves, legend, u_stars = [], [], []
    for run, label, color, dash in runs:
        t, alpha = load_series(run)
        summary = load_summary(run)
        kind = summary.get("structure_type")
        if isinstance(kind, str) and kind and kind != label:
            print(f"warning: {run} is given as the {label} run but its structure_type is "
                  f"{kind!r}", file=sys.stderr)
        curves.append(dict(x=t, y=alpha, color=color, dash=dash))
        legend.append((color, dash, label))
        u_stars.append(u_star_of(summary))
    if u_stars[0] is None and u_stars[1] is None:
        u_text = "U* not given"
    elif u_stars[0] is not None and u_stars[1] is not None and abs(u_stars[0] - u_stars[1]) <= 1e-9 * max(1.0, abs(u_stars[0])):
        u_text = f"U* = {u_stars[0]:g}"
    else:
        u_text = "U* = " + ", ".join(f"{'?' if u is None else f'{u:g}'} ({name})"
                                     for u, name in zip(u_stars, ("rigid", "flexible")))
    write(args.out, figure(f"Pitch response, rigid and flexible airfoil, {u_text}",
                           "t* (c/a_inf)", "alpha (deg, nose up)", curves, legend))


def surface_sets(base):
    """Outward unit normals of the t = 0 shape and the upper and lower surface node lists."""
    order = chain(base)
    n = len(order)
    if n < 3:
        sys.exit("skin.csv: fewer than 3 nodes")
    p = [(base[i][0], base[i][1]) for i in order]
    normals = {}
    for k, node in enumerate(order):
        tx = p[(k + 1) % n][0] - p[k - 1][0]
        ty = p[(k + 1) % n][1] - p[k - 1][1]
        norm = math.hypot(tx, ty) or 1.0
        normals[node] = (ty / norm, -tx / norm)
    # Chord frame of the t = 0 shape: trailing edge = node 0, leading edge = farthest node.
    te = p[0]
    le = max(p, key=lambda q: (q[0] - te[0]) ** 2 + (q[1] - te[1]) ** 2)
    cx, cy = te[0] - le[0], te[1] - le[1]
    c2 = cx * cx + cy * cy
    upper, lower = [], []
    for node, (x, y) in zip(order, p):
        xi = ((x - le[0]) * cx + (y - le[1]) * cy) / c2  # 0 at the leading edge, 1 at the trailing
        eta = (cx * (y - le[1]) - cy * (x - le[0])) / math.sqrt(c2)  # > 0 above the chord line
        if xi < 0.02 or xi > 0.98:
            continue
        if eta > 0:
            upper.append(node)
        elif eta < 0:
            lower.append(node)
    return normals, upper, lower


def cmd_normal(args):
    snapshots = load_skin(args.run)
    summary = load_summary(args.run)
    normals, upper, lower = surface_sets(snapshots[0][1])
    curves, legend = [], []
    for nodes_of_surface, label, color in ((upper, "upper surface", COLORS[0]),
                                           (lower, "lower surface", COLORS[1])):
        if not nodes_of_surface:
            print(f"warning: no {label} nodes", file=sys.stderr)
            continue
        ts, means = [], []
        for t, nodes in snapshots:
            vals = [(nodes[i][0] - nodes[i][2]) * normals[i][0] +
                    (nodes[i][1] - nodes[i][3]) * normals[i][1]
                    for i in nodes_of_surface if i in nodes]
            if vals:
                ts.append(t)
                means.append(sum(vals) / len(vals))
        curves.append(dict(x=ts, y=means, color=color))
        legend.append((color, None, f"{label} ({len(nodes_of_surface)} nodes)"))
    if not curves:
        sys.exit("skin.csv: no surface nodes to average")
    write(args.out, figure(f"{summary['name']}: mean elastic normal displacement",
                           "t* (c/a_inf)", "mean normal displacement (chords, outward +)",
                           curves, legend))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("shapes", help="deformed skin shapes, deformation amplified")
    p.add_argument("run")
    p.add_argument("--amplify", type=float, required=True, help="deformation amplification factor")
    p.add_argument("--times", help="comma-separated t in c/a_inf (nearest snapshots)")
    p.add_argument("--out", required=True)
    p.set_defaults(func=cmd_shapes)
    p = sub.add_parser("phase", help="d alpha/dt* against alpha")
    p.add_argument("runs", nargs="+")
    p.add_argument("--out", required=True)
    p.set_defaults(func=cmd_phase)
    p = sub.add_parser("compare", help="alpha(t*) of a rigid and a flexible run")
    p.add_argument("rigid")
    p.add_argument("flexible")
    p.add_argument("--out", required=True)
    p.set_defaults(func=cmd_compare)
    p = sub.add_parser("normal", help="mean outward normal elastic displacement of each surface")
    p.add_argument("run")
    p.add_argument("--out", required=True)
    p.set_defaults(func=cmd_normal)
    args = parser.parse_args()
    args.func(args)


if __name__ == "__main__":
    main()
