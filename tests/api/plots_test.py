#!/usr/bin/python3
"""The figures read back (issue 18). Each written file must be what its extension says (an
SVG that parses as XML, a PNG by its signature and IHDR, a PDF by its header and MediaBox),
of the figure's size, and hold the expected series: aeroel.plots gives every series a gid
"series-...", which the SVG backend writes as <g id="series-...">, with a <use> per marker
inside it. No dependency beyond the standard library for the reading.

    plots_test.py SCRIPTS_DIR
        every scripts/plot_*.py (and its subcommands) on small run directories written here,
        as SVG, and some as PNG and PDF (ctest Plots.EveryScriptsFigureReadsBack)
    plots_test.py check FIGURE --size WxH [--series N] [--markers PREFIX=N ...] [--text S ...]
        one figure, for the ctest entries that plot real `aeroel run` outputs: its size in
        inches (an SVG is in pt, 72 per inch; a PNG 100 px per inch), its number of series,
        the markers of the series whose gid starts with PREFIX, and texts it must show
"""
import argparse
import math
import os
import re
import struct
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

SVG = "{http://www.w3.org/2000/svg}"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
PNG_DPI = 100
PT_PER_IN = 72.0


# ------------------------------------------------------------------------ reading back

def figure_size_in(path):
    """(width, height) in inches of an SVG, PNG or PDF, by its extension; AssertionError if
    the file is not what the extension says."""
    ext = os.path.splitext(path)[1].lower()
    with open(path, "rb") as f:
        data = f.read()
    if ext == ".svg":
        root = ET.fromstring(data)
        assert root.tag == SVG + "svg", f"{path}: root element {root.tag}"
        w, h = (root.get(k) for k in ("width", "height"))
        assert w.endswith("pt") and h.endswith("pt"), f"{path}: width {w}, height {h}"
        return float(w[:-2]) / PT_PER_IN, float(h[:-2]) / PT_PER_IN
    if ext == ".png":
        assert data[:8] == PNG_SIGNATURE, f"{path}: not a PNG"
        length, chunk, w, h = struct.unpack(">I4sII", data[8:24])
        assert chunk == b"IHDR" and length == 13, f"{path}: first chunk {chunk!r}"
        return w / PNG_DPI, h / PNG_DPI
    if ext == ".pdf":
        assert data[:5] == b"%PDF-" and data.rstrip().endswith(b"%%EOF"), f"{path}: not a PDF"
        box = re.search(rb"/MediaBox\s*\[\s*0\s+0\s+([\d.]+)\s+([\d.]+)\s*\]", data)
        assert box, f"{path}: no MediaBox"
        return float(box.group(1)) / PT_PER_IN, float(box.group(2)) / PT_PER_IN
    raise AssertionError(f"{path}: not .svg, .png or .pdf")


def svg_tree(path):
    """The SVG with its comments, where matplotlib writes each text as drawn."""
    parser = ET.XMLParser(target=ET.TreeBuilder(insert_comments=True))
    return ET.parse(path, parser=parser).getroot()


def svg_series(path):
    """{gid: markers} of the series groups (<g id="series-...">), markers the <use>s in it."""
    return {g.get("id"): len(g.findall(f".//{SVG}use"))
            for g in svg_tree(path).iter(SVG + "g") if (g.get("id") or "").startswith("series-")}


def svg_points(path, prefix):
    """The markers of every group whose id starts with prefix."""
    return sum(len(g.findall(f".//{SVG}use"))
               for g in svg_tree(path).iter(SVG + "g") if (g.get("id") or "").startswith(prefix))


def svg_texts(path):
    """Every text of the figure, as the comment matplotlib writes before drawing it."""
    return [c.text.strip() for c in svg_tree(path).iter(ET.Comment) if c.text]


