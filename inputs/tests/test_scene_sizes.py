#!/usr/bin/env python3
"""Test: in.silo's scenes beyond the paper's size: silo width, grain size and polydispersity.

1. Set-up only (each scene stops at its first settle check, tsettle_max 0): the default scene,
   box_w 68, grain_d 0.5 and dispersity 0.2. Checks the grain count of the default rule
   ngrains = round(1900 (box_w/34)^2 / <d_g^2>), the floor's grain count from the geometry, the
   fix pour diameters, the contact time (proportional to the smallest grain at the same impact
   speed) and gamma_n (proportional to 1/grain_d^2: the same restitution).
2. A small grain_d 0.5 run (200 grains, 1 time unit of discharge): the floor, obstacle and moving
   grains are 0.5 d across, the floor is 56 grains with the exit gap W, the obstacle's envelope
   is still 8 d (96 grains), the mass counted per grain is pi/6 0.5^3, the title names the size.
3. A small polydisperse run (dispersity 0.2, 300 grains): the moving grains' diameters lie in
   [0.9, 1.1] with mean 1 and the standard deviation of a uniform distribution, 0.2/sqrt(12),
   within 4 standard errors; the frozen grains are 1 d.
4. balance 1 on one rank: a run stopped at t = 2 and resumed keeps its count of grains out.
Runtime: about 4 min on one core.
"""

import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import (COLUMN, IN_SILO, Checks, find_lmp, read_dump, read_series, run,  # noqa: E402
                    workdir)

W, L = 6, 6.3
TOL = 1e-9


def lmp(exe, d, *args):
    return run([exe, "-nocite", "-screen", "none", "-in", IN_SILO, "-var", "out", "scene",
                "-var", "W", str(W), "-var", "L", str(L), *args], d, timeout=600)


def setup_only(exe, root, name, *args):
    """The log of a scene stopped at its first settle check (0.01 time units of pouring)."""
    d = os.path.join(root, name)
    os.makedirs(d)
    lmp(exe, d, "-var", "tsettle_check", "0.01", "-var", "tsettle_max", "0", *args)
    with open(os.path.join(d, "scene.log"), errors="replace") as f:
        return f.read()


def field(log, pattern):
    m = re.search(pattern, log, re.M)
    return m.group(1) if m else None


def contact(log):
    """(t_contact, v_impact, gamma_n) as in.silo prints them."""
    tc = field(log, r"^SiloCSD: t_contact=(\S+) at v=")
    v = field(log, r"^SiloCSD: t_contact=\S+ at v=(\S+);")
    g = field(log, r"^SiloCSD: kn=\S+ kt=\S+ gamma_n=(\S+) ")
    return float(tc), float(v.rstrip(";")), float(g)


def setups(c, exe, root):
    logs = {
        "default": setup_only(exe, root, "default"),
        "box68": setup_only(exe, root, "box68", "-var", "box_w", "68"),
        "half": setup_only(exe, root, "half", "-var", "grain_d", "0.5"),
        "poly": setup_only(exe, root, "poly", "-var", "dispersity", "0.2"),
    }
    # 1900 (box_w/34)^2 / <d_g^2>, <d_g^2> = grain_d^2 (1 + dispersity^2/12)
    expect_n = {"default": 1900, "box68": 7600, "half": 7600, "poly": 1894}
    # touching grains outward from the gap: floor((box_w/2 - W/2) / grain_d) a side
    expect_floor = {"default": 28, "box68": 62, "half": 56, "poly": 28}
    for k, log in logs.items():
        n = field(log, r"^SiloCSD scene: shape=\S+ W=\S+ L=\S+ seed=\S+ ngrains=(\d+) ")
        c.check(n == str(expect_n[k]), f"{k}: ngrains {n} == {expect_n[k]}")
        fl = field(log, r"^fix obstacle floor: built a floor of (\d+) grains")
        c.check(fl == str(expect_floor[k]), f"{k}: floor of {fl} grains == {expect_floor[k]}")
    pour = {k: field(log, r"^fix +ins flow pour \d+ 1 1 region pour diam (\S+ \S+( \S+)?) dens")
            for k, log in logs.items()}
    c.check(pour["default"] == "one 1" and pour["half"] == "one 0.5" and
            pour["poly"] == "range 0.9 1.1", f"fix pour diameters {pour}")
    tc1, v1, g1 = contact(logs["default"])
    for k, dmin in (("half", 0.5), ("poly", 0.9)):
        tc, v, g = contact(logs[k])
        # Hertz: t_c ~ d (m_eff^2 / (K^2 v))^(1/5) ~ d v^(-1/5) at fixed kn
        ratio = (tc * v ** 0.2) / (tc1 * v1 ** 0.2)
        c.check(abs(ratio - dmin) < 1e-9, f"{k}: contact time / (that of d at the same impact "
                f"speed) = {ratio:.12g} == the smallest grain {dmin}")
    g_half = contact(logs["half"])[2]
    c.check(abs(g_half / g1 - 4) < 1e-9, f"half: gamma_n {g_half:.12g} == 4 x {g1:.12g}")
    c.check(abs(contact(logs["poly"])[2] / g1 - 1) < 1e-12, "poly: gamma_n that of d")


