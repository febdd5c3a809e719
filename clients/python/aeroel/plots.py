"""The project's figures on matplotlib: one function per figure, each taking the data (not
paths) and returning a matplotlib Figure, and save() to write one as SVG, PNG or PDF by the
path's extension (issue 18).

Every drawn series has a gid starting with "series-", which the SVG backend writes as
<g id="series-...">, so that a test counts a figure's series (and, as the <use> elements in
such a group, its markers) without drawing it. matplotlib is imported inside the functions:
the client imports this module's types without it, and needs matplotlib for `plot` only.

Conventions are the solver's (docs/case-format.md): t in c/a_inf (the paper's t*) for the
flow, aeroelastic and flexible kinds and in s for structure cases; alpha in degrees nose up;
h/c positive down; C_m positive nose up; V_f = U* / sqrt(mu).
"""

from __future__ import annotations

import functools
import math
import os
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Callable, Dict, List, Optional, Sequence, Tuple, TypeVar

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

FORMATS = ("svg", "png", "pdf")
PNG_DPI = 100  # a PNG is the figure's size in inches times this many pixels; an SVG is in pt
ENERGY_FLOOR = 1e-17  # where an exact energy balance (error 0) is drawn on the log axis
ENERGY_NONFINITE = 1e6  # where a NaN error (a failed Newton step) is drawn: above the axis

INTEGRATOR_COLORS = {"icec": "tab:blue", "trapezoidal": "tab:red"}
GROWING_COLOR, DECAYING_COLOR, BOUNDARY_COLOR = "tab:red", "tab:blue", "#222222"
RUN_COLOR, EXPERIMENT_COLOR, UNDEFORMED_COLOR = "tab:blue", "tab:red", "0.55"
PAIR_COLORS = ("tab:blue", "tab:red")  # rigid and flexible, upper and lower surface

# Fonts one size below matplotlib's defaults fit the panels' widths of the old figures.
STYLE: Dict[str, Any] = {
    "font.size": 9,
    "axes.titlesize": 10,
    "figure.titlesize": 11,
    "legend.fontsize": 8,
    "axes.grid": True,
    "grid.color": "0.9",
    "lines.linewidth": 1.2,
    "svg.hashsalt": "aeroel",  # the same ids on every run, so a regenerated figure diffs small
}

T_FLOW = r"$t$ ($c/a_\infty$)"
T_STAR = r"$t^*$ ($c/a_\infty$)"
ALPHA = r"$\alpha$ (deg, nose up)"


@dataclass
class Curve:
    """One line of a figure: y against x, with its legend label."""
    x: Sequence[float]
    y: Sequence[float]
    label: str


@dataclass
class Response:
    """An aeroelastic run's alpha(t) and h(t), t in c/a_inf."""
    label: str
    t: Sequence[float]
    alpha_deg: Sequence[float]
    h_over_c: Sequence[float]


@dataclass
class EnergyHistory:
    """|E(t) - E(0) - W_ext(t)| / max E of one structure run (NaN where Newton failed)."""
    case: str
    integrator: str
    t_s: Sequence[float]
    relative_error: Sequence[float]


@dataclass
class FlutterRuns:
    """The runs of one flutter search (one Mach number): sigma per unit t (c/a_inf) at each
    U*; hit_alpha_limit marks a run stopped at the alpha limit (sigma its mean growth)."""
    label: str
    u_star: Sequence[float]
    growth_rate: Sequence[float]
    hit_alpha_limit: Sequence[bool]


@dataclass
class Loop:
    """C_l and C_m against alpha (deg): a computed cycle in order, or measured points."""
    alpha_deg: Sequence[float]
    cl: Sequence[float]
    cm: Sequence[float]


@dataclass
class Boundary:
    """A flutter boundary: crossings (mach, V_f, branch; branch 1 the lowest at its Mach
    number), runs (mach, V_f, sigma > 0) and the dip (mach, V_f), each optional."""
    name: str
    crossings: Sequence[Tuple[float, float, int]]
    runs: Sequence[Tuple[float, float, bool]] = field(default_factory=list)
    dip: Optional[Tuple[float, float]] = None


# ------------------------------------------------------------------------ writing

