#!/usr/bin/python3
"""Plots flexible-airfoil runs: deformed shapes, alpha phase plots, rigid vs flexible.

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

Drawn by aeroel.plots (matplotlib); --out's extension (.svg, .png, .pdf) chooses the format.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "clients", "python"))
from aeroel import outputs, plots  # noqa: E402


def run_label(run_dir):
    name, kind, u_star = outputs.flexible_identity(run_dir)
    return name + (f" ({kind})" if kind else "") + (f", U* = {u_star:g}" if u_star is not None else "")


def cmd_shapes(args):
    snapshots = outputs.skin(args.run)
    summary = outputs.summary(args.run)
    if args.times:
        try:
            wanted = [float(s) for s in args.times.split(",") if s.strip()]
        except ValueError:
            sys.exit(f"--times {args.times!r}: expected comma-separated numbers")
        chosen = outputs.nearest_snapshots(snapshots, wanted)
    else:
        chosen = outputs.spread_snapshots(snapshots)
    if not chosen:
        print("warning: skin.csv has only the t = 0 snapshot", file=sys.stderr)
    undeformed = outputs.amplified_shape(snapshots[0], 1.0, f"undeformed, t = {snapshots[0][0]:.4g}")
    shapes = [outputs.amplified_shape(snapshots[i], args.amplify,
                                      f"t = {snapshots[i][0]:.4g} c/a_inf") for i in chosen]
    title = f"{summary['name']}: skin shapes, deformation amplified {args.amplify:g} times"
    plots.save(plots.skin_shapes(title, undeformed, shapes), args.out)


def cmd_phase(args):
    curves = []
    for run in args.runs:
        alpha = outputs.alpha_history(run)
        curves.append(plots.Curve(alpha.y, outputs.derivative(alpha.x, alpha.y), run_label(run)))
    plots.save(plots.phase(curves), args.out)


def cmd_compare(args):
    curves, u_stars = [], []
    for run, label in ((args.rigid, "rigid"), (args.flexible, "flexible")):
        _, kind, u_star = outputs.flexible_identity(run)
        if kind and kind != label:
            print(f"warning: {run} is given as the {label} run but its structure type is "
                  f"{kind!r}", file=sys.stderr)
        alpha = outputs.alpha_history(run)
        curves.append(plots.Curve(alpha.x, alpha.y, label))
        u_stars.append(u_star)
    if u_stars[0] is None and u_stars[1] is None:
        u_text = "U* not given"
    elif None not in u_stars and abs(u_stars[0] - u_stars[1]) <= 1e-9 * max(1.0, abs(u_stars[0])):
        u_text = f"U* = {u_stars[0]:g}"
    else:
        u_text = "U* = " + ", ".join(f"{'?' if u is None else f'{u:g}'} ({name})"
                                     for u, name in zip(u_stars, ("rigid", "flexible")))
    plots.save(plots.rigid_and_flexible(f"Pitch response, rigid and flexible airfoil, {u_text}",
                                        *curves), args.out)


def cmd_normal(args):
    snapshots = outputs.skin(args.run)
    summary = outputs.summary(args.run)
    normals, upper, lower = outputs.surfaces(snapshots[0][1])
    curves = []
    for nodes, label in ((upper, "upper surface"), (lower, "lower surface")):
        if not nodes:
            print(f"warning: no {label} nodes", file=sys.stderr)
            continue
        curves.append(outputs.mean_normal_displacement(snapshots, normals, nodes,
                                                       f"{label} ({len(nodes)} nodes)"))
    if not curves:
        sys.exit("skin.csv: no surface nodes to average")
    plots.save(plots.normal_displacement(f"{summary['name']}: mean elastic normal displacement",
                                         curves), args.out)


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
