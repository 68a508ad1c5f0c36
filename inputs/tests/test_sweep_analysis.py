#!/usr/bin/env python3
"""`inputs/sweep --analysis-only` refreshes every finished scene of a runs directory, also those
that another invocation made (--replicas, another grid), so that no table of an older csd is
left beside the new ones for docs/reproduction/collect.sh to merge.

A runs directory with two finished scenes written by hand (a synthetic series at a known steady
rate of 8 grains per time unit and a load falling at 2 per time unit): circle_W6_L7.9_s15, a row
of the one-row grid, and circle_W6_L7.9_s100015, its replica (seed + 100000), which the grid
does not list. Checks: both scene.run.csv are written, with the seed of the scene and Q = 8 and
dF/dt = -2 to 1e-9 (an exact line: the fits are exact); the sweep's scenes.tsv lists both.
"""

import csv
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import COL, Checks, SWEEP, series_header, workdir  # noqa: E402

RATE, DFDT, TOUT, ROWS = 8.0, -2.0, 0.1, 1000


def fake_scene(runs, name, seed):
    d = os.path.join(runs, name)
    os.makedirs(d)
    with open(os.path.join(d, "scene.series.txt"), "w") as f:
        f.write(f"# SiloCSD scene shape=circle W=6 L=7.9 seed={seed} ngrains=1900\n")
        f.write("# " + " ".join(series_header()) + "\n")
        for i in range(ROWS):
            t = i * TOUT
            value = {"time": f"{t:.6g}", "count": f"{RATE * t:.10g}",
                     "force": f"{-300 - DFDT * t:.10g}", "contacts": "10",
                     "surface": f"{40 - t * 0.02:.6g}"}
            row = [str(i)] + ["0"] * len(COL)
            for role, v in value.items():
                row[COL[role]] = v
            f.write(" ".join(row) + "\n")
    with open(os.path.join(d, "scene.done"), "w") as f:
        f.write("status=empty\ntime=100\ncounted=800\nremaining=1100\nsegments=1\n")


def main():
    c = Checks("sweep --analysis-only")
    csd = os.environ.get("SILO_CSD")
    if not csd:
        print("SILO_CSD is not set: give the csd binary")
        return 2
    root = workdir("sweep-analysis")
    c.cleanup.append(root)
    runs = os.path.join(root, "runs")
    grid = os.path.join(root, "grid.tsv")
    with open(grid, "w") as f:
        f.write("index\tshape\tW\tL\tseed\n1\tcircle\t6\t7.9\t15\n")
    fake_scene(runs, "circle_W6_L7.9_s15", 15)
    fake_scene(runs, "circle_W6_L7.9_s100015", 100015)
    r = subprocess.run([sys.executable, SWEEP, "--grid", grid, "--runs", runs, "--analysis-only",
                        "--csd", csd], capture_output=True, text=True)
    c.check(r.returncode == 0, f"the sweep ran (exit {r.returncode}: {r.stderr[-300:]})")
    for name, seed in (("circle_W6_L7.9_s15", 15), ("circle_W6_L7.9_s100015", 100015)):
        out = os.path.join(runs, name, "scene.run.csv")
        if not os.path.exists(out):
            c.check(False, f"{name}: scene.run.csv written")
            continue
        row = next(csv.DictReader(open(out)))
        c.check(int(row["seed"]) == seed, f"{name}: seed {row['seed']} == {seed}")
        c.check(abs(float(row["Q"]) - RATE) < 1e-9, f"{name}: Q {row['Q']} == {RATE}")
        c.check(abs(float(row["dFdt"]) - DFDT) < 1e-9, f"{name}: dF/dt {row['dFdt']} == {DFDT}")
    listed = open(os.path.join(runs, "sweep", "scenes.tsv")).read()
    c.check("circle_W6_L7.9_s100015" in listed and "circle_W6_L7.9_s15" in listed,
            "the sweep's scenes.tsv lists the grid's scene and the replica")
    return c.done()


if __name__ == "__main__":
    sys.exit(main())