def save(figure: "Figure", path: str) -> str:
    """Writes the figure as SVG, PNG or PDF by the path's extension, and returns the path.
    No creation date in the file, so that regenerating a figure changes only its data."""
    fmt = os.path.splitext(path)[1].lower().lstrip(".")
    if fmt not in FORMATS:
        raise ValueError(f"{path}: the extension must be one of .svg, .png, .pdf")
    metadata = {"svg": {"Date": None}, "pdf": {"CreationDate": None}, "png": {}}[fmt]
    with _matplotlib().rc_context(STYLE):
        figure.savefig(path, format=fmt, dpi=PNG_DPI, metadata=metadata)
    return path


def _matplotlib() -> Any:
    """matplotlib, or an ImportError that says where to get it."""
    try:
        import matplotlib
    except ImportError as e:
        raise ImportError(f"{e}: the figures need matplotlib (Debian: apt-get install "
                          "python3-matplotlib, and run them with /usr/bin/python3)") from e
    return matplotlib


F = TypeVar("F", bound=Callable[..., Any])


def _styled(draw: F) -> F:
    """Draws inside the house style: rcParams are read as artists are made, not at save."""
    @functools.wraps(draw)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        with _matplotlib().rc_context(STYLE):
            return draw(*args, **kwargs)
    return wrapper  # type: ignore[return-value]


def _figure(width_in: float, height_in: float) -> "Figure":
    """A figure on the Agg canvas, without pyplot's global state. Constrained layout keeps
    every label and legend inside the fixed size instead of clipping them."""
    _matplotlib()
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    figure = Figure(figsize=(width_in, height_in), layout="constrained")
    FigureCanvasAgg(figure)
    return figure


def _zero_lines(ax: "Axes", x: bool = True, y: bool = True) -> None:
    """The axes through 0 where the view crosses them, without widening the view to 0."""
    x_lo, x_hi = ax.get_xlim()
    y_lo, y_hi = ax.get_ylim()
    if y and y_lo < 0 < y_hi:
        ax.axhline(0.0, color="0.6", lw=0.8, zorder=1)
    if x and x_lo < 0 < x_hi:
        ax.axvline(0.0, color="0.6", lw=0.8, zorder=1)
    ax.set_xlim(x_lo, x_hi)
    ax.set_ylim(y_lo, y_hi)


def _grid(figure: "Figure", rows: int = 1, cols: int = 1, sharex: bool = False,
          sharey: bool = False) -> Tuple[List[List["Axes"]], "Axes"]:
    """rows x cols panels above a legend row of almost no height. Under one panel a legend
    would overlap its axis label or widen its column; in a row of its own constrained
    layout gives it the height it needs. The panels' tick labels show on the outer ones
    only when an axis is shared."""
    grid = figure.add_gridspec(rows + 1, cols, height_ratios=[1.0] * rows + [1e-3])
    axes: List[List["Axes"]] = []
    for r in range(rows):
        axes.append([])
        for c in range(cols):
            axes[r].append(figure.add_subplot(grid[r, c], sharex=axes[0][c] if sharex and r else None,
                                              sharey=axes[r][0] if sharey and c else None))
            if (sharex and r < rows - 1) or (sharey and c > 0):
                axes[r][c].tick_params(labelbottom=not (sharex and r < rows - 1),
                                       labelleft=not (sharey and c > 0))
    legend_ax = figure.add_subplot(grid[rows, :])
    legend_ax.axis("off")
    return axes, legend_ax


def _legend(legend_ax: "Axes", handles: Sequence[Any], columns: int = 1) -> None:
    legend_ax.legend(handles, [h.get_label() for h in handles], loc="upper left", ncol=columns,
                     frameon=False, borderaxespad=0.0)


def _line(ax: "Axes", x: Sequence[float], y: Sequence[float], gid: str, **style: Any) -> Any:
    """One series, named by its gid (the SVG's <g id=...>)."""
    (line,) = ax.plot(x, y, **style)
    line.set_gid(gid)
    return line


def _panel(title: str, xlabel: str, ylabel: str, width_in: float = 6.0,
           height_in: float = 4.4) -> Tuple["Figure", "Axes", "Axes"]:
    """One panel above its legend row: the figure, the panel, the legend's axes."""
    figure = _figure(width_in, height_in)
    axes, legend_ax = _grid(figure)
    ax = axes[0][0]
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    return figure, ax, legend_ax


