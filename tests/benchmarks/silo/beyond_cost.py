#!/usr/bin/env python3
"""The cost of larger scenes, from in.silo logs: one CSV row per (scene, phase, ranks).

  beyond_cost.py LABEL=LOG[:PHASE] ... > docs/results/beyond-cost.csv
  beyond_cost.py predict docs/results/beyond-cost.csv LMP WORKDIR > docs/results/beyond-predict.csv
  beyond_cost.py ranks docs/results/performance.json docs/results/beyond-cost.csv LMP WORKDIR \
      > docs/results/beyond-ranks.csv

PHASE is fill (the runs before the exit opens) or discharge (the runs after it; of a resumed
log, those after its last resume), default both. Each row sums LAMMPS's "Loop time" blocks of
that phase: the simulated time (steps x dt), the wall time, the CPU time (wall x the "% CPU use"
LAMMPS reports x ranks: what the runs got of the shared cores, the core-seconds a cluster
charges), both per simulated time unit, and the mean atom count. A file LOG.load next to LOG (two lines: the load average at the
start and the end, as /proc/loadavg) adds the machine's load to the row.

predict: the core-hours of the studies of STUDIES below (each point L_VALUES x REPLICAS scenes
per shape), from the 1-rank rows of the cost table: the CPU time of an atom-step of the largest
discharge measured, times the atoms (ngrains, from in.silo itself: LMP runs each scene for 0.001
time units) and the steps (dt, the same way) of the fill and the discharge (their durations: see
DISCHARGE_PAPER and predict()).
ranks: the wall time of a step of the large scenes on 1-64 ranks, predicted from the benchmark's
measurements (performance.json) by the model of ranks_model() below, and checked against the
2-rank rows of the cost table.
Python 3 standard library only.
"""

import csv
import os
import re
import sys

LOOP = re.compile(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms")
CPU = re.compile(r"^(\S+)% CPU use with (\d+) MPI tasks")
SCENE = re.compile(r"^SiloCSD scene: .* ngrains=(\d+) ")
DT = re.compile(r"^SiloCSD: t_contact=\S+ at v=\S+ dt=(\S+) ")
PILE = re.compile(r"^SiloCSD: pile top expected (\S+) above the exit")
COLUMNS = ["label", "box_w", "grain_d", "dispersity", "ngrains", "phase", "ranks", "sim_time",
           "atoms", "wall_s", "cpu_s", "cpu_pct", "cpu_s_per_time", "wall_s_per_time",
           "ns_per_atom_step", "load_start", "load_end"]


BOX = re.compile(r"^region\s+box block 0 ([^$\s]+) ")
SIZES = re.compile(r"^SiloCSD scene: .* box_w=(\S+) grain_d=(\S+) dispersity=(\S+) ")


def scene_sizes(lines):
    """(box_w, grain_d, dispersity) from the scene line in.silo prints, else (an in.silo
    without them) box_w from the region command the log echoes with its value."""
    sizes = [m.groups() for m in map(SIZES.match, lines) if m]
    if sizes:
        return sizes[-1]
    box = [m.group(1) for m in map(BOX.match, lines) if m]
    return (box[-1] if box else ""), "1", "0"


def phases(lines):
    """The log's lines of the fill and of the discharge (after the last resume, if any)."""
    opened = next((i for i, l in enumerate(lines) if l.startswith("reset_timestep  0")), None)
    resumed = max((i for i, l in enumerate(lines) if l.startswith("SiloCSD: resumed")),
                  default=None)
    if resumed is not None:
        return {"fill": [], "discharge": lines[resumed:]}
    if opened is None:
        return {"fill": lines, "discharge": []}
    return {"fill": lines[:opened], "discharge": lines[opened:]}


def blocks(lines):
    """(wall, ranks, steps, atoms, cpu fraction) of every Loop time block that ran steps."""
    out = []
    for i, line in enumerate(lines):
        m = LOOP.match(line)
        if not m or int(m.group(3)) == 0:
            continue
        cpu = next((CPU.match(l) for l in lines[i + 1:i + 6] if CPU.match(l)), None)
        out.append((float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4)),
                    float(cpu.group(1)) / 100 if cpu else float("nan")))
    return out


