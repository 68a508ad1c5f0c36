#!/usr/bin/env python3
"""Test: the clog-and-unclog protocol of in.silo (-var protocol avalanche).

  1. A closed exit (W = 0) can never discharge: every avalanche has size 0 and the run stops
     with status "jammed" after max_zero (3) of them in a row.
  2. A silo that clogs (circle, W = 3, L = 3, 200 grains, tclog 3): run to navalanche = 5 without
     interruption, and again stopped at t = 20 (tstop) and resumed: the avalanches file is
     byte-identical (numbering and sizes continue exactly), the sizes add up to the grains
     counted, every avalanche after the first starts at a kick, and `csd avalanches` reads it.
     Every line ends with "clog".
  3. A silo that does not clog (no obstacle, W = 8, 300 grains, topup 0.8, tmax 60): the grains
     that left are put back during the avalanche, so it passes more grains than the silo holds;
     the run stops at tmax and records that avalanche as cut (its size the grains counted), and
     `csd avalanches --keep-first --json` gives no clog in that many grains: the 95 % bound on J.
Runtime: about 2 min on one core.
"""

import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import IN_SILO, Checks, find_lmp, read_kv, run, workdir  # noqa: E402

CLOG = ["-var", "shape", "circle", "-var", "W", "3", "-var", "L", "3", "-var", "ngrains", "200",
        "-var", "hpour", "15", "-var", "tclog", "3", "-var", "tchunk", "1", "-var", "tmax", "200",
        "-var", "protocol", "avalanche", "-var", "navalanche", "5"]


def lmp(exe, cwd, *args):
    return run([exe, "-nocite", "-screen", "none", "-in", IN_SILO, "-var", "out", "scene", *args],
               cwd)


def rows(path):
    return [l.split() for l in open(path) if l.strip() and not l.startswith("#")]


def main():
    c = Checks("test_scene_avalanches")
    exe = find_lmp()

    closed = workdir("aval-closed-")
    c.cleanup.append(closed)
    r = lmp(exe, closed, "-var", "shape", "circle", "-var", "W", "0", "-var", "L", "3", "-var",
            "ngrains", "100", "-var", "hpour", "15", "-var", "tclog", "2", "-var", "tchunk", "1",
            "-var", "protocol", "avalanche", "-var", "max_zero", "3")
    done = read_kv(os.path.join(closed, "scene.done"))
    sizes = [a[3] for a in rows(os.path.join(closed, "scene.avalanches.txt"))]
    c.check(r.returncode == 0 and done.get("status") == "jammed" and sizes == ["0", "0", "0"],
            f"closed exit: status {done.get('status')}, avalanche sizes {sizes}")

    whole = workdir("aval-whole-")
    parts = workdir("aval-parts-")
    c.cleanup += [whole, parts]
    r1 = lmp(exe, whole, *CLOG)
    r2 = lmp(exe, parts, *CLOG, "-var", "tstop", "20")
    restarts = sorted(int(f.split(".")[2]) for f in os.listdir(parts)
                      if f.startswith("scene.restart.") and f.count(".") == 2)
    first = rows(os.path.join(parts, "scene.avalanches.txt"))
    r3 = lmp(exe, parts, "-var", "resume", f"scene.restart.{restarts[-1]}") if restarts else r2
    c.check(r1.returncode == 0 and r2.returncode == 0 and r3.returncode == 0 and restarts,
            f"uninterrupted, stopped at t = 20 after {len(first)} avalanches, resumed "
            f"(rc {r1.returncode} {r2.returncode} {r3.returncode})")
    a = open(os.path.join(whole, "scene.avalanches.txt"), "rb").read()
    b = open(os.path.join(parts, "scene.avalanches.txt"), "rb").read()
    c.check(a == b and 0 < len(first) < 5,
            "the resumed sequence is byte-identical to the uninterrupted one")
    av = rows(os.path.join(whole, "scene.avalanches.txt"))
    done = read_kv(os.path.join(whole, "scene.done"))
    c.check(done.get("status") == "avalanches" and [x[0] for x in av] == ["0", "1", "2", "3", "4"],
            f"five avalanches numbered 0-4, status {done.get('status')}")
    c.check(sum(int(x[3]) for x in av) == int(done.get("counted", -1)),
            f"their sizes add up to the grains counted ({done.get('counted')})")
    c.check(all(x[5:] == ["clog"] for x in av), f"every avalanche ended in a clog: {av}")
    ends = [float(x[2]) for x in av]
    starts = [float(x[1]) for x in av]
    c.check(all(s >= e for s, e in zip(starts[1:], ends[:-1])),
            f"each avalanche starts after the previous one ended: {list(zip(starts, ends))}")

    wide = workdir("aval-wide-")
    c.cleanup.append(wide)
    r = lmp(exe, wide, "-var", "shape", "none", "-var", "W", "8", "-var", "ngrains", "300",
            "-var", "hpour", "20", "-var", "tchunk", "1", "-var", "tmax", "60", "-var",
            "protocol", "avalanche", "-var", "topup", "0.8")
    done = read_kv(os.path.join(wide, "scene.done"))
    wav = rows(os.path.join(wide, "scene.avalanches.txt"))
    counted = int(done.get("counted", -1))
    c.check(r.returncode == 0 and counted > 300,
            f"no clog, topup 0.8: the run passed {counted} grains out of a silo of 300 (status "
            f"{done.get('status')})")
    c.check(done.get("status") == "maxtime" and len(wav) == 1 and wav[0][0] == "0"
            and wav[0][5:] == ["cut"] and int(wav[0][3]) == counted
            and abs(float(wav[0][2]) - 60) < 1e-6,
            f"the avalanche the run stopped in is recorded as cut at t = 60 with the {counted} "
            f"grains counted: {wav}")

    csd = os.environ.get("SILO_CSD")
    if csd:
        out = run([csd, "avalanches", "--json", "scene.avalanches.txt"], whole)
        try:
            j = json.loads(out.stdout)["scenes"][0]
            ok = j["n"] == 4 and abs(j["mean"] - sum(int(x[3]) for x in av[1:]) / 4) < 1e-12
        except (ValueError, KeyError, IndexError):
            ok = False
        c.check(out.returncode == 0 and ok, f"csd avalanches: <s> of avalanches 1-4 ({out.stderr})")
        out = run([csd, "avalanches", "--json", "--keep-first", "scene.avalanches.txt"], wide)
        try:
            rate = json.loads(out.stdout)["scenes"][0]["rate"]
            ok = (rate["clogs"] == 0 and rate["cut"] == 1 and rate["grains"] == counted
                  and abs((1 - rate["J_upper"]) ** counted - 0.05) < 1e-9 and rate["J"] is None)
        except (ValueError, KeyError, IndexError, TypeError):
            ok, rate = False, out.stdout[:300]
        c.check(out.returncode == 0 and ok,
                f"csd avalanches on the unclogged run: no clog in {counted} grains, J below the "
                f"95 % bound ({rate}; {out.stderr})")
    c.done()


if __name__ == "__main__":
    main()
