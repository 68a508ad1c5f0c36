#!/usr/bin/env python3
"""Test: in.silo never loses or silently rewrites a run's outputs, and a resume checks the scene.

One small scene (circle, W = 6, L = 3.2, 120 soft grains, hpour 15), run by lmp_silo directly:
  1. a first run stopped at t = 2 (tstop), resumable;
  2. a second new run with the same -var out is refused, and every file of the first is
     byte-identical afterwards; -var resume naming a restart without its .vars, or no restart
     at all, is refused the same way;
  3. a resume with a different physics variable (-var mu 0.9, -var bar_thick 2) is refused,
     naming the variable and both values;
  4. the resume carries on to the end: the progress file lists each chunk once (the rows a
     killed run wrote past the restart are cut back), and in <out>.done counted + remaining
     = ngrains, with the grains counted but not yet deleted reported apart (in_transit);
  5. resuming the finished run is refused and leaves its .done untouched;
  6. -var overwrite 1 replaces the outputs (no old progress line survives).
And the scene that lost a grain through the box top (bar8, W = 6, L = 2, 60 grains: a grain
bounced above the pour region) now runs to its end with every grain accounted for.
Runtime: about 40 s on one core.
"""

import hashlib
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import IN_SILO, Checks, find_lmp, read_kv, run, workdir  # noqa: E402

BASE = ["-var", "shape", "circle", "-var", "W", "6", "-var", "L", "3.2", "-var", "ngrains",
        "120", "-var", "hpour", "15", "-var", "tclog", "5", "-var", "tmax", "40"]


def lmp(lmp_exe, cwd, *args):
    return run([lmp_exe, "-nocite", "-screen", "none", "-in", IN_SILO, "-var", "out", "scene",
                *args], cwd)


def digest(d):
    """Content hash of every file in d, by name."""
    out = {}
    for f in sorted(os.listdir(d)):
        with open(os.path.join(d, f), "rb") as fh:
            out[f] = hashlib.sha1(fh.read()).hexdigest()
    return out


def log_size(d):
    p = os.path.join(d, "scene.log")
    return os.path.getsize(p) if os.path.exists(p) else 0


def errors_since(d, offset, log="scene.log"):
    """The ERROR lines a log of the scene gained after byte offset."""
    try:
        with open(os.path.join(d, log), errors="replace") as f:
            f.seek(offset)
            return "\n".join(l.strip() for l in f if l.startswith("ERROR"))
    except OSError:
        return ""


def newest_restart(d):
    steps = [int(f.split(".")[2]) for f in os.listdir(d)
             if f.startswith("scene.restart.") and f.count(".") == 2]
    return "scene.restart.%d" % max(steps) if steps else None


def without_log(h):
    # a refused run appends its error to the logs
    return {k: v for k, v in h.items() if k not in ("scene.log", "log.lammps")}


def main():
    c = Checks("test_scene_outputs")
    exe = find_lmp()
    d = workdir("scene-outputs-")
    c.cleanup.append(d)

    r = lmp(exe, d, *BASE, "-var", "tstop", "2")
    c.check(r.returncode == 0, f"first run stopped at tstop 2 (rc {r.returncode})")
    restart = newest_restart(d)
    c.check(restart is not None, f"it left a restart file ({restart})")
    before = digest(d)

    size = log_size(d)
    r = lmp(exe, d, *BASE)
    err = errors_since(d, size)
    c.check(r.returncode != 0 and "ERROR: scene.series.txt, .progress.txt or .done exist" in err,
            f"a second new run with the same -var out is refused: {err!r}")
    c.check(without_log(digest(d)) == without_log(before),
            "and every output of the first run is unchanged")

    os.rename(os.path.join(d, restart + ".vars"), os.path.join(d, "vars.away"))
    for what, name in (("a restart without its .vars", restart), ("no restart", "nothing.here")):
        # refused before the scene's own log is opened: the message is in LAMMPS's log.lammps,
        # which every invocation writes anew
        r = lmp(exe, d, "-var", "resume", name)
        err = errors_since(d, 0, "log.lammps")
        c.check(r.returncode != 0 and f"ERROR: -var resume {name}: the restart file" in err,
                f"-var resume naming {what} is refused: {err!r}")
    os.rename(os.path.join(d, "vars.away"), os.path.join(d, restart + ".vars"))
    c.check(without_log(digest(d)) == without_log(before), "and nothing was touched")
    os.remove(os.path.join(d, "log.lammps"))

    for var, val, saved in (("mu", "0.9", "0.36"), ("bar_thick", "2", "1")):
        size = log_size(d)
        r = lmp(exe, d, "-var", "resume", restart, "-var", var, val)
        err = errors_since(d, size)
        want = f"ERROR: -var {var} {val} differs from the restart {restart} ({var} {saved})"
        c.check(r.returncode != 0 and want in err,
                f"a resume with -var {var} {val} is refused: {err!r}")

    # a killed run writes progress past its last restart: the resume must cut it back
    with open(os.path.join(d, "scene.progress.txt"), "a") as f:
        f.write("999999 99 0 0 running\n")
    r = lmp(exe, d, "-var", "resume", restart)
    c.check(r.returncode == 0, f"the resume runs to the end (rc {r.returncode})")
    steps = [int(l.split()[0]) for l in open(os.path.join(d, "scene.progress.txt")) if l.strip()]
    c.check(steps == sorted(set(steps)) and 999999 not in steps,
            f"each chunk is listed once in the progress file ({len(steps)} lines)")
    done = read_kv(os.path.join(d, "scene.done"))
    counted, remaining = int(done.get("counted", -1)), int(done.get("remaining", -1))
    c.check(counted + remaining == 120 and "in_transit" in done,
            f"counted {counted} + remaining {remaining} = 120 grains, in transit "
            f"{done.get('in_transit')}")

    finished = digest(d)
    final_restart = newest_restart(d) or restart
    size = log_size(d)
    r = lmp(exe, d, "-var", "resume", final_restart)
    err = errors_since(d, size)
    c.check(r.returncode != 0 and "the run has finished, there is nothing to resume" in err,
            f"resuming the finished run is refused: {err!r}")
    c.check(without_log(digest(d)) == without_log(finished), "and its outputs are unchanged")

    r = lmp(exe, d, *BASE, "-var", "tstop", "2", "-var", "overwrite", "1")
    c.check(r.returncode == 0, f"-var overwrite 1 starts afresh (rc {r.returncode})")
    steps = [int(l.split()[0]) for l in open(os.path.join(d, "scene.progress.txt")) if l.strip()]
    c.check(not os.path.exists(os.path.join(d, "scene.done")) and steps == sorted(set(steps))
            and max(steps) <= int(restart.split(".")[-1]),
            f"and replaces the old outputs (progress steps {steps})")

    lost = workdir("scene-lost-")
    c.cleanup.append(lost)
    r = lmp(exe, lost, "-var", "shape", "bar8", "-var", "W", "6", "-var", "L", "2", "-var",
            "ngrains", "60", "-var", "tmax", "40")
    log = open(os.path.join(lost, "scene.log"), errors="replace").read()
    done = read_kv(os.path.join(lost, "scene.done"))
    c.check(r.returncode == 0 and "Lost atoms" not in log and
            int(done.get("counted", -1)) + int(done.get("remaining", -1)) == 60,
            f"bar8, W 6, L 2, 60 grains: no grain lost (rc {r.returncode}, done {done})")
    c.done()


if __name__ == "__main__":
    main()
