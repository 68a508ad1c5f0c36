#!/usr/bin/env python3
"""Test (d): a discharge stopped at a random restart and resumed on a different number of MPI
ranks loses nothing and counts what an uninterrupted run counts.

One scene (bar8, W = 6, L = 3.2, 200 soft grains in a 20 d wide silo, discharge to t = 6). The chunk length
(tchunk: where the restart files fall), the chunk to stop after, the ranks P of the first part
and Q != P of the resumed part (1-4, at most the machine's cores) and in.silo's balance (0 or 1:
the columns re-cut at every restart) are drawn at random
(SILO_TEST_SEED=N repeats a draw; the seed is printed). R1: in.silo on P ranks, uninterrupted.
R2: the same on P ranks with tstop (it leaves after that chunk), then `mpirun -np Q lmp_silo -var resume scene.restart.STEP`.
Checks: R2 stopped at the drawn step and resumed from it on Q ranks; its series up to the
restart is R1's byte for byte, and after it the grains counted are R1's at every row (forces
are summed in another order on Q ranks: round-off only, see below); nothing lost: in both runs
no atom is lost, the grains counted + the grains left in the silo = ngrains, where the grains
left are those of scene.final.txt above the exit plane, and scene.done's "remaining" is that
number (not the moving grains still in the box: grains counted at the exit plane stay in the
box until dy_delete below it). Runtime: about 1-2 min on two cores.
"""

import os
import random
import shutil
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import (COL, Checks, IN_SILO, find_lmp, read_dump, read_kv, read_series, run,  # noqa: E402
                    workdir)

NGRAINS, TMAX, YEXIT = 200, 6.0, 0.0
# a 20 d wide silo: the 200 grains stand 10 d high, burying the bar (3.2 to 4.2 d) under 6 d;
# grains deleted 10 d below the exit (not 3): a counted grain stays in the box for about 4 time
# units, so at the end some are counted but not yet deleted (4 in a trial)
SCENE = ["-var", "shape", "bar8", "-var", "W", "6", "-var", "L", "3.2", "-var", "seed", "5",
         "-var", "box_w", "20", "-var", "dy_delete", "10", "-var", "ngrains", str(NGRAINS),
         "-var", "tmax", f"{TMAX:g}", "-var", "out", "scene"]
# yield_when_idle: a rank waiting for a message gives its core to the other tests running beside
MPI_ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
           "OMPI_MCA_plm_rsh_agent": "/bin/false", "OMPI_MCA_mpi_yield_when_idle": "1"}


def lmp_cmd(lmp, mpirun, ranks, args):
    return [mpirun, "--oversubscribe", "-np", str(ranks), lmp, "-nocite", "-screen", "none",
            "-in", IN_SILO] + args


def nothing_lost(c, d, label):
    """counted + left in the silo = ngrains, from the final dump; scene.done says the same."""
    done = read_kv(os.path.join(d, "scene.done"))
    final = read_dump(os.path.join(d, "scene.final.txt"))
    below = sum(1 for g in final if g["y"] < YEXIT)
    left = len(final) - below
    counted = int(float(done["counted"]))
    log = open(os.path.join(d, "scene.log")).read()
    c.check("Lost atoms" not in log and counted + left == NGRAINS and below > 0,
            f"{label}: nothing lost: {counted} counted + {left} left above the exit plane = "
            f"{counted + left} (ngrains {NGRAINS}); {below} counted grains not yet deleted (> 0, or the "
            "next check would not test anything)")
    c.check(int(done["remaining"]) == left,
            f"{label}: scene.done remaining {done['remaining']} = the {left} grains left in "
            f"the silo (counted + remaining = {counted + int(done['remaining'])}, ngrains "
            f"{NGRAINS}; it must not include the {below} counted grains below the exit plane)")
    return done


