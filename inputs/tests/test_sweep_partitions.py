#!/usr/bin/env python3
"""Test (c): two LAMMPS partitions under `mpirun -np 2` run two scenes and both complete.

inputs/sweep --mode partitions --np 2 on a two-row grid (triangle W = 6 L = 3.2 and none
W = 6; 200 soft grains, discharge to t = 6): one `mpirun -np 2 lmp -partition 2x1` with one
scene per partition. Checks: the runner exits 0; the batch ran on 2 partitions (universe
log); each scene has scene.done with status maxtime, a series from step 0 to t = 6 every 0.1
with the scene's own header and columns, grains out, its own log and frozen-grain dump; the
ledger has one partitions-mode line per scene; a partition's result is the same as a serial
run of the same scene (bit for bit: one rank each). Needs mpirun (Open MPI: run as root gets
--allow-run-as-root). Runtime: about 40 s (two cores busy for ~10 s).
"""

import glob
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import (COL, Checks, IN_SILO, SWEEP, find_lmp, read_kv, read_series,  # noqa: E402
                    series_header, workdir)

ROWS = [(1, "triangle", "6", "3.2", 11), (2, "none", "6", "0", 12)]
VARS = "ngrains=200 tmax=6"


def main():
    lmp = find_lmp()
    c = Checks("test_sweep_partitions")
    mpirun = os.environ.get("SILO_MPIRUN", "mpirun")
    if not shutil.which(mpirun.split()[0]):
        print(f"test_sweep_partitions: no {mpirun}; cannot test partitions")
        sys.exit(1)
    root = workdir("silo-partitions-")
    c.cleanup.append(root)
    print(f"work directory {root}; LAMMPS {lmp}; launcher {mpirun}")
    grid = os.path.join(root, "grid.tsv")
    with open(grid, "w") as f:
        f.write("index\tshape\tW\tL\tseed\tvars\n")
        for i, sh, W, L, seed in ROWS:
            f.write(f"{i}\t{sh}\t{W}\t{L}\t{seed}\t{VARS}\n")
    runs = os.path.join(root, "runs")
    p = subprocess.run([sys.executable, SWEEP, "--grid", grid, "--runs", runs, "--mode",
                        "partitions", "--np", "2", "--no-analysis", "--lmp", lmp, "--mpirun",
                        mpirun, "--progress-every", "5"],
                       capture_output=True, text=True, timeout=900)
    c.check(p.returncode == 0, f"sweep --mode partitions --np 2 exits 0 (rc {p.returncode})")
    if p.returncode != 0:
        print(p.stdout[-3000:], p.stderr[-3000:])
    batches = glob.glob(os.path.join(runs, "sweep", "batch-*"))
    c.check(len(batches) == 1, f"one mpirun batch for the two scenes ({len(batches)})")
    if batches:
        cmdline = open(os.path.join(batches[0], "stdout")).readline()
        ulog = open(os.path.join(batches[0], "universe.log")).read()
        c.check("-np 2" in cmdline and "-partition 2x1" in cmdline,
                f"batch command: {cmdline[2:].strip()[:140]}")
        c.check("Running on 2 partitions" in ulog, "universe log: running on 2 partitions")
        drv = open(os.path.join(batches[0], "driver.in")).read()
        snaps = glob.glob(os.path.join(runs, "sweep", "inputs", "in.silo.*"))
        c.check(len(snaps) == 1 and open(snaps[0], "rb").read() == open(IN_SILO, "rb").read()
                and snaps[0] in drv,
                "the partitions read a snapshot of in.silo (LAMMPS re-reads its input at "
                "every jump: editing inputs/in.silo cannot reach running scenes)")
    names = []
    for i, sh, W, L, seed in ROWS:
        name = f"none_W{W}_s{seed}" if sh == "none" else f"{sh}_W{W}_L{L}_s{seed}"
        names.append(name)
        d = os.path.join(runs, name)
        ok = os.path.exists(os.path.join(d, "scene.done"))
        c.check(ok, f"{name}: scene.done written")
        if not ok:
            continue
        done = read_kv(os.path.join(d, "scene.done"))
        c.check(done.get("status") == "maxtime" and float(done["time"]) == 6,
                f"{name}: status {done.get('status')} at t = {done.get('time')}")
        header, cols, rows = read_series(os.path.join(d, "scene.series.txt"))
        T, N = COL["time"], COL["count"]
        c.check(f"shape={sh} W={W} L={L} seed={seed}" in header[0]
                and cols == series_header(obstacle=sh != "none"),
                f"{name}: series header of this scene, {len(cols)} columns")
        c.check(rows[0][0] == 0 and abs(rows[-1][T] - 6) < 1e-9 and len(rows) == 61
                and rows[-1][N] > 0 and int(float(done["counted"])) == int(rows[-1][N]),
                f"{name}: {len(rows)} rows to t = {rows[-1][T]:g}, {rows[-1][N]:g} grains out "
                "(= scene.done)")
        c.check(all(os.path.exists(os.path.join(d, f)) for f in
                    ("scene.log", "scene.frozen.txt", "scene.final.txt", "scene.args")),
                f"{name}: its own log, frozen-grain dump, final dump and args file")
    ledger = [l.split("\t") for l in
              open(os.path.join(runs, "sweep", "walltime.tsv")).read().splitlines()[1:]]
    c.check(sorted(l[0] for l in ledger if l[3] == "partitions" and l[8].startswith("done"))
            == sorted(names), f"ledger: one partitions line per scene, wall times "
            f"{[l[2] for l in ledger]} s")

    # the same scene alone, serially: a partition is an ordinary one-rank run
    ser = os.path.join(root, "serial")
    p = subprocess.run([sys.executable, SWEEP, "--grid", grid, "--runs", ser, "--index", "1",
                        "--mode", "serial", "--no-analysis", "--lmp", lmp],
                       capture_output=True, text=True, timeout=600)
    a = open(os.path.join(runs, names[0], "scene.series.txt"), "rb").read()
    b = open(os.path.join(ser, names[0], "scene.series.txt"), "rb").read() \
        if p.returncode == 0 else b""
    c.check(a == b, f"{names[0]}: the partition's series equals a serial run's ({len(a)} bytes)")
    c.done()


if __name__ == "__main__":
    main()