def _lines(ax: "Axes", curves: Sequence[Curve], colors: Optional[Sequence[str]] = None,
           **style: Any) -> None:
    """Curves in colour order, gids series-0, series-1, ..."""
    for n, c in enumerate(curves):
        color = colors[n % len(colors)] if colors else f"C{n % 10}"
        _line(ax, c.x, c.y, f"series-{n}", color=color, label=c.label, **style)


# ------------------------------------------------------------------------ figures

@_styled
def response(runs: Sequence[Response]) -> "Figure":
    """alpha(t) above h(t) of aeroelastic runs, one colour per run (gids series-alpha-N and
    series-h-N)."""
    figure = _figure(6.4, 5.8)
    ((alpha_ax,), (h_ax,)), legend_ax = _grid(figure, rows=2, sharex=True)
    figure.suptitle("Typical-section response")
    lines = []
    for n, run in enumerate(runs):
        color = f"C{n % 10}"
        lines.append(_line(alpha_ax, run.t, run.alpha_deg, f"series-alpha-{n}", color=color,
                           label=run.label))
        _line(h_ax, run.t, run.h_over_c, f"series-h-{n}", color=color, label=run.label)
    alpha_ax.set_ylabel(ALPHA)
    h_ax.set_ylabel(r"$h/c$ (positive down)")
    h_ax.set_xlabel(T_FLOW)
    for ax in (alpha_ax, h_ax):
        _zero_lines(ax, x=False)
    _legend(legend_ax, lines)
    return figure


@_styled
def energy(histories: Sequence[EnergyHistory]) -> "Figure":
    """The energy balance error on a log axis, one panel per case (by name), one line per
    integrator (gids series-CASE-INTEGRATOR)."""
    cases: Dict[str, List[EnergyHistory]] = {}
    for h in histories:
        cases.setdefault(h.case, []).append(h)
    names = sorted(cases)
    figure = _figure(max(3.8 * len(names), 4.0), 3.6)
    (axes,), legend_ax = _grid(figure, cols=max(len(names), 1), sharey=True)
    legend: Dict[str, Any] = {}
    for ax, name in zip(axes, names):
        ax.set_title(name)
        for h in cases[name]:
            err = [max(e, ENERGY_FLOOR) if math.isfinite(e) else ENERGY_NONFINITE
                   for e in h.relative_error]
            line = _line(ax, h.t_s, err, f"series-{name}-{h.integrator}", label=h.integrator,
                         color=INTEGRATOR_COLORS.get(h.integrator, "k"))
            legend.setdefault(h.integrator, line)
        ax.set_yscale("log")
        ax.set_ylim(1e-16, 1e2)
        ax.set_xlim(left=0.0)
        ax.set_xlabel(r"$t$ (s)")
    axes[0].set_ylabel(r"$|E - E_0 - W_\mathrm{ext}|\ /\ \max E$")
    _legend(legend_ax, list(legend.values()), columns=len(legend))
    return figure


@_styled
def flutter(searches: Sequence[FlutterRuns], theodorsen_u_star: Optional[float] = None) -> "Figure":
    """sigma against U* of flutter searches, one colour per search: a line through the runs
    (gid series-N) and their points, hollow where a run stopped at the alpha limit (gids
    points-N-free, points-N-limited)."""
    figure, ax, _ = _panel(r"Flutter search: growth rate of the $\alpha$ envelope",
                           r"$U^* = U/(b\,\omega_\alpha)$",
                           r"$\sigma$ (per unit $t$, $c/a_\infty$)", width_in=5.8, height_in=3.8)
    for n, search in enumerate(searches):
        color = f"C{n % 10}"
        rows = sorted(zip(search.u_star, search.growth_rate, search.hit_alpha_limit))
        _line(ax, [u for u, _, _ in rows], [s for _, s, _ in rows], f"series-{n}", color=color,
              lw=1.0, label=search.label)
        for limited, suffix, face in ((False, "free", color), (True, "limited", "none")):
            points = [(u, s) for u, s, hit in rows if hit == limited]
            if points:
                _line(ax, [u for u, _ in points], [s for _, s in points], f"points-{n}-{suffix}",
                      ls="none", marker="o", ms=6, mec=color, mfc=face)
    ax.margins(x=0.05, y=0.12)
    ax.axhline(0.0, color="0.5", lw=0.8, ls=(0, (4, 3)), zorder=1)
    if theodorsen_u_star is not None:
        ax.axvline(theodorsen_u_star, color="tab:green", lw=1.0, ls=(0, (2, 2)),
                   label=f"Theodorsen, incompressible: {theodorsen_u_star:.2f}")
    ax.legend(loc="upper left", frameon=False)
    ax.text(0.99, 0.02, r"hollow: stopped at the $\alpha$ limit", transform=ax.transAxes,
            ha="right", va="bottom", fontsize=8)
    return figure


