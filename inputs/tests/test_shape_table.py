#!/usr/bin/env python3
"""The scene's shapes are defined once, in inputs/shapes.tsv, and a shape added there appears
in in.silo, csd and the scene tests. Checks:
  - in.silo's shape table, thresholds and series columns are what `csd shapes --in-silo`
    generates from inputs/shapes.tsv, thresholds.tsv and series.tsv (else: edit those, then
    `csd shapes --in-silo inputs/in.silo -o inputs/in.silo`);
  - `csd shapes` lists the names of common.SHAPES (both read the file), in its order;
  - a fixture shapes file with one shape more (disc6: style circle, 6 d) as $SILO_SHAPES:
    `csd shapes` lists it, `csd run --shape disc6` accepts it (and refuses it without the
    fixture), `csd run --help` names it; in.silo regenerated from the fixture lists it in its
    unknown-shape message and builds it: a 250-grain scene runs to its end with an obstacle
    6 d wide and 6 d tall (the frozen grains' envelope, to 1e-9), while the committed in.silo
    refuses the name.
The report's side (make.sh shows the fixture's shape) is in tests/docs/test_reproduction.py.
Runtime: a few seconds. Needs SILO_CSD (csd) and lmp_silo (SILO_LMP).
"""

import os
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import (Checks, IN_SILO, REPO, SHAPES, SHAPES_TSV, find_lmp, read_dump,  # noqa: E402
                    read_kv, read_shapes, run, workdir)

CSD = os.environ.get("SILO_CSD") or shutil.which("csd")
SERIES = os.path.join(REPO, "tests", "unit", "analysis", "data", "series.txt")
NEW = "disc6\tcircle\t6\t6\tno\tDisc ($6d$)\t-\t-\t-\t-\t-\n"


def main():
    if not CSD:
        sys.exit("test: no csd (set SILO_CSD)")
    lmp = find_lmp()
    c = Checks("test_shape_table")
    root = workdir("silo-shape-table-")
    c.cleanup.append(root)

    r = run([CSD, "shapes", "--in-silo", IN_SILO], cwd=root)
    c.check(r.returncode == 0 and r.stdout == open(IN_SILO).read(),
            "in.silo's shape table and thresholds are generated from inputs/shapes.tsv and "
            "inputs/thresholds.tsv (rerun "
            f"csd shapes --in-silo inputs/in.silo -o inputs/in.silo) {r.stderr.strip()}")
    r = run([CSD, "shapes"], cwd=root)
    c.check(r.stdout.split() == list(SHAPES),
            f"csd shapes lists the shapes of common.py, in order ({r.stdout.split()})")

    fixture = os.path.join(root, "shapes.tsv")
    with open(SHAPES_TSV) as f, open(fixture, "w") as g:
        g.write(f.read() + NEW)
    env = {"SILO_SHAPES": fixture}
    c.check(list(read_shapes(fixture)) == list(SHAPES) + ["disc6"] and
            read_shapes(fixture)["disc6"] == ("circle", 6.0, 6.0),
            "the fixture is the shapes file with disc6 added")
    r = run([CSD, "shapes"], cwd=root, env=env)
    c.check(r.stdout.split() == list(SHAPES) + ["disc6"], f"csd shapes lists disc6 ({r.stdout!r})")
    r = run([CSD, "run", SERIES, "--shape", "disc6", "--W", "6", "--L", "3", "--csv"], cwd=root,
            env=env)
    c.check(r.returncode == 0 and ",disc6," in r.stdout,
            f"csd run --shape disc6 accepted with the fixture (rc {r.returncode}) {r.stderr[-300:]}")
    r = run([CSD, "run", SERIES, "--shape", "disc6"], cwd=root)
    c.check(r.returncode == 2 and "Unknown shape 'disc6'" in r.stderr,
            f"and refused without it (rc {r.returncode}) {r.stderr.strip()[-200:]}")
    r = run([CSD, "run", "--help"], cwd=root, env=env)
    c.check("diamond, disc6" in r.stdout, "csd run --help names disc6")
    r = run([CSD, "shapes"], cwd=root, env={"SILO_SHAPES": os.path.join(root, "nosuch.tsv")})
    c.check(r.returncode == 1 and "nosuch.tsv" in r.stderr and "cannot be opened" in r.stderr,
            f"a missing $SILO_SHAPES is an error naming it ({r.stderr.strip()})")

    in_new = os.path.join(root, "in.silo")
    r = run([CSD, "shapes", "--in-silo", IN_SILO, "-o", in_new], cwd=root, env=env)
    c.check(r.returncode == 0, f"csd shapes --in-silo writes in.silo from the fixture {r.stderr}")
    text = open(in_new).read()
    c.check("beyond the paper: bar4 bar12 square diamond disc6)'" in text and
            text.count("\n") == open(IN_SILO).read().count("\n") + 1,
            "the regenerated in.silo has one line more and names disc6 in its error")
    scene = ["-var", "shape", "disc6", "-var", "W", "6", "-var", "L", "3.2", "-var", "ngrains",
             "250", "-var", "tmax", "0.5", "-var", "seed", "7", "-var", "out", "scene",
             "-log", "scene.boot.log", "-screen", "none"]
    d = os.path.join(root, "old")
    os.makedirs(d)
    r = run([lmp, "-in", IN_SILO] + scene, cwd=d)
    c.check(r.returncode != 0 and "ERROR: unknown shape disc6" in open(
        os.path.join(d, "scene.log")).read(), "the committed in.silo refuses disc6")
    d = os.path.join(root, "new")
    os.makedirs(d)
    r = run([lmp, "-in", in_new] + scene, cwd=d, timeout=300)
    if c.check(r.returncode == 0 and read_kv(os.path.join(d, "scene.done")).get("status") ==
               "maxtime", f"the regenerated in.silo runs a disc6 scene (rc {r.returncode})"):
        obs = [g for g in read_dump(os.path.join(d, "scene.frozen.txt")) if g["type"] == 3]
        w = max(g["x"] + g["radius"] for g in obs) - min(g["x"] - g["radius"] for g in obs)
        h = max(g["y"] + g["radius"] for g in obs) - min(g["y"] - g["radius"] for g in obs)
        c.check(obs and abs(w - 6) < 1e-9 and abs(h - 6) < 1e-9,
                f"disc6: {len(obs)} obstacle grains, envelope {w:.12g} x {h:.12g} (6 x 6)")
    else:
        print(r.stdout[-2000:], r.stderr[-2000:])
    c.done()


if __name__ == "__main__":
    main()