def half_run(c, exe, root):
    d = os.path.join(root, "half-run")
    os.makedirs(d)
    r = lmp(exe, d, "-var", "grain_d", "0.5", "-var", "ngrains", "200", "-var", "hpour", "10",
            "-var", "tmax", "1")
    if not c.check(r.returncode == 0 and os.path.exists(os.path.join(d, "scene.done")),
                   f"grain_d 0.5: ran to the end (rc {r.returncode})"):
        print(r.stdout[-2000:], r.stderr[-2000:])
        return
    frozen = read_dump(os.path.join(d, "scene.frozen.txt"))
    floor = [g for g in frozen if g["type"] == 2]
    obs = [g for g in frozen if g["type"] == 3]
    c.check(len(floor) == 56 and all(g["radius"] == 0.25 for g in floor),
            f"grain_d 0.5: {len(floor)} floor grains (56), radii {sorted({g['radius'] for g in floor})}")
    left = max((g for g in floor if g["x"] < 17), key=lambda g: g["x"])
    right = min((g for g in floor if g["x"] > 17), key=lambda g: g["x"])
    gap = (right["x"] - 0.25) - (left["x"] + 0.25)
    c.check(abs(gap - W) < TOL, f"grain_d 0.5: exit gap {gap:.12g} == W = {W}")
    xl = min(g["x"] - g["radius"] for g in obs)
    xh = max(g["x"] + g["radius"] for g in obs)
    lo = min(g["y"] - g["radius"] for g in obs)
    hi = max(g["y"] + g["radius"] for g in obs)
    # outline spacing 0.5 grain_d: 4 ceil((pi/2) (8 - 0.5)/2 / 0.25) = 96 grains
    c.check(len(obs) == 96 and all(g["radius"] == 0.25 for g in obs),
            f"grain_d 0.5: circle of {len(obs)} grains (96) of radius 0.25")
    c.check(abs(xh - xl - 8) < TOL and abs(hi - lo - 8) < TOL and abs(lo - L) < TOL,
            f"grain_d 0.5: obstacle envelope {xh - xl:.12g} x {hi - lo:.12g} from y = {lo:.12g} "
            f"(8 x 8 from L = {L})")
    moving = read_dump(os.path.join(d, "scene.final.txt"))
    radii = {g["radius"] for g in moving if g["type"] == 1}
    c.check(radii == {0.25}, f"grain_d 0.5: moving grains' radii {sorted(radii)} (0.25)")
    header, cols, rows = read_series(os.path.join(d, "scene.series.txt"))
    c.check("box_w=34 grain_d=0.5 dispersity=0 " in header[0], "grain_d 0.5: the title names "
            "box_w, grain_d and dispersity")
    last = rows[-1]
    n, m = last[cols.index(COLUMN["count"])], last[cols.index(COLUMN["mass"])]
    c.check(n > 0 and abs(m / n - math.pi / 6 * 0.125) < 1e-12,
            f"grain_d 0.5: counted mass per grain {m / n if n else 0:.12g} == pi/48")