def rows(label, path, want):
    with open(path, errors="replace") as f:
        lines = f.read().splitlines()
    dts = [float(m.group(1)) for m in map(DT.match, lines) if m]
    ns = [m.group(1) for m in map(SCENE.match, lines) if m]
    load = ["", ""]
    if os.path.exists(path + ".load"):
        with open(path + ".load") as f:
            load = [l.split()[0] for l in f.read().splitlines()[:2]]
    for phase, part in phases(lines).items():
        if want and phase != want:
            continue
        b = blocks(part)
        if not b or not dts:
            continue
        wall = sum(x[0] for x in b)
        cpu = sum(x[0] * x[1] * x[4] for x in b)
        steps = sum(x[2] for x in b)
        atom_steps = sum(x[2] * x[3] for x in b)
        t = steps * dts[-1]
        box_w, grain_d, dispersity = scene_sizes(lines)
        yield {"label": label, "box_w": box_w, "grain_d": grain_d, "dispersity": dispersity,
               "ngrains": ns[-1] if ns else "",
               "phase": phase, "ranks": b[-1][1], "sim_time": f"{t:.4g}",
               "atoms": round(atom_steps / steps), "wall_s": f"{wall:.4g}", "cpu_s": f"{cpu:.4g}",
               "cpu_pct": f"{100 * cpu / (wall * b[-1][1]):.3g}",
               "cpu_s_per_time": f"{cpu / t:.4g}", "wall_s_per_time": f"{wall / t:.4g}",
               "ns_per_atom_step": f"{1e9 * cpu / atom_steps:.4g}",
               "load_start": load[0], "load_end": load[1] if len(load) > 1 else ""}


# ---------------------------------------------------------------------------- predict --
# The studies: (study, shapes, in.silo variables of each point). Every point is fitted like the
# paper's C_SD: L_VALUES obstacle heights x REPLICAS seeds per shape.
STUDIES = [
    ("width", ("circle", "triangle"), [{"box_w": "34"}, {"box_w": "68"}, {"box_w": "136"}]),
    ("grain size", ("circle",), [{"grain_d": "1"}, {"grain_d": "0.5"}, {"grain_d": "0.25"}]),
    ("dispersity", ("circle",), [{"dispersity": "0"}, {"dispersity": "0.2"}]),
]
L_VALUES, REPLICAS = 10, 3
# The paper's scene (circle, W = 6 d) discharges in about 200 time units (docs/results/scenes.tsv:
# 192 to 266 for the circle at W = 6 d and L >= 4.7 d); the same exit passes the same area of
# grains per time unit whatever their size (Beverloo's correction for the grain size left out),
# so a scene of other size discharges in 200 x the area its grains fill / the paper's.
DISCHARGE_PAPER = 200.0


def setup(lmp, work, name, variables):
    """ngrains, dt and the pile's expected height of a scene, from in.silo stopped after 0.001
    time units."""
    import subprocess
    d = os.path.join(work, name)
    os.makedirs(d, exist_ok=True)
    args = [a for k, v in variables.items() for a in ("-var", k, v)]
    subprocess.run([lmp, "-in", os.path.join(os.path.dirname(__file__), "..", "..", "..",
                                              "inputs", "in.silo"),
                    "-var", "out", "s", "-var", "overwrite", "1", "-var", "tsettle_check",
                    "0.001", "-var", "tsettle_max", "0", "-screen", "none", "-log", "none", *args],
                   cwd=d, capture_output=True)
    with open(os.path.join(d, "s.log"), errors="replace") as f:
        lines = f.read().splitlines()
    n = int(next(m.group(1) for m in map(SCENE.match, lines) if m))
    dt = float(next(m.group(1) for m in map(DT.match, lines) if m))
    pile = float(next(m.group(1) for m in map(PILE.match, lines) if m))
    return n, dt, pile