def main():
    lmp = find_lmp()
    mpirun = os.environ.get("SILO_MPIRUN", "mpirun")
    if not shutil.which(mpirun):
        sys.exit(f"test_resume_ranks: no {mpirun}; cannot test MPI ranks")
    seed = int(os.environ.get("SILO_TEST_SEED", int(time.time()) % 100000))
    rng = random.Random(seed)
    tchunk = rng.choice([0.3, 0.4, 0.5, 0.7, 0.9])
    nchunks = int(TMAX / tchunk + 1e-9)
    stop = rng.randint(1, nchunks - 1)  # leave after this chunk: a restart inside the discharge
    # at most one rank per core (and at least 2 to choose from): oversubscribed ranks busy-wait on
    # each other, and a 3-rank run on 2 loaded cores took longer than the 600 s limit
    ranks = list(range(1, max(2, min(4, os.cpu_count() or 1)) + 1))
    p = rng.choice(ranks)
    q = rng.choice([n for n in ranks if n != p])
    # in.silo's balance 1 re-cuts the columns at every restart (and after reading one): the
    # counts must not notice, the forces only through the summation order
    balance = rng.choice([0, 1])
    c = Checks("test_resume_ranks")
    root = workdir("silo-ranks-")
    c.cleanup.append(root)
    print(f"work directory {root}; LAMMPS {lmp}; SILO_TEST_SEED={seed}: tchunk {tchunk}, stop "
          f"after chunk {stop} (t = {stop * tchunk:g}), {p} rank(s), resumed on {q}, balance {balance}")
    scene = SCENE + ["-var", "tchunk", f"{tchunk:g}", "-var", "balance", str(balance)]
    d1, d2 = os.path.join(root, "R1"), os.path.join(root, "R2")
    os.makedirs(d1)
    os.makedirs(d2)

    r = run(lmp_cmd(lmp, mpirun, p, scene), d1, env=MPI_ENV)
    c.check(r.returncode == 0 and os.path.exists(os.path.join(d1, "scene.done")),
            f"R1: uninterrupted on {p} rank(s) (rc {r.returncode})")
    r = run(lmp_cmd(lmp, mpirun, p, scene + ["-var", "tstop", f"{stop * tchunk - 0.01:g}"]), d2,
            env=MPI_ENV)
    prog = open(os.path.join(d2, "scene.progress.txt")).read().split()
    step = int(prog[-5])
    restart = f"scene.restart.{step}"
    c.check(r.returncode == 0 and not os.path.exists(os.path.join(d2, "scene.done"))
            and os.path.exists(os.path.join(d2, restart)) and abs(float(prog[-4]) - stop *
                                                                  tchunk) < 1e-6,
            f"R2: stopped after chunk {stop} at step {step}, t = {prog[-4]}, {prog[-3]} counted, "
            f"{restart} written (rc {r.returncode})")
    r = run(lmp_cmd(lmp, mpirun, q, ["-var", "resume", restart]), d2, env=MPI_ENV)
    log = open(os.path.join(d2, "scene.log")).read()
    resumed = log[log.rfind("SiloCSD: resumed"):]
    c.check(r.returncode == 0 and os.path.exists(os.path.join(d2, "scene.done"))
            and f"on {q} procs" in resumed and f"resumed at step {step}" in resumed,
            f"R2: resumed at step {step} on {q} rank(s) and finished (rc {r.returncode})")
    if not (os.path.exists(os.path.join(d1, "scene.done"))
            and os.path.exists(os.path.join(d2, "scene.done"))):
        print(r.stdout[-3000:], r.stderr[-3000:])
        c.done()

    s1 = open(os.path.join(d1, "scene.series.txt")).read().splitlines()
    s2 = open(os.path.join(d2, "scene.series.txt")).read().splitlines()
    cut = next(i for i, line in enumerate(s1) if line.split()[0] == str(step))
    c.check(s1[:cut + 1] == s2[:cut + 1],
            f"series up to the restart (step {step}, {cut + 1} lines) identical in R1 and R2")
    _, _, a = read_series(os.path.join(d1, "scene.series.txt"))
    _, _, b = read_series(os.path.join(d2, "scene.series.txt"))
    after = [(x, y) for x, y in zip(a, b) if x[0] > step]
    T, N, M = COL["time"], COL["count"], COL["mass"]
    F = [COL["force_x"], COL["force"], COL["torque"]]
    c.check(len(a) == len(b) and [x[0] for x in a] == [y[0] for y in b] and after,
            f"series: the same {len(a)} rows from step 0 to t = {a[-1][T]:g} "
            f"({len(after)} after the restart)")
    c.check(all(x[N] == y[N] and x[M] == y[M] for x, y in after),
            f"after the restart on {q} rank(s): the count and its mass equal R1's at all "
            f"{len(after)} rows (R1 ends with {a[-1][N]:g} counted)")
    # the first rows after the restart: only the summation order differs (a grain's force is
    # summed over its contacts in rank order), so the obstacle's force agrees to round-off
    # before the flow amplifies it (measured: below 1e-9 relative over a tenth of a time unit)
    f1 = after[0]
    c.check(f1[0][COL["force"]] < -1 and
            all(abs(f1[0][k] - f1[1][k]) <= 1e-9 * (1 + abs(f1[0][k])) for k in F),
            f"first row after the restart: obstacle Fx Fy Tz {[f1[0][k] for k in F]} vs "
            f"{[f1[1][k] for k in F]}")
    k1 = nothing_lost(c, d1, "R1")
    k2 = nothing_lost(c, d2, "R2")
    c.check(k1["counted"] == k2["counted"] and k1["status"] == k2["status"],
            f"scene.done: counted {k1['counted']} vs {k2['counted']}, status {k1['status']} "
            f"vs {k2['status']}, segments {k1['segments']} vs {k2['segments']}")
    c.done()


if __name__ == "__main__":
    main()
