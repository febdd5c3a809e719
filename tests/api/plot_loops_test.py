#!/usr/bin/python3
"""scripts/plot_loops.py on a real run: a one-cycle agard-ct3 of 24 steps on a 96 x 33 grid
(on 80 x 25 this case diverges at the trailing edge), plotted with a two-point experiment
file; the SVG must parse, be of the figure's size and hold both loops (of the cycle's 25
rows), both sets of points and their numbers (plots_test.check reads it back).

    plot_loops_test.py AEROEL_BINARY PLOT_LOOPS_SCRIPT
"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plots_test import check  # noqa: E402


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
        # 25 rows: the last (only) cycle, closed; the points numbered 1 and 2.
        print(check(os.path.join(run, "loops.svg"), (9.1, 4.5), series=4,
                    markers=[("series-cl-measured", 2), ("series-cm-measured", 2)],
                    texts=["Euler (last cycle, 25 rows)", "1", "2"]))


if __name__ == "__main__":
    main()