def predict(cost_csv, lmp, work):
    """Core-hours of the studies from the measured 1-rank costs (cost_csv, see main)."""
    with open(cost_csv) as f:
        cost = [r for r in csv.DictReader(f) if r["ranks"] == "1"]
    # the cost of an atom-step in a dense pile: the largest scene measured, its discharge
    big = max((r for r in cost if r["phase"] == "discharge"), key=lambda r: int(r["atoms"]))
    ns = float(big["ns_per_atom_step"])
    # the fill: measured at two widths (to settled), proportional to the width in between and
    # beyond (the pile's height grows with it); the same at any grain size of the same width
    fills = {float(r["box_w"]): float(r["sim_time"]) for r in cost
             if r["phase"] == "fill" and r["grain_d"] == "1" and r["dispersity"] == "0"}
    (w1, f1), (w2, f2) = sorted(fills.items())[:2]
    out = []
    for study, shapes, points in STUDIES:
        for p in points:
            v = {"box_w": "34", "grain_d": "1", "dispersity": "0", **p}
            n, dt, _ = setup(lmp, work, "_".join(f"{k}{x}" for k, x in v.items()), v)
            w, gd, s = float(v["box_w"]), float(v["grain_d"]), float(v["dispersity"])
            area = n * gd ** 2 * (1 + s * s / 12) / 1900  # <d_g^2>; the paper's area = 1
            t_fill = f1 + (f2 - f1) * (w - w1) / (w2 - w1)
            t_dis = DISCHARGE_PAPER * area
            core_h = (t_fill + t_dis) / dt * n * ns * 1e-9 / 3600
            scenes = len(shapes) * L_VALUES * REPLICAS
            out.append({"study": study, "shapes": " ".join(shapes), **v, "ngrains": n,
                        "dt": f"{dt:.4g}", "fill_time": f"{t_fill:.0f}",
                        "discharge_time": f"{t_dis:.0f}", "ns_per_atom_step": f"{ns:.4g}",
                        "core_h_per_scene": f"{core_h:.3g}", "scenes": scenes,
                        "core_h": f"{core_h * scenes:.3g}"})
    w = csv.DictWriter(sys.stdout, list(out[0]), lineterminator="\n")
    w.writeheader()
    w.writerows(out)


# ------------------------------------------------------------------------------ ranks --
# The large scenes of the studies, and the rank counts of the prediction.
RANK_SCENES = [{"box_w": "34", "grain_d": "1"}, {"box_w": "68", "grain_d": "1"},
               {"box_w": "136", "grain_d": "1"}, {"box_w": "34", "grain_d": "0.25"}]
RANK_COUNTS = [1, 2, 4, 8, 16, 32, 64]
# LAMMPS exchanges ghosts in two swaps per decomposed dimension (one each way; at a wall the
# swap still sends an empty message), forward (x, v, omega) and reverse (f, torque) every step.
MESSAGES_PER_DIM = 4


