#!/usr/bin/env python3
"""scripts/plot_loops.py on a real run: a one-cycle agard-ct3 of 24 steps on a 96 x 33 grid
(on 80 x 25 this case diverges at the trailing edge), plotted with a two-point experiment
file; the SVG must parse as XML and hold both loops, both sets of points and their numbers.

    plot_loops_test.py AEROEL_BINARY PLOT_LOOPS_SCRIPT
"""
import os
import subprocess
import sys
import tempfile
import xml.dom.minidom


def main():
    aeroel, script = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as work:
        run = os.path.join(work, "ct3")
        subprocess.run([aeroel, "run", "--preset", "agard-ct3", "--set", "grid.points_around=96",
                        "--set", "grid.points_normal=33", "--set", "motion.cycles=1",
                        "--set", "motion.steps_per_cycle=24", "--out", run],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        experiment = os.path.join(work, "experiment.csv")
        with open(experiment, "w") as f:
            f.write("# two points, as the Landon file is laid out\nalpha_deg,CL,CM\n"
                    "5.95,.7502,.0168\n6.97,.9064,.0297\n")
        subprocess.run([sys.executable, script, run, "--experiment", experiment], check=True,
                       stdout=subprocess.DEVNULL)
        svg = xml.dom.minidom.parse(os.path.join(run, "loops.svg"))
        lines = svg.getElementsByTagName("polyline")
        circles = svg.getElementsByTagName("circle")
        assert len(lines) == 2, f"{len(lines)} loops"
        # 25 rows: the last (only) cycle, closed.
        assert all(len(l.getAttribute("points").split()) == 25 for l in lines)
        assert len(circles) == 2 * 2 + 1, f"{len(circles)} circles"  # + the legend's
        texts = [t.firstChild.data for t in svg.getElementsByTagName("text") if t.firstChild]
        assert texts.count("1") >= 2 and texts.count("2") >= 2, texts
        print("loops.svg: 2 loops of 25 points, 2 x 2 experimental points")


if __name__ == "__main__":
    main()