def _loop_panel(ax: "Axes", key: str, computed: Loop, measured: Optional[Loop],
                computed_label: str, measured_label: str) -> None:
    """One loop: the computed cycle as a line with an arrow giving its direction, the
    measured points numbered in their order."""
    ys = computed.cl if key == "cl" else computed.cm
    _line(ax, computed.alpha_deg, ys, f"series-{key}-computed", color=RUN_COLOR, lw=1.6,
          label=computed_label)
    i = len(ys) // 8  # the direction of travel, an eighth of the way round
    if 0 < i < len(ys) - 1:
        ax.annotate("", xy=(computed.alpha_deg[i + 1], ys[i + 1]),
                    xytext=(computed.alpha_deg[i - 1], ys[i - 1]),
                    arrowprops={"arrowstyle": "-|>", "color": RUN_COLOR, "lw": 1.6,
                                "mutation_scale": 14})
    if measured is not None and measured.alpha_deg:
        points = measured.cl if key == "cl" else measured.cm
        _line(ax, measured.alpha_deg, points, f"series-{key}-measured", ls="none", marker="o",
              ms=6, mfc="white", mec=EXPERIMENT_COLOR, mew=1.6, label=measured_label)
        for n, (a, v) in enumerate(zip(measured.alpha_deg, points), start=1):
            ax.annotate(str(n), (a, v), xytext=(4, 4), textcoords="offset points", fontsize=7,
                        color=EXPERIMENT_COLOR)
    ax.set_xlabel(r"$\alpha$ (deg)")


@_styled
def loops(title: str, computed: Loop, computed_label: str, measured: Optional[Loop] = None,
          measured_label: str = "") -> "Figure":
    """C_l-alpha and C_m-alpha side by side (gids series-cl-computed, series-cm-computed,
    and series-cl-measured, series-cm-measured with measured points)."""
    figure = _figure(9.1, 4.5)
    ((cl_ax, cm_ax),), legend_ax = _grid(figure, cols=2)
    figure.suptitle(title)
    _loop_panel(cl_ax, "cl", computed, measured, computed_label, measured_label)
    _loop_panel(cm_ax, "cm", computed, measured, computed_label, measured_label)
    cl_ax.set_title(r"$C_l$ against $\alpha$")
    cl_ax.set_ylabel(r"$C_l$")
    cm_ax.set_title(r"$C_m$ against $\alpha$")
    cm_ax.set_ylabel(r"$C_m$ (nose up)")
    _legend(legend_ax, cl_ax.get_legend_handles_labels()[0], columns=2)
    return figure