def check(path, size_in, series=None, markers=(), texts=()):
    """Asserts the figure's format, size (to 0.01 inch: a PNG rounds to pixels), number of
    series and markers; returns a line describing it."""
    w, h = figure_size_in(path)
    assert abs(w - size_in[0]) <= 0.01 and abs(h - size_in[1]) <= 0.01, \
        f"{path}: {w:.3f} x {h:.3f} in, expected {size_in[0]} x {size_in[1]}"
    line = f"{os.path.basename(path)}: {w:g} x {h:g} in"
    if not path.endswith(".svg"):
        assert series is None and not markers and not texts, "series are counted in an SVG only"
        return line
    found = svg_series(path)
    if series is not None:
        assert len(found) == series, f"{path}: {len(found)} series {sorted(found)}, expected {series}"
    for prefix, count in markers:
        n = svg_points(path, prefix)
        assert n == count, f"{path}: {n} markers in {prefix}*, expected {count}"
    shown = svg_texts(path)
    for text in texts:
        assert text in shown, f"{path}: no text {text!r} in {shown}"
    return (line + f", {len(found)} series" +
            "".join(f", {p}* {c} markers" for p, c in markers))


# ------------------------------------------------------------------------ small runs

def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def write_json(path, value):
    import json
    write(path, json.dumps(value))


def csv_text(header, rows):
    return header + "\n" + "".join(",".join(f"{v}" for v in r) + "\n" for r in rows)


def response_run(d, u_star, growth):
    t = [0.5 * n for n in range(60)]
    write(os.path.join(d, "series.csv"), csv_text(
        "t,alpha_deg,h_over_c,cl,cm,energy,work",
        [(x, 5 * math.exp(growth * x) * math.cos(0.3 * x), 0.01 * math.sin(0.2 * x), 0, 0, 1, 0)
         for x in t]))
    write_json(os.path.join(d, "summary.json"),
               {"name": os.path.basename(d), "u_star": u_star, "classification": "damped",
                "growth_rate": growth})


def energy_run(d, case, integrator, fails):
    rows = [(0.1 * n, 1e-13 * n if integrator == "icec" else 1e-4 * n) for n in range(40)]
    if fails:
        rows[-1] = (rows[-1][0], "nan")  # a failed Newton step's row
    write(os.path.join(d, "series.csv"), csv_text("step,t_s,energy_error_J",
                                                  [(n,) + r for n, r in enumerate(rows)]))
    write_json(os.path.join(d, "summary.json"),
               {"name": case, "integrator": integrator, "energy": {"scale_J": 2.0}})


def flexible_run(d, structure_type, snapshots, failed=False):
    t = [0.25 * n for n in range(80)]
    write(os.path.join(d, "series.csv"), csv_text(
        "t,alpha_deg,h_over_c,cl,cm,energy,work",
        [(x, 1.15 * math.cos(0.5 * x), 0, 0, 0, 1, 0) for x in t]))
    summary = {"name": os.path.basename(d), "structure_type": structure_type, "u_star": 1.81}
    if failed:  # a failed run's summary: the type is in case.json, U* under derived
        summary = {"name": os.path.basename(d), "status": "failed", "derived": {"u_star": 1.81}}
        write_json(os.path.join(d, "case.json"), {"structure": {"type": structure_type}})
    write_json(os.path.join(d, "summary.json"), summary)
    if not snapshots:
        return
    rows = []
    for k in range(snapshots):  # an ellipse of 16 nodes from the trailing edge, over the top
        for node in range(16):
            phi = 2 * math.pi * node / 16
            x_rigid, y_rigid = 0.5 + 0.5 * math.cos(phi), 0.06 * math.sin(phi)
            bulge = 0.002 * k * math.sin(phi)
            rows.append((0.5 * k, node, x_rigid, y_rigid + bulge, x_rigid, y_rigid))
    write(os.path.join(d, "skin.csv"), csv_text("t,node,x,y,x_rigid,y_rigid", rows))