def grids(p):
    """The px x py grids of p ranks."""
    return [(px, p // px) for px in range(1, p + 1) if p % px == 0]


def ranks_model(perf):
    """The model's constants from the benchmark (the paper's scene, box_w 34, grain_d 1):
    us per atom-step on one rank, the imbalance of two ranks, the latency of one message (us),
    and the cost of the halo per unit of its length (us per d of the paper's pile height H).
    Two ranks cut the pile into columns at the exit: one face of length H each, MESSAGES_PER_DIM
    messages; their Comm time beyond those messages' latency is the halo's transfer."""
    t1, t2 = perf["np1_us_per_step"], perf["np2_us_per_step"]
    comm2 = perf["np2_comm_min_us_per_step"]
    latency = perf["mpi_message_us"]["8_bytes"]
    per_atom = t1 / perf["atoms"]
    imbalance = (t2 - comm2) / (t1 / 2) - 1
    halo = (comm2 - MESSAGES_PER_DIM * latency)  # us for one face of the paper's pile height
    return per_atom, imbalance, latency, halo


def step_us(model, atoms, box_w, height, grain_d, h_paper, px, py):
    """Predicted wall time of one step (us) on a px x py grid over a pile box_w wide and height
    high: the busiest rank's share of the atoms, times the imbalance of two ranks, plus its ghost
    exchange: MESSAGES_PER_DIM messages per decomposed dimension, and its halo, an interior
    rank's faces (two per dimension cut more than once), whose atoms per unit length scale as
    1/grain_d (a ghost layer grain_d thick of grains grain_d across)."""
    per_atom, imbalance, latency, halo = model
    if px * py == 1:
        return per_atom * atoms
    dims = (px > 1) + (py > 1)
    faces = min(px - 1, 2) * height / py + min(py - 1, 2) * box_w / px
    comm = MESSAGES_PER_DIM * dims * latency + halo * faces / h_paper / grain_d
    return per_atom * atoms / (px * py) * (1 + imbalance) + comm


def ranks(perf_json, cost_csv, lmp, work):
    """beyond-ranks.csv: per scene and rank count (label wBOX_W-dGRAIN_D-pRANKS) the best grid's
    step time, speed-up and efficiency; the rows check-wBOX_W-dGRAIN_D put the model beside the
    2-rank rows of the cost table (measured_speedup)."""
    import json
    with open(perf_json) as f:
        perf = json.load(f)
    model = ranks_model(perf)
    scenes = {}
    for v in RANK_SCENES + [{"box_w": "34", "grain_d": "1"}]:
        key = (v["box_w"], v["grain_d"])
        if key not in scenes:
            n, _, pile = setup(lmp, work, f"ranks_w{key[0]}_d{key[1]}", v)
            scenes[key] = (n, pile)
    h_paper = scenes[("34", "1")][1]

    def row(label, box_w, grain_d, p, grid, measured=""):
        """One row: the scene's step on `grid` (px, py) of p ranks against one rank."""
        n, pile = scenes[(box_w, grain_d)]
        args = (model, n, float(box_w), pile, float(grain_d), h_paper)
        t1, t = step_us(*args, 1, 1), step_us(*args, *grid)
        return {"label": label, "box_w": box_w, "grain_d": grain_d, "ngrains": n,
                "pile_height": f"{pile:.4g}", "ranks": p, "grid": f"{grid[0]}x{grid[1]}",
                "atoms_per_rank": round(n / p), "step_us": f"{t:.4g}", "speedup": f"{t1 / t:.3g}",
                "efficiency": f"{t1 / t / p:.3g}", "measured_speedup": measured}

    out = []
    for v in RANK_SCENES:
        n, pile = scenes[(v["box_w"], v["grain_d"])]
        args = (model, n, float(v["box_w"]), pile, float(v["grain_d"]), h_paper)
        for p in RANK_COUNTS:
            grid = min(grids(p), key=lambda g: step_us(*args, *g))
            out.append(row(f"w{v['box_w']}-d{v['grain_d']}-p{p}", v["box_w"], v["grain_d"], p,
                           grid))
    # the check: each box_w measured on 1 and 2 ranks (the cost table's discharges)
    with open(cost_csv) as f:
        cost = [r for r in csv.DictReader(f) if r["phase"] == "discharge"]
    for r2 in (r for r in cost if r["ranks"] == "2"):
        r1 = next(r for r in cost if r["ranks"] == "1" and r["box_w"] == r2["box_w"] and
                  r["grain_d"] == r2["grain_d"])
        if (r2["box_w"], r2["grain_d"]) in scenes:
            measured = float(r1["wall_s_per_time"]) / float(r2["wall_s_per_time"])
            out.append(row(f"check-w{r2['box_w']}-d{r2['grain_d']}", r2["box_w"], r2["grain_d"],
                           2, (2, 1), f"{measured:.3g}"))
    w = csv.DictWriter(sys.stdout, list(out[0]), lineterminator="\n")
    w.writeheader()
    w.writerows(out)


def main(argv):
    if not argv:
        sys.exit(__doc__)
    if argv[0] == "predict":
        return predict(argv[1], argv[2], argv[3])
    if argv[0] == "ranks":
        return ranks(argv[1], argv[2], argv[3], argv[4])
    w = csv.DictWriter(sys.stdout, COLUMNS, lineterminator="\n")
    w.writeheader()
    for arg in argv:
        label, spec = arg.split("=", 1)
        path, _, phase = spec.partition(":")
        for r in rows(label, path, phase):
            w.writerow(r)


if __name__ == "__main__":
    main(sys.argv[1:])
