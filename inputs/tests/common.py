"""Helpers shared by the scene tests (python3 standard library only)."""

import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
INPUTS = os.path.dirname(HERE)
REPO = os.path.dirname(INPUTS)
IN_SILO = os.path.join(INPUTS, "in.silo")
SWEEP = os.path.join(INPUTS, "sweep")

SHAPES_TSV = os.path.join(INPUTS, "shapes.tsv")
SERIES_TSV = os.path.join(INPUTS, "series.tsv")


def read_tsv(path):
    """A definition file of inputs/ (tab separated, '#' comments) as a list of dicts."""
    with open(path) as f:
        rows = [l.rstrip("\n").split("\t") for l in f if l.strip() and not l.startswith("#")]
    return [dict(zip(rows[0], r)) for r in rows[1:]]


def scene_default(name):
    """The default value of `variable NAME index VALUE` in in.silo, as a float."""
    with open(IN_SILO) as f:
        for line in f:
            w = line.split()
            if w[:3] == ["variable", name, "index"]:
                return float(w[3])
    raise KeyError(f"in.silo sets no index variable {name}")


def read_shapes(path=SHAPES_TSV, **scene):
    """The shapes file: name -> (in.silo style, envelope width, envelope height), its LAMMPS
    expressions evaluated at the scene variables given (the others at in.silo's defaults)."""
    def value(expr):
        for var in re.findall(r"\$\{(\w+)\}", expr):
            expr = expr.replace("${" + var + "}", repr(scene.get(var, scene_default(var))))
        return float(eval(expr.replace("^", "**"), {"__builtins__": {}, "sqrt": math.sqrt}))

    return {d["name"]: (d["style"], value(d["width"]), value(d["height"])) for d in read_tsv(path)}


SHAPES = read_shapes()  # every shape of inputs/shapes.tsv at in.silo's defaults


def series_header(obstacle=True):
    """The column names of in.silo's series (inputs/series.tsv): TimeStep, then the columns,
    the obstacle's as their stand-ins when there is no obstacle."""
    return ["TimeStep"] + [d["column"] if obstacle or d["none"] == "-" else d["none"]
                           for d in read_tsv(SERIES_TSV)]


# role -> the series' column name and its position in a row (inputs/series.tsv, after
# TimeStep): COLUMN["count"] is "f_out[1]", COL["count"] is 2
COLUMN = {d["role"]: d["column"] for d in read_tsv(SERIES_TSV)}
COL = {role: series_header().index(name) for role, name in COLUMN.items()}


def find_lmp():
    """LAMMPS with the SiloCSD styles: $SILO_LMP, lmp_silo on PATH, or the build trees."""
    cands = [os.environ.get("SILO_LMP"), shutil.which("lmp_silo"),
             os.path.join(REPO, "build", "lammps-plugin", "lmp_silo"),
             os.path.join(os.path.dirname(REPO), "build", "lammps-plugin", "lmp_silo")]
    for c in cands:
        if c and os.path.isfile(c) and os.access(c, os.X_OK):
            return c
    sys.exit("test: no lmp_silo (set SILO_LMP or put it on PATH)")


class Checks:
    """Collects named checks, prints each, exits non-zero if one failed."""

    def __init__(self, name):
        self.name, self.failed, self.n = name, [], 0
        self.cleanup = []  # work directories removed when every check passed


    def check(self, ok, what):
        self.n += 1
        print(("ok    " if ok else "FAIL  ") + what, flush=True)
        if not ok:
            self.failed.append(what)
        return ok

    def done(self):
        if self.failed:
            print(f"{self.name}: {len(self.failed)} of {self.n} checks FAILED", flush=True)
            sys.exit(1)
        print(f"{self.name}: all {self.n} checks passed", flush=True)
        if not os.environ.get("SILO_TEST_KEEP"):
            for d in self.cleanup:
                shutil.rmtree(d, ignore_errors=True)
        sys.exit(0)


def workdir(prefix):
    base = os.environ.get("SILO_TEST_TMP") or None
    return tempfile.mkdtemp(prefix=prefix, dir=base)


def read_series(path):
    """fix ave/time file: (header lines, column names, rows as lists of floats)."""
    header, cols, rows = [], None, []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                header.append(line.rstrip("\n"))
                cols = line[1:].split()
            elif line.strip():
                rows.append([float(x) for x in line.split()])
    return header, cols, rows


def read_dump(path):
    """A one-frame dump custom text file: list of dicts."""
    with open(path) as f:
        lines = f.read().splitlines()
    i = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS")))
    names = lines[i].split()[2:]
    return [dict(zip(names, map(float, l.split()))) for l in lines[i + 1:] if l.strip()]


def read_kv(path):
    d = {}
    with open(path) as f:
        for line in f:
            p = line.split(None, 1)
            if len(p) == 2:
                d[p[0]] = p[1].strip()
    return d


def run(cmd, cwd, timeout=600, env=None):
    e = dict(os.environ)
    e.setdefault("OMP_NUM_THREADS", "1")
    if env:
        e.update(env)
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout, env=e)