@_styled
def boundary(b: Boundary) -> "Figure":
    """V_f against M: the lowest crossing at each Mach number joined by a line (gid
    series-crossings-lowest), higher branches as open diamonds (series-crossings-branches),
    every run at its (M, V_f), filled red where sigma > 0 (series-runs-growing), open blue
    where it decays (series-runs-decaying); the dip labelled. A series without points is
    not drawn."""
    figure, ax, _ = _panel(f"Flutter boundary: {b.name}", r"Mach number $M$",
                           r"$V_f = U/(b\,\omega_\alpha\sqrt{\mu})$", width_in=7.8, height_in=4.0)
    # In the legend's order; the runs under the boundary's line (zorder 1.9 against 2).
    series = (
        ("series-crossings-lowest", sorted((m, v) for m, v, branch in b.crossings if branch == 1),
         {"label": "lowest crossing (flutter)", "marker": "s", "ms": 5, "lw": 1.8,
          "color": BOUNDARY_COLOR}),
        ("series-crossings-branches", [(m, v) for m, v, branch in b.crossings if branch > 1],
         {"label": "higher branches", "ls": "none", "marker": "D", "ms": 6, "mfc": "none",
          "color": BOUNDARY_COLOR}),
        ("series-runs-growing", [(m, v) for m, v, growing in b.runs if growing],
         {"label": r"run growing ($\sigma > 0$)", "ls": "none", "marker": "o", "ms": 4,
          "color": GROWING_COLOR, "zorder": 1.9}),
        ("series-runs-decaying", [(m, v) for m, v, growing in b.runs if not growing],
         {"label": "run decaying", "ls": "none", "marker": "o", "ms": 4, "mfc": "none",
          "color": DECAYING_COLOR, "zorder": 1.9}),
    )
    for gid, points, style in series:
        if points:
            _line(ax, [m for m, _ in points], [v for _, v in points], gid, **style)
    points = [(m, v) for m, v, _ in b.runs] + [(m, v) for m, v, _ in b.crossings]
    if b.dip is not None:
        mach, vf = b.dip
        machs = [m for m, _ in points] or [mach]
        # Under the dip, kept inside the panel when the dip is at an end of the Mach range.
        side = "left" if mach <= min(machs) else "right" if mach >= max(machs) else "center"
        ax.annotate(f"dip $V_f$ {vf:.3f} at $M$ {mach:g}", (mach, vf), xytext=(0, -12),
                    textcoords="offset points", ha=side, va="top")
    ax.margins(x=0.05)
    ax.set_ylim(0.0, 1.08 * max((v for _, v in points), default=1.0))
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), frameon=False, borderaxespad=0.0)
    return figure


def _closed(c: Curve) -> Curve:
    return Curve(list(c.x) + list(c.x[:1]), list(c.y) + list(c.y[:1]), c.label)


@_styled
def skin_shapes(title: str, undeformed: Curve, shapes: Sequence[Curve]) -> "Figure":
    """Closed skin outlines in chords at equal x and y scales: the undeformed one dashed grey
    (gid series-undeformed), the others in colour (series-0, series-1, ...)."""
    figure, ax, legend_ax = _panel(title, "x (chords)", "y (chords)", width_in=6.7, height_in=4.6)
    u = _closed(undeformed)
    _line(ax, u.x, u.y, "series-undeformed", color=UNDEFORMED_COLOR, ls=(0, (5, 3)),
          label=u.label)
    _lines(ax, [_closed(c) for c in shapes], lw=1.4)
    # Equal scales, the data range widened on the short axis rather than the panel squashed.
    ax.set_aspect("equal", adjustable="datalim")
    _legend(legend_ax, ax.get_legend_handles_labels()[0], columns=2)
    return figure


def _line_figure(title: str, xlabel: str, ylabel: str, curves: Sequence[Curve],
                 colors: Optional[Sequence[str]] = None, height_in: float = 4.4,
                 **style: Any) -> "Figure":
    figure, ax, legend_ax = _panel(title, xlabel, ylabel, height_in=height_in)
    _lines(ax, curves, colors, **style)
    _zero_lines(ax)
    _legend(legend_ax, ax.get_legend_handles_labels()[0])
    return figure


@_styled
def phase(curves: Sequence[Curve]) -> "Figure":
    """d alpha / dt* against alpha, one line per run (gids series-N), a circle at the start."""
    return _line_figure("Pitch phase plot (circle: start)", ALPHA,
                        r"$d\alpha/dt^*$ (deg per $c/a_\infty$)", curves, height_in=5.0,
                        marker="o", markevery=[0], mfc="none", ms=6)


@_styled
def rigid_and_flexible(title: str, rigid: Curve, flexible: Curve) -> "Figure":
    """alpha(t*) of a rigid and a flexible run on the same axes (gids series-0, series-1)."""
    return _line_figure(title, T_STAR, ALPHA, [rigid, flexible], colors=PAIR_COLORS)


@_styled
def normal_displacement(title: str, surfaces: Sequence[Curve]) -> "Figure":
    """The mean outward normal elastic displacement of each surface against t* (gids
    series-N)."""
    return _line_figure(title, T_STAR, "mean normal displacement (chords, outward +)", surfaces,
                        colors=PAIR_COLORS)
