"""The output directory of `aeroel run` (docs/case-format.md) read into the data of the
figures in aeroel.plots, and the quantities the figures derive from it. Standard library
only.
"""

from __future__ import annotations

import csv
import json
import math
import os
import sys
from typing import Any, Dict, List, Optional, Sequence, Tuple

from .plots import Boundary, Curve, EnergyHistory, FlutterRuns, Loop, Response

# One snapshot of skin.csv: its t and {node: (x, y, x_rigid, y_rigid)} in chords.
Snapshot = Tuple[float, Dict[int, Tuple[float, float, float, float]]]


# ------------------------------------------------------------------------ files

def table(path: str) -> List[Dict[str, str]]:
    """A CSV file's rows by column name; lines starting with # (as in ../shared/data) are
    comments."""
    with open(path, encoding="utf-8") as f:
        lines = [line for line in f if line.strip() and not line.lstrip().startswith("#")]
    return list(csv.DictReader(lines))


def column(rows: Sequence[Dict[str, str]], name: str) -> List[float]:
    """A numeric column; an empty cell (no value) reads as NaN."""
    return [float(r[name]) if r.get(name) not in (None, "") else math.nan for r in rows]


def json_file(path: str) -> Dict[str, Any]:
    """A JSON object, or {} for a missing or unreadable file (warned about on stderr)."""
    if not os.path.exists(path):
        return {}
    try:
        with open(path, encoding="utf-8") as f:
            value = json.load(f)
    except (OSError, ValueError) as e:
        print(f"warning: {path}: {e}", file=sys.stderr)
        return {}
    return value if isinstance(value, dict) else {}


def summary(run_dir: str) -> Dict[str, Any]:
    """summary.json, with "name" always set (the directory's name when missing)."""
    s = json_file(os.path.join(run_dir, "summary.json"))
    if not isinstance(s.get("name"), str) or not s["name"]:
        s["name"] = os.path.basename(os.path.normpath(run_dir))
    return s


def number(value: Any) -> Optional[float]:
    """A JSON number as a float; None for anything else (null, a string, a boolean)."""
    return float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else None


def series(run_dir: str) -> List[Dict[str, str]]:
    rows = table(os.path.join(run_dir, "series.csv"))
    if not rows:
        sys.exit(f"{run_dir}/series.csv: no rows")
    return rows


# ------------------------------------------------------------------------ per kind

def response(run_dir: str) -> Response:
    """An aeroelastic run's alpha(t), h(t), labelled by its name, U*, classification and
    growth rate."""
    rows = series(run_dir)
    s = summary(run_dir)
    label = s["name"]
    if number(s.get("u_star")) is not None:
        label += f"  U* = {s['u_star']:g}"
    if s.get("classification"):
        label += f"  {s['classification']}"
    if number(s.get("growth_rate")) is not None:
        label += f", sigma = {s['growth_rate']:.3g}"
    return Response(label, column(rows, "t"), column(rows, "alpha_deg"), column(rows, "h_over_c"))


def energy_history(run_dir: str) -> EnergyHistory:
    """|E - E0 - W_ext| / max E of a structure run, max E the summary's energy scale
    (largest kinetic + strain + |gravity|)."""
    s = summary(run_dir)
    scale_J = s["energy"]["scale_J"] or 1.0
    rows = series(run_dir)
    return EnergyHistory(s["name"], s["integrator"], column(rows, "t_s"),
                         [abs(e) / scale_J for e in column(rows, "energy_error_J")])


def flutter_runs(path: str) -> FlutterRuns:
    """runs.csv of a flutter search, labelled by its Mach number (else the file's name)."""
    rows = table(path)
    u_star = column(rows, "u_star")
    mach = rows[0].get("mach", "") if rows else ""  # one Mach number per search
    return FlutterRuns(f"M = {mach}" if mach else os.path.basename(path), u_star,
                       column(rows, "growth_rate"),
                       [r.get("hit_alpha_limit", "0") in ("1", "true") for r in rows])


def loop(run_dir: str) -> Tuple[Dict[str, Any], Dict[str, Any], Loop, bool]:
    """A flow run's summary, case, and its last cycle (the N steps and the row that closes
    the loop) when the motion is harmonic, else the whole run; and whether it is a cycle."""
    rows = series(run_dir)
    s = summary(run_dir)
    case = json_file(os.path.join(run_dir, "case.json"))
    per_cycle = s.get("steps_per_cycle") or case.get("motion", {}).get("steps_per_cycle")
    if per_cycle and len(rows) > per_cycle:
        rows = rows[-(per_cycle + 1):]
    return s, case, Loop(column(rows, "alpha_deg"), column(rows, "cl"), column(rows, "cm")), \
        bool(per_cycle)


def measured_loop(path: str, cm_sign: float = 1.0) -> Loop:
    """Measured points with the columns alpha_deg, CL, CM (Landon's files); cm_sign
    multiplies CM, whose sign such a file may not state."""
    rows = table(path)
    return Loop(column(rows, "alpha_deg"), column(rows, "CL"),
                [cm_sign * cm for cm in column(rows, "CM")])


def boundary(run_dir: str) -> Boundary:
    """A flutter_boundary run: boundary.csv's crossings, runs.csv's runs at V_f = U*/sqrt(mu)
    with the sign of their growth rate, and the summary's dip."""
    s = summary(run_dir)
    root_mu = math.sqrt(s["mu"])
    crossings = [(float(r["mach"]), float(r["flutter_speed_index"]), int(r["branch"]))
                 for r in table(os.path.join(run_dir, "boundary.csv"))]
    runs = [(float(r["mach"]), float(r["u_star"]) / root_mu, float(r["growth_rate"]) > 0.0)
            for r in table(os.path.join(run_dir, "runs.csv"))]
    dip = s.get("dip")
    return Boundary(s["name"], crossings, runs,
                    (dip["mach"], dip["flutter_speed_index"]) if dip else None)