def poly_run(c, exe, root):
    d = os.path.join(root, "poly-run")
    os.makedirs(d)
    r = lmp(exe, d, "-var", "dispersity", "0.2", "-var", "ngrains", "300", "-var", "hpour",
            "12", "-var", "tmax", "0.5")
    if not c.check(r.returncode == 0 and os.path.exists(os.path.join(d, "scene.done")),
                   f"dispersity 0.2: ran to the end (rc {r.returncode})"):
        print(r.stdout[-2000:], r.stderr[-2000:])
        return
    frozen = read_dump(os.path.join(d, "scene.frozen.txt"))
    c.check(all(g["radius"] == 0.5 for g in frozen),
            f"dispersity 0.2: frozen grains' radii {sorted({g['radius'] for g in frozen})} (0.5)")
    dia = [2 * g["radius"] for g in read_dump(os.path.join(d, "scene.final.txt"))
           if g["type"] == 1]
    n = len(dia)
    mean = sum(dia) / n
    sd = math.sqrt(sum((x - mean) ** 2 for x in dia) / (n - 1))
    sd_u = 0.2 / math.sqrt(12)  # uniform on [0.9, 1.1]
    c.check(n > 250 and min(dia) >= 0.9 - TOL and max(dia) <= 1.1 + TOL,
            f"dispersity 0.2: {n} moving grains, diameters in [{min(dia):.4f}, {max(dia):.4f}] "
            "within [0.9, 1.1]")
    c.check(abs(mean - 1) < 4 * sd_u / math.sqrt(n),
            f"dispersity 0.2: mean diameter {mean:.4f} == 1 within 4 standard errors "
            f"({4 * sd_u / math.sqrt(n):.4f})")
    # the standard error of a sample standard deviation of a uniform distribution:
    # sd sqrt((kurtosis - 1) / (4 n)) with kurtosis 9/5
    se_sd = sd_u * math.sqrt(0.8 / (4 * n))
    c.check(abs(sd - sd_u) < 4 * se_sd,
            f"dispersity 0.2: standard deviation {sd:.4f} == 0.2/sqrt(12) = {sd_u:.4f} within "
            f"{4 * se_sd:.4f}")


def balance_resume(c, exe, root):
    """balance 1 (the cuts moved between runs) on one rank: a run stopped at t = 2 and resumed
    keeps fix outflow's count (a balance before fix outflow is re-issued would drop it)."""
    d = os.path.join(root, "balance")
    os.makedirs(d)
    base = ["-var", "ngrains", "200", "-var", "hpour", "12", "-var", "balance", "1"]
    r = lmp(exe, d, *base, "-var", "tmax", "4", "-var", "tstop", "2")
    prog = open(os.path.join(d, "scene.progress.txt")).read().split()
    step, counted = prog[0], prog[2]
    r = lmp(exe, d, "-var", "resume", f"scene.restart.{step}", "-var", "balance", "1")
    log = open(os.path.join(d, "scene.log"), errors="replace").read()
    said = field(log, r"^SiloCSD: resumed at step \d+ \(segment 1\), (\d+) grains counted")
    c.check(r.returncode == 0 and said == counted and int(counted) > 0,
            f"balance 1: resumed with the {said} grains counted so far (progress: {counted})")
    done = dict(l.split(None, 1) for l in open(os.path.join(d, "scene.done")) if " " in l)
    c.check(int(done["counted"]) + int(done["remaining"]) == 200,
            f"balance 1: counted {done['counted'].strip()} + remaining "
            f"{done['remaining'].strip()} == 200 grains")


def main():
    exe = find_lmp()
    c = Checks("test_scene_sizes")
    root = workdir("silo-sizes-")
    c.cleanup.append(root)
    print(f"work directory {root}; LAMMPS {exe}")
    setups(c, exe, root)
    half_run(c, exe, root)
    poly_run(c, exe, root)
    balance_resume(c, exe, root)
    c.done()


if __name__ == "__main__":
    main()
