#!/usr/bin/env python3
"""Test (b): a scene killed halfway and resumed by the sweep runner gives the same result
files as an uninterrupted run.

One scene (circle, W = 6, L = 3.2, 300 soft grains, discharge to t = 16 in chunks of 4):
  R1: inputs/sweep --mode serial, uninterrupted;
  R2: the same sweep, SIGKILLed with its LAMMPS (a crash: no clean-up, a stale lock) in the
      middle of a chunk after t = 4, restarted, interrupted again with SIGINT (the runner
      stops LAMMPS itself) after t = 8, and restarted to the end.
Checks: R2 was really interrupted twice mid-run and resumed from restart files (ledger);
scene.series.txt, scene.final.txt (the grains left at the end) and the count are identical
in R1 and R2 (byte for byte); the series is continuous (one row per output step, no repeat,
no gap, counts never decreasing, time = step*dt); scene.done differs only in its segment
count; no part file or stale lock is left; the wall time of every invocation is recorded.
Runtime: about 30 s on one core.
"""

import os
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import COL, Checks, SWEEP, find_lmp, read_kv, read_series, workdir  # noqa: E402

SCENE = "circle_W6_L3.2_s3"
VARS = "ngrains=300 tmax=16 tchunk=4"
CHUNK_ROWS = 40  # series rows per restart chunk: tchunk / tout = 4 / 0.1


def sweep_cmd(grid, runs, lmp):
    return [sys.executable, SWEEP, "--grid", grid, "--runs", runs, "--mode", "serial",
            "--no-analysis", "--lmp", lmp, "--progress-every", "1"]


def progress_time(path):
    try:
        return float(open(path).read().split("\n")[-2].split()[1])
    except (OSError, IndexError, ValueError):
        return -1.0


def wait_until(cond, timeout):
    t0 = time.time()
    while time.time() - t0 < timeout:
        if cond():
            return True
        time.sleep(0.02)
    return False


def latest_restart(d):
    if not os.path.isdir(d):
        return -1
    steps = [int(f.split(".")[2]) for f in os.listdir(d)
             if f.startswith("scene.restart.") and f.count(".") == 2]
    return max(steps) if steps else -1


def last_series_step(path):
    try:
        rows = [l for l in open(path).read().splitlines() if l and not l.startswith("#")]
        return int(rows[-1].split()[0])
    except (OSError, IndexError):
        return -1


def descendants(pid):
    """Pids of the processes below pid (from /proc), deepest last."""
    kids = {}
    for e in os.listdir("/proc"):
        if e.isdigit():
            try:
                stat = open(f"/proc/{e}/stat").read()
                ppid = int(stat.rsplit(")", 1)[1].split()[1])
                kids.setdefault(ppid, []).append(int(e))
            except (OSError, ValueError, IndexError):
                pass
    out, todo = [], [pid]
    while todo:
        for k in kids.get(todo.pop(), []):
            out.append(k)
            todo.append(k)
    return out


def rows_after(d, step):
    """Series rows (final or part file) written after the given step."""
    n = 0
    for name in ("scene.series.txt", "scene.series.part.txt"):
        try:
            for l in open(os.path.join(d, name)).read().splitlines():
                f = l.split()
                n += bool(f) and not l.startswith("#") and f[0].isdigit() and int(f[0]) > step
        except OSError:
            pass
    return n


def mid_chunk(d, prog, tmin):
    """Past tmin, and the newest restart is followed by a few rows but far from the next one
    (a chunk is CHUNK_ROWS rows): the signal then lands between two restarts on any machine
    speed, instead of after a fixed sleep that a fast machine outruns."""
    k = rows_after(d, latest_restart(d))
    return progress_time(prog) >= tmin and latest_restart(d) >= 0 and 1 <= k <= CHUNK_ROWS // 2


def interrupt(c, cmd, d, tmin, sig, label):
    """Start the sweep, wait until the scene is past tmin and inside the next chunk, signal."""
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                         start_new_session=True)
    prog = os.path.join(d, "scene.progress.txt")
    ok = wait_until(lambda: mid_chunk(d, prog, tmin), 180)
    if sig == signal.SIGKILL:  # the runner and its LAMMPS (own session) die at once
        below = descendants(p.pid)
        os.kill(p.pid, signal.SIGKILL)
        for k in below:
            try:
                os.kill(k, signal.SIGKILL)
            except ProcessLookupError:
                pass
    else:
        os.kill(p.pid, sig)  # the runner stops LAMMPS and records the invocation
    out, _ = p.communicate(timeout=60)
    rs, ls = latest_restart(d), last_series_step(os.path.join(d, "scene.series.txt"))
    part = last_series_step(os.path.join(d, "scene.series.part.txt"))
    c.check(ok and not os.path.exists(os.path.join(d, "scene.done")),
            f"{label}: stopped by {sig.name} at t = {progress_time(prog):g} before the end")
    c.check(max(ls, part) > rs,
            f"{label}: the series had run past the newest restart (rows to step "
            f"{max(ls, part)}, restart at {rs}): the resume must cut them")
    return out