class EveryScriptsFigureReadsBack(unittest.TestCase):
    scripts = None

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="aeroel-plots-")
        cls.dir = cls.tmp.name

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def path(self, *parts):
        return os.path.join(self.dir, *parts)

    def run_script(self, name, *args):
        run = subprocess.run([sys.executable, os.path.join(self.scripts, name), *args],
                             capture_output=True, text=True, timeout=120)
        self.assertEqual(run.returncode, 0, run.stderr)
        return run.stdout

    def plot_as(self, script, runs, stem, size_in, other_format, **svg_expected):
        """The script's figure as stem.svg, checked for svg_expected, and as the other
        format, checked for its size."""
        for ext, expected in (("svg", svg_expected), (other_format, {})):
            self.run_script(script, *runs, "--out", f"{stem}.{ext}")
            print(check(f"{stem}.{ext}", size_in, **expected))

    def test_response(self):
        runs = [self.path("response", "u4"), self.path("response", "u5")]
        response_run(runs[0], 4, -0.01)
        response_run(runs[1], 5, 0.005)
        self.plot_as("plot_response.py", runs, self.path("response", "response"), (6.4, 5.8), "png",
                     series=4, texts=["u5  U* = 5  damped, sigma = 0.005"])

    def test_energy(self):
        runs = []
        for case in ("cantilever-gravity", "flying-beam"):
            for integrator in ("icec", "trapezoidal"):
                runs.append(self.path("energy", f"{case}-{integrator}"))
                energy_run(runs[-1], case, integrator, case == "flying-beam" and integrator != "icec")
        self.plot_as("plot_energy.py", runs, self.path("energy", "energy"), (7.6, 3.6), "pdf",
                     series=4, texts=["flying-beam", "trapezoidal"])

    def test_flutter(self):
        files = []
        for mach, rows in (("0.30", [(5.5, -0.01, 0), (6.5, 0.004, 0), (7.5, 0.02, 1)]),
                           ("0.50", [(4.0, -0.014, 0), (8.0, 0.043, 1)])):
            files.append(self.path("flutter", f"runs_M{mach}.csv"))
            write(files[-1], csv_text("mach,u_star,growth_rate,frequency,classification,hit_alpha_limit,steps",
                                      [(mach, u, s, 0.1, "damped", hit, 100) for u, s, hit in rows]))
        out = self.path("flutter", "flutter.svg")
        self.run_script("plot_flutter.py", *files, "--out", out, "--theodorsen", "6.2566")
        print(check(out, (5.8, 3.8), series=2, markers=[("points-", 5), ("points-0-limited", 1)],
                    texts=["M = 0.30", "M = 0.50", "Theodorsen, incompressible: 6.26"]))

    def test_loops(self):
        run = self.path("loops", "ct3")
        alpha = [4.86 + 2.44 * math.sin(2 * math.pi * n / 8) for n in range(25)]
        write(os.path.join(run, "series.csv"), csv_text(
            "t,alpha_deg,h_over_c,cl,cd,cm",
            [(n, a, 0, 0.1 * a + 0.01 * math.cos(n), 0, 0.002 * math.sin(n)) for n, a in enumerate(alpha)]))
        write_json(os.path.join(run, "summary.json"), {"name": "agard-ct3", "mach": 0.6, "steps_per_cycle": 8})
        write(self.path("loops", "landon.csv"),
              "# measured, as ../shared/data lays it out\nalpha_deg,CL,CM\n5.95,.7502,.0168\n6.97,.9064,.0297\n4.0,.5,.01\n")
        out = self.path("loops", "loops.svg")
        self.run_script("plot_loops.py", run, "--experiment", self.path("loops", "landon.csv"), "--out", out)
        print(check(out, (9.1, 4.5), series=4,
                    markers=[("series-cl-measured", 3), ("series-cm-measured", 3)],
                    texts=["Euler (last cycle, 9 rows)", "experiment (landon.csv), in file order",
                           "1", "2", "3"]))
        self.run_script("plot_loops.py", run)  # RUN_DIR/loops.svg, without measured points
        print(check(os.path.join(run, "loops.svg"), (9.1, 4.5), series=2))

    def test_boundary(self):
        run = self.path("boundary", "dip")
        write(os.path.join(run, "boundary.csv"), csv_text(
            "mach,flutter_speed_index,u_star,frequency_ratio,branch",
            [(0.7, 1.38, 10.7, 1.3, 1), (0.8, 0.83, 6.5, 1.0, 1), (0.85, 0.50, 3.9, 0.8, 1),
             (0.85, 1.6, 12.4, 0.9, 2)]))
        write(os.path.join(run, "runs.csv"), csv_text(
            "mach,u_star,growth_rate,frequency,classification,hit_alpha_limit,steps,flow_failure",
            [(m, u, s, 0.3, "damped", 0, 600, "") for m, u, s in
             ((0.7, 5, -0.01), (0.7, 12, 0.01), (0.8, 5, -0.01), (0.8, 8, 0.02), (0.85, 3, -0.01),
              (0.85, 5, 0.01))]))
        write_json(os.path.join(run, "summary.json"),
                   {"name": "isogai-a-dip", "mu": 60.0, "dip": {"mach": 0.85, "flutter_speed_index": 0.5}})
        out = self.run_script("plot_boundary.py", run)
        self.assertIn("4 crossings, 6 runs", out)
        print(check(os.path.join(run, "boundary.svg"), (7.8, 4.0), series=4,
                    markers=[("series-runs", 6), ("series-runs-growing", 3), ("series-crossings", 4)],
                    texts=["dip $V_f$ 0.500 at $M$ 0.85"]))
        self.run_script("plot_boundary.py", run, "--out", self.path("boundary", "dip.pdf"))
        print(check(self.path("boundary", "dip.pdf"), (7.8, 4.0)))

    def test_flexible(self):
        flexible, rigid = self.path("flexible", "pp"), self.path("flexible", "pp-rigid")
        flexible_run(flexible, "flexible", snapshots=7)
        flexible_run(rigid, "rigid", snapshots=0, failed=True)
        out = self.path("flexible", "shapes.svg")
        self.run_script("plot_flexible.py", "shapes", flexible, "--amplify", "10", "--out", out)
        print(check(out, (6.7, 4.6), series=1 + 4, texts=["t = 3 c/a_inf", "undeformed, t = 0"]))
        self.run_script("plot_flexible.py", "shapes", flexible, "--amplify", "10", "--times", "1,2.4",
                        "--out", out)
        print(check(out, (6.7, 4.6), series=1 + 2, texts=["t = 1 c/a_inf", "t = 2.5 c/a_inf"]))
        out = self.path("flexible", "normal.svg")
        self.run_script("plot_flexible.py", "normal", flexible, "--out", out)
        print(check(out, (6.0, 4.4), series=2, texts=["upper surface (7 nodes)", "lower surface (7 nodes)"]))
        out = self.path("flexible", "phase.png")
        self.run_script("plot_flexible.py", "phase", flexible, rigid, "--out", out)
        print(check(out, (6.0, 5.0)))
        out = self.path("flexible", "phase.svg")
        self.run_script("plot_flexible.py", "phase", flexible, rigid, "--out", out)
        print(check(out, (6.0, 5.0), series=2, markers=[("series-", 2)],  # the start circles
                    texts=["pp (flexible), U* = 1.81", "pp-rigid (rigid), U* = 1.81"]))
        out = self.path("flexible", "compare.svg")
        self.run_script("plot_flexible.py", "compare", rigid, flexible, "--out", out)
        print(check(out, (6.0, 4.4), series=2, texts=["Pitch response, rigid and flexible airfoil, U* = 1.81"]))

    def test_an_unknown_extension_is_refused(self):
        run = self.path("refused", "u4")
        response_run(run, 4, -0.01)
        result = subprocess.run([sys.executable, os.path.join(self.scripts, "plot_response.py"), run,
                                 "--out", self.path("refused", "response.jpg")],
                                capture_output=True, text=True, timeout=120)
        self.assertNotEqual(result.returncode, 0)
        self.assertIn(".svg, .png, .pdf", result.stderr)


def main():
    if len(sys.argv) > 1 and sys.argv[1] == "check":
        ap = argparse.ArgumentParser(prog="plots_test.py check")
        ap.add_argument("figure")
        ap.add_argument("--size", required=True, help="WxH in inches")
        ap.add_argument("--series", type=int)
        ap.add_argument("--markers", action="append", default=[], metavar="PREFIX=N")
        ap.add_argument("--text", action="append", default=[])
        args = ap.parse_args(sys.argv[2:])
        size = tuple(float(v) for v in args.size.split("x"))
        markers = [(p, int(n)) for p, _, n in (m.partition("=") for m in args.markers)]
        try:
            print(check(args.figure, size, args.series, markers, args.text))
        except AssertionError as e:
            sys.exit(f"FAILED: {e}")
        return
    EveryScriptsFigureReadsBack.scripts = sys.argv[1]
    unittest.main(argv=[sys.argv[0], "-v"])


if __name__ == "__main__":
    main()
