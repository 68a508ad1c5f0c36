#!/usr/bin/env python3
"""Test (a): every shape's scene builds, settles and starts to discharge, with the geometry
W and L ask for, checked from the data LAMMPS wrote (not from the script).

For each shape, bar8 at bar_thick 3 and ellipse2 at ell_centres 1: inputs/in.silo with 250
soft grains, W = 6, L = 3.2, tmax = 4 (two chunks). Checks, per case:
  - LAMMPS exits 0 and writes scene.done (status maxtime) and the settle line of the log
    with a kinetic energy per grain below ke_settle;
  - scene.frozen.txt (dump of the frozen grains at the opening, %.17g): the floor (type 2)
    lies on the exit plane, its clear gap between the envelopes of the two grains beside
    the exit is W (to 1e-9) and is centred at x = 17; the obstacle (type 3) has its lowest
    envelope point L above the exit plane (to 1e-9), the envelope width and height of the
    shape and is centred at x = 17; none has no obstacle grain; no lid grain (type 4) left;
  - scene.series.txt: the header names the scene, the columns are those of inputs/series.tsv
    after TimeStep (for none the obstacle's stand-ins, all zero); the surface column (the free
    surface above the obstacle's top) never rises by a grain, and at the opening obstacle top +
    surface is the same pile top in every scene to 1.5 d (an obstacle with surface 0 reaches
    above it); the first row
    is step 0 at time 0 with nothing counted, time = step*dt, rows every tout = 0.1, the
    count never decreases and grains have left (count > 0) by the end;
  - grains touch the obstacle (contacts > 0 with a non-zero force) unless none;
  - with profiles on (circle, triangle, none): the load profile (not for none) and the exit
    profile, one block per tprof with the asked bins; without: no such files.
Runtime: about 35 s of CPU on one core. Work files go to a temporary directory ($SILO_TEST_TMP),
removed when every check passed unless $SILO_TEST_KEEP is set.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import (COL, Checks, IN_SILO, SHAPES, find_lmp, read_dump, read_kv,  # noqa: E402
                    read_series, run, series_header, workdir)

W, L, YEXIT, XEXIT = 6, 3.2, 0.0, 17.0
TOL = 1e-9
PROFILED = ("circle", "triangle", "none")  # the optional profile outputs on; off for the rest
PROFILE_VARS = ["-var", "profiles", "12", "-var", "tprof", "2"]
# every shape at its defaults, a bar made thicker and an ellipse by its centres:
# name -> (shape, style, width, height, vars)
CASES = {s: (s, *v, {}) for s, v in SHAPES.items()}
CASES["bar8_thick3"] = ("bar8", "bar", 8.0, 3.0, {"bar_thick": "3"})
CASES["ellipse2_centres"] = ("ellipse2", "ellipse", 5.62, 4.62 * 3.146 + 1, {"ell_centres": "1"})


def read_blocks(path):
    """fix ave/time mode vector file: [(step, [rows])]."""
    blocks = []
    for line in open(path):
        f = line.split()
        if not f or line.startswith("#"):
            continue
        if len(f) == 2:
            blocks.append((int(f[0]), []))
        else:
            blocks[-1][1].append([float(v) for v in f[1:]])
    return blocks


def check_profiles(c, d, shape, style):
    """The profile files exist exactly when asked, with one block per tprof of the right rows."""
    prof, ex = os.path.join(d, "scene.profile.txt"), os.path.join(d, "scene.exit.txt")
    if shape not in PROFILED:
        c.check(not os.path.exists(prof) and not os.path.exists(ex),
                f"{shape}: no profile files unless asked")
        return
    dt_steps = None
    if style == "none":
        c.check(not os.path.exists(prof), f"{shape}: no obstacle, no load profile")
    else:
        b = read_blocks(prof)
        c.check(len(b) == 2 and all(len(r) == 12 and all(len(x) == 9 for x in r) for _, r in b)
                and any(x[3] < 0 for x in b[-1][1]),
                f"{shape}: load profile, 2 blocks (t = 2, 4) of 12 bins x 9 columns, loaded bins")
        dt_steps = [s for s, _ in b]
    e = read_blocks(ex)
    xs = [x[0] for x in e[0][1]] if e else []
    c.check(len(e) == 2 and all(len(r) == 12 for _, r in e) and
            all(abs(x - (XEXIT - 0.5 * W + 0.25 + 0.5 * k)) < 1e-9 for k, x in enumerate(xs)) and
            all(x[2] < 0.0 for x in e[-1][1]) and (dt_steps in (None, [s for s, _ in e])),
            f"{shape}: exit profile, 2 blocks of 12 cells centred across the exit, grains falling")


def main():
    lmp = find_lmp()
    c = Checks("test_scene_shapes")
    surface = {}  # name -> (obstacle top, surface height at the opening)
    root = workdir("silo-shapes-")
    c.cleanup.append(root)
    print(f"work directory {root}; LAMMPS {lmp}")
    for name, (shape, style, width, height, extra) in CASES.items():
        d = os.path.join(root, name)
        os.makedirs(d)
        r = run([lmp, "-in", IN_SILO, "-log", "scene.boot.log", "-screen", "none",
                 "-var", "shape", shape, "-var", "W", str(W), "-var", "L", str(L),
                 "-var", "ngrains", "250", "-var", "tmax", "4", "-var", "seed", "7",
                 "-var", "out", "scene"] + (PROFILE_VARS if shape in PROFILED else []) +
                [a for k, v in extra.items() for a in ("-var", k, v)],
                cwd=d, timeout=300)
        if not c.check(r.returncode == 0 and os.path.exists(os.path.join(d, "scene.done")),
                       f"{name}: LAMMPS ran to the end (rc {r.returncode}, scene.done)"):
            print(r.stdout[-2000:], r.stderr[-2000:])
            continue
        done = read_kv(os.path.join(d, "scene.done"))
        c.check(done.get("status") == "maxtime", f"{name}: status {done.get('status')} "
                "(maxtime expected after 4 time units)")
        log = open(os.path.join(d, "scene.log")).read()
        settle = [l for l in log.splitlines() if l.startswith("SiloCSD: settled at")]
        ok = bool(settle)
        if ok:
            ke, thr = float(settle[-1].split()[-3]), float(settle[-1].split()[-1])
            ok = ke < thr
        c.check(ok, f"{name}: settled ({settle[-1][9:] if settle else 'no settle line'})")

        grains = read_dump(os.path.join(d, "scene.frozen.txt"))
        floor = [g for g in grains if g["type"] == 2]
        obs = [g for g in grains if g["type"] == 3]
        lid = [g for g in grains if g["type"] == 4]
        c.check(all(abs(g["y"] - YEXIT) < TOL for g in floor) and len(floor) > 0,
                f"{name}: {len(floor)} floor grains, all centred on the exit plane y = {YEXIT}")
        left = max((g for g in floor if g["x"] < XEXIT), key=lambda g: g["x"])
        right = min((g for g in floor if g["x"] > XEXIT), key=lambda g: g["x"])
        gap = (right["x"] - right["radius"]) - (left["x"] + left["radius"])
        mid = 0.5 * ((right["x"] - right["radius"]) + (left["x"] + left["radius"]))
        c.check(abs(gap - W) < TOL and abs(mid - XEXIT) < TOL,
                f"{name}: floor gap {gap:.12g} == W = {W}, centred at {mid:.12g}")
        c.check(not lid, f"{name}: the lid is gone ({len(lid)} type-4 grains)")
        if style == "none":
            c.check(not obs, f"{name}: no obstacle grains ({len(obs)})")
        else:
            lo = min(g["y"] - g["radius"] for g in obs)
            hi = max(g["y"] + g["radius"] for g in obs)
            xl = min(g["x"] - g["radius"] for g in obs)
            xh = max(g["x"] + g["radius"] for g in obs)
            c.check(abs((lo - YEXIT) - L) < TOL,
                    f"{name}: lowest envelope point - yexit = {lo - YEXIT:.12g} == L = {L}")
            c.check(abs((xh - xl) - width) < TOL and abs((hi - lo) - height) < TOL,
                    f"{name}: envelope {xh - xl:.12g} x {hi - lo:.12g} == {width:.6g} x "
                    f"{height:.6g}")
            c.check(abs(0.5 * (xl + xh) - XEXIT) < TOL,
                    f"{name}: centred at x = {0.5 * (xl + xh):.12g}")

        header, cols, rows = read_series(os.path.join(d, "scene.series.txt"))
        want = series_header(obstacle=style != "none")
        c.check(cols == want, f"{name}: series columns {' '.join(cols or [])}")
        fields = " ".join(f"{k}={v}" for k, v in ({"bar_thick": "1", "ell_centres": "0"} |
                                                   extra).items())
        c.check(f"shape={shape} W={W:g} L={L:g}" in header[0] and "t0=0" in header[0] and
                f" {fields} " in header[0],
                f"{name}: series header names the scene, {fields} and t0")
        T, N, H = COL["time"], COL["count"], COL["surface"]
        FX, FY, NC = COL["force_x"], COL["force"], COL["contacts"]
        c.check(rows and rows[0][0] == 0 and rows[0][T] == 0 and rows[0][N] == 0,
                f"{name}: first row is the opening (step 0, time 0, 0 counted)")
        dt = float(header[0].split(" dt=")[1].split()[0])
        steps_ok = all(abs(r[T] - r[0] * dt) < 1e-9 for r in rows)
        spacing = {round(rows[i + 1][T] - rows[i][T], 9) for i in range(len(rows) - 1)}
        c.check(steps_ok and spacing == {0.1} and abs(rows[-1][T] - 4) < 1e-9,
                f"{name}: {len(rows)} rows, time = step*dt, every 0.1, last at t = "
                f"{rows[-1][T]:g}")
        counts = [r[N] for r in rows]
        c.check(all(b >= a for a, b in zip(counts, counts[1:])) and counts[-1] > 0,
                f"{name}: discharge started: {counts[-1]:g} grains out, count never decreases")
        # the free surface above the obstacle's top only comes down (within a grain's rattling)
        # as the silo discharges; its height at the opening is compared across the scenes below
        hs = [r[H] for r in rows]
        c.check(hs and all(b <= a + 1 for a, b in zip(hs, hs[1:])),
                f"{name}: free surface {hs[0]:.4g} above the obstacle's top at the opening, "
                f"{hs[-1]:.4g} at the end, never rising by a grain" if hs else
                f"{name}: no surface height")
        if hs:
            surface[name] = (YEXIT + 0.5 if style == "none" else hi, hs[0])
        check_profiles(c, d, shape, style)
        if style == "none":
            stand_ins = [i for i, n in enumerate(cols) if n not in series_header()]
            c.check(stand_ins and all(r[i] == 0 for r in rows for i in stand_ins),
                    f"{name}: obstacle columns {stand_ins} 0")
        else:
            touched = [r for r in rows if r[NC] > 0 and (r[FX] != 0 or r[FY] != 0)]
            c.check(bool(touched), f"{name}: grains touch the obstacle and push it in "
                    f"{len(touched)} of {len(rows)} rows (first: F = ({touched[0][FX]:.4g}, "
                    f"{touched[0][FY]:.4g}), {touched[0][NC]:g} in contact)" if touched else
                    f"{name}: no grain ever touches the obstacle")
    # Every scene holds the same grains, so the pile's top (obstacle top + surface height, where
    # the pile covers the obstacle) is the same to within what the obstacle displaces (1.5 d),
    # and where the height is 0 the obstacle reaches above that top.
    covered = sorted(top + h for top, h in surface.values() if h > 0)
    if covered:
        pile = covered[len(covered) // 2]
        for name, (top, h) in surface.items():
            c.check(abs(top + h - pile) < 1.5 if h > 0 else top > pile - 1.5,
                    f"{name}: obstacle top {top:.4g}, free surface {h:.4g} above it: pile top "
                    f"{top + h:.4g}" + (" (obstacle not covered)" if h == 0 else "") +
                    f", median pile top {pile:.4g}")
    c.done()


if __name__ == "__main__":
    main()