def main():
    lmp = find_lmp()
    c = Checks("test_sweep_resume")
    root = workdir("silo-resume-")
    c.cleanup.append(root)
    print(f"work directory {root}; LAMMPS {lmp}")
    grid = os.path.join(root, "grid.tsv")
    with open(grid, "w") as f:
        f.write("index\tshape\tW\tL\tseed\tvars\n1\tcircle\t6\t3.2\t3\t" + VARS + "\n")
    r1, r2 = os.path.join(root, "R1"), os.path.join(root, "R2")

    p = subprocess.run(sweep_cmd(grid, r1, lmp), capture_output=True, text=True, timeout=600)
    c.check(p.returncode == 0, f"R1: uninterrupted sweep exits 0 (rc {p.returncode})")
    d1, d2 = os.path.join(r1, SCENE), os.path.join(r2, SCENE)
    c.check(os.path.exists(os.path.join(d1, "scene.done")), "R1: scene.done written")

    interrupt(c, sweep_cmd(grid, r2, lmp), d2, 4.0, signal.SIGKILL, "R2 first run")
    c.check(os.path.exists(os.path.join(d2, "scene.lock")),
            "R2: the killed runner left its lock behind (stale)")
    interrupt(c, sweep_cmd(grid, r2, lmp), d2, 8.0, signal.SIGINT, "R2 second run")
    p = subprocess.run(sweep_cmd(grid, r2, lmp), capture_output=True, text=True, timeout=600)
    c.check(p.returncode == 0, f"R2: third run completes (rc {p.returncode})")
    if not os.path.exists(os.path.join(d2, "scene.done")):
        print(p.stdout[-3000:], p.stderr[-3000:])
        c.done()

    for name in ("scene.series.txt", "scene.final.txt"):
        a, b = open(os.path.join(d1, name), "rb").read(), open(os.path.join(d2, name), "rb").read()
        c.check(a == b, f"{name} identical in R1 and R2 ({len(a)} bytes)")
    k1, k2 = read_kv(os.path.join(d1, "scene.done")), read_kv(os.path.join(d2, "scene.done"))
    c.check(k1.get("counted") == k2.get("counted") and k1.get("status") == k2.get("status"),
            f"count identical: {k1.get('counted')} vs {k2.get('counted')}, status "
            f"{k1.get('status')} vs {k2.get('status')}")
    c.check({k: v for k, v in k1.items() if k != "segments"} ==
            {k: v for k, v in k2.items() if k != "segments"} and k2.get("segments") != "1",
            f"scene.done equal but for segments ({k1.get('segments')} vs {k2.get('segments')})")

    header, cols, rows = read_series(os.path.join(d2, "scene.series.txt"))
    blocks = sum(1 for h in header if h.startswith("# Time-averaged"))
    steps = [int(r[0]) for r in rows]
    dt = float(header[0].split(" dt=")[1].split()[0])
    gaps = {b - a for a, b in zip(steps, steps[1:])}
    c.check(blocks == 1 and len(gaps) == 1 and steps[0] == 0,
            f"R2 series: one header block, {len(rows)} rows from step 0 every {gaps} steps "
            "(no repeated or missing row)")
    T, N = COL["time"], COL["count"]
    c.check(all(abs(r[T] - r[0] * dt) < 1e-9 for r in rows) and abs(rows[-1][T] - 16) < 1e-6,
            f"R2 series: time = step*dt, ends at t = {rows[-1][T]:g}")
    c.check(all(b[N] >= a[N] for a, b in zip(rows, rows[1:])),
            "R2 series: the count never decreases (carried across the resumes)")
    c.check(not os.path.exists(os.path.join(d2, "scene.series.part.txt"))
            and not os.path.exists(os.path.join(d2, "scene.lock")),
            "R2: no part file and no lock left")

    ledger = [l.split("\t") for l in open(os.path.join(r2, "sweep", "walltime.tsv"))
              .read().splitlines()[1:]]
    mine = [l for l in ledger if l[0] == SCENE]
    resumed = [int(l[5]) for l in mine if l[5].isdigit() and int(l[5]) > 0]
    killed = [l for l in mine if l[8].startswith("killed")]
    c.check(len(mine) == 3 and len(killed) == 1 and len(resumed) == 2
            and mine[-1][8].startswith("done"),
            f"R2 ledger: {len(mine)} invocations ({[l[8].split()[0] for l in mine]}), the "
            f"killed one's wall time taken from its last write, resumed from steps {resumed}, "
            f"wall times {[l[2] for l in mine]} s")
    c.check(os.path.exists(os.path.join(d2, "scene.wall")),
            f"R2: total wall time {open(os.path.join(d2, 'scene.wall')).read().split()[0]} s "
            "in scene.wall")
    c.done()


if __name__ == "__main__":
    main()