# ------------------------------------------------------------------------ flexible runs

def flexible_identity(run_dir: str) -> Tuple[str, Optional[str], Optional[float]]:
    """A flexible run's name, structure type ("flexible" or "rigid") and U*: from the
    summary, else from what a failed run's summary and case.json still hold (the case's
    structure.type, the summary's derived.u_star)."""
    s = summary(run_dir)
    kind = s.get("structure_type")
    if not isinstance(kind, str) or not kind:
        kind = json_file(os.path.join(run_dir, "case.json")).get("structure", {}).get("type")
    u_star = number(s.get("u_star"))
    if u_star is None:
        u_star = number(s.get("derived", {}).get("u_star"))
    return s["name"], kind if isinstance(kind, str) and kind else None, u_star


def alpha_history(run_dir: str) -> Curve:
    """alpha(t*) of a flexible or rigid run, labelled by summary name."""
    rows = series(run_dir)
    return Curve(column(rows, "t"), column(rows, "alpha_deg"), summary(run_dir)["name"])


def skin(run_dir: str) -> List[Snapshot]:
    """skin.csv's snapshots in file order: nodes in chain order from the trailing edge over
    the upper surface and back under the lower, x_rigid, y_rigid where the rigid-body motion
    alone carries the node; the first snapshot is t = 0, undeformed."""
    path = os.path.join(run_dir, "skin.csv")
    if not os.path.exists(path):
        sys.exit(f"{path}: not found (skin.csv is written by flexible runs only)")
    snapshots: List[Snapshot] = []
    for row in table(path):
        t = float(row["t"])
        if not snapshots or snapshots[-1][0] != t:
            snapshots.append((t, {}))
        snapshots[-1][1][int(row["node"])] = (float(row["x"]), float(row["y"]),
                                              float(row["x_rigid"]), float(row["y_rigid"]))
    if not snapshots:
        sys.exit(f"{path}: no rows")
    return snapshots


def amplified_shape(snapshot: Snapshot, amplify: float, label: str) -> Curve:
    """The shape rigid + amplify * (current - rigid), nodes in chain order."""
    _, nodes = snapshot
    order = sorted(nodes)
    return Curve([nodes[n][2] + amplify * (nodes[n][0] - nodes[n][2]) for n in order],
                 [nodes[n][3] + amplify * (nodes[n][1] - nodes[n][3]) for n in order], label)


def nearest_snapshots(snapshots: Sequence[Snapshot], times: Sequence[float]) -> List[int]:
    """The index of the snapshot nearest each time, each once; a miss is said on stderr."""
    chosen: List[int] = []
    for t in times:
        i = min(range(len(snapshots)), key=lambda j: abs(snapshots[j][0] - t))
        if abs(snapshots[i][0] - t) > 1e-9 * max(1.0, abs(t)):
            print(f"t = {t:g}: nearest snapshot t = {snapshots[i][0]:g}", file=sys.stderr)
        if i not in chosen:
            chosen.append(i)
    return chosen


def spread_snapshots(snapshots: Sequence[Snapshot], count: int = 4) -> List[int]:
    """Indices of `count` snapshots spread evenly in time over the run, t = 0 excluded."""
    later = list(range(1, len(snapshots)))
    if len(later) <= count:
        return later
    t0, t1 = snapshots[later[0]][0], snapshots[later[-1]][0]
    chosen: List[int] = []
    for k in range(count):
        target = t1 if count == 1 else t0 + (t1 - t0) * k / (count - 1)
        i = min(later, key=lambda j: abs(snapshots[j][0] - target))
        if i not in chosen:
            chosen.append(i)
    return chosen


def derivative(t: Sequence[float], y: Sequence[float]) -> List[float]:
    """dy/dt: central differences inside, one-sided at the two ends."""
    n = len(y)
    if n < 2:
        return [0.0] * n
    d = [(y[i + 1] - y[i - 1]) / (t[i + 1] - t[i - 1]) for i in range(1, n - 1)]
    return [(y[1] - y[0]) / (t[1] - t[0])] + d + [(y[-1] - y[-2]) / (t[-1] - t[-2])]


def surfaces(base: Dict[int, Tuple[float, float, float, float]]
             ) -> Tuple[Dict[int, Tuple[float, float]], List[int], List[int]]:
    """Outward unit normals of the t = 0 shape (from each node's two neighbours) and the
    nodes of the upper and lower surface: above / below the t = 0 chord line (trailing edge
    node 0, leading edge the node farthest from it), leaving out the nodes within 0.02 chord
    of either end of the chord."""
    order = sorted(base)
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


def mean_normal_displacement(snapshots: Sequence[Snapshot], normals: Dict[int, Tuple[float, float]],
                             nodes_of_surface: Sequence[int], label: str) -> Curve:
    """Each node's elastic displacement (x - x_rigid, y - y_rigid) on the t = 0 outward
    normal (not rotated with the airfoil), averaged over the surface's nodes, against t*."""
    ts, means = [], []
    for t, nodes in snapshots:
        values = [(nodes[i][0] - nodes[i][2]) * normals[i][0] + (nodes[i][1] - nodes[i][3]) * normals[i][1]
                  for i in nodes_of_surface if i in nodes]
        if values:
            ts.append(t)
            means.append(sum(values) / len(values))
    return Curve(ts, means, label)
