#!/usr/bin/env python3
"""docs/performance.md from the benchmark's docs/results/performance.json and the prose in
docs/performance.md.in: every number of the report comes from the json.
  python3 tests/benchmarks/silo/report.py        (run.sh runs it after each benchmark)

In the template, @name@ is one formatted number (the table NUMBERS below) and a line holding only
@TABLE@ is a whole table (TABLES)."""
import json
import pathlib
import re

top = pathlib.Path(__file__).resolve().parents[3]
j = json.loads((top / "docs/results/performance.json").read_text())
triples = j["alternating_pairs"]
load = j["load_average"]

# the goals of issue 13 (benchmark, not timed tests)
GOALS = {"speedup_vs_stock": 1.5, "pair_speedup": 1.8, "mpi_np2_speedup": 1.6}


def met(key):
    return "met" if j[key] >= GOALS[key] else "not met"


def series(key, fmt="{:.1f}"):
    return ", ".join(fmt.format(t[key]) for t in triples)


def breakdown(b):
    return " / ".join("{:.1f}".format(b[s]) for s in ("Pair", "Modify", "Neigh", "Comm", "Other"))


NUMBERS = {
    "steps": "{:,}".format(j["steps_per_run"]),
    "reps": str(len(triples)),
    "atoms": str(j["atoms"]),
    "dt": "{:.4g}".format(j["dt"]),
    "partitions": "{:.2f}".format(j["two_partitions_throughput_vs_one_rank"]),
    "np1_comm": "{:.1f}".format(j["np1_breakdown"]["Comm"]),
    "np2_comm": "{:.1f}".format(j["np2_breakdown"]["Comm"]),
    "goal_speedup": met("speedup_vs_stock"),
    "goal_pair": met("pair_speedup"),
    "goal_mpi": met("mpi_np2_speedup"),
    "load_start": " / ".join("{:.2f}".format(x) for x in load["start_1_5_15_min"]),
    "load_end": " / ".join("{:.2f}".format(x) for x in load["end_1_5_15_min"]),
    "cores": str(load["cores"]),
    "fix_share": "{:.2f} %".format(100 * j["plugin_fix_share_instructions"]),
    "np1_us": "{:.1f}".format(j["np1_us_per_step"]),
    "np2_us": "{:.1f}".format(j["np2_us_per_step"]),
    "comm_min_us": "{:.1f}".format(j["np2_comm_min_us_per_step"]),
    "msg8_us": "{:.2f}".format(j["mpi_message_us"]["8_bytes"]),
    "msg4k_us": "{:.2f}".format(j["mpi_message_us"]["4096_bytes"]),
    # 2 ranks with no imbalance and the measured halo time: half the 1-rank step plus the halo
    "np2_bound": "{:.2f}".format(j["np1_us_per_step"] /
                                 (0.5 * j["np1_us_per_step"] + j["np2_comm_min_us_per_step"])),
}
bound = float(NUMBERS["np2_bound"])
if j["mpi_np2_speedup"] >= GOALS["mpi_np2_speedup"]:
    NUMBERS["mpi_reason"] = "The measured ratio meets the goal of {}x.".format(
        GOALS["mpi_np2_speedup"])
elif bound < GOALS["mpi_np2_speedup"]:
    NUMBERS["mpi_reason"] = (
        "The goal of {}x is out of reach on this machine for that reason, not from the grid "
        "(each rank holds half the grains): for 1900 grains a step is too short for the halo's "
        "fixed cost. A scene with more grains per rank amortises it.").format(
        GOALS["mpi_np2_speedup"])
else:
    NUMBERS["mpi_reason"] = (
        "The bound is above the goal of {}x: the imbalance between the ranks keeps the measured "
        "ratio below it.").format(GOALS["mpi_np2_speedup"])
# the 2d kernel against the stock one in inputs/in.silo: same_series.py's table
ident = [line.split(",") for line in
         (top / "docs/results/pair2d-identity.csv").read_text().splitlines()[1:]]
NUMBERS["identity"] = "; ".join(f"{s}: {same} of {rows} rows identical" +
                                ("" if h == "1" else " (headers differ)")
                                for s, rows, same, h in ident)
# ratios with four decimals (a goal's verdict must not hang on the rounding), mean loads with
# four, grain counts whole, under the json's own names
for key in ("speedup_vs_stock", "speedup_vs_stock_pair", "speedup_vs_stock_instructions",
            "pair_speedup", "pair_speedup_instructions", "mpi_np2_speedup"):
    NUMBERS[key] = "{:.4f}".format(j[key])
for scene in ("plugin", "plugin_stock_pair", "stock"):
    NUMBERS[scene + "_mean_fy"] = "{:.4f}".format(j[scene + "_mean_fy"])
    NUMBERS[scene + "_discharged"] = "{:.0f}".format(j[scene + "_discharged"])

TABLES = {
    "RESULTS": "\n".join([
        "| | plugin, 2d pair (C) | plugin, stock pair (A) | stock (B) |",
        "|---|---|---|---|",
        "| wall time per simulated time unit (s), each triple | {} | {} | {} |".format(
            series("plugin_wall_per_time_unit"), series("plugin_stock_pair_wall_per_time_unit"),
            series("stock_wall_per_time_unit")),
        "| mean of the triples (s) | {:.1f} | {:.1f} | {:.1f} |".format(
            j["plugin_wall_per_time_unit"], j["plugin_stock_pair_wall_per_time_unit"],
            j["stock_wall_per_time_unit"]),
        "| Pair time per step (us), mean | {:.1f} | {:.1f} | |".format(
            1e6 * j["plugin_pair_seconds_per_step"],
            1e6 * j["plugin_stock_pair_pair_seconds_per_step"]),
        "| Pair speed-up per triple (A / C) | {} | | |".format(series("pair_speedup", "{:.2f}")),
        "| ns per atom-step (mean) | {:.0f} | | {:.0f} |".format(
            j["ns_per_atom_step"], j["stock_ns_per_atom_step"]),
        "| loop instructions per atom-step (callgrind) | {:.0f} | | {:.0f} |".format(
            j["plugin_instructions_per_atom_step"], j["stock_instructions_per_atom_step"]),
        "| timing breakdown, first triple: Pair / Modify / Neigh / Comm / Other (%) "
        "| {} | {} | {} |".format(breakdown(triples[0]["plugin_breakdown"]),
                                 breakdown(triples[0]["plugin_stock_pair_breakdown"]),
                                 breakdown(triples[0]["stock_breakdown"])),
        "| grains discharged in the run | {} | {} | {} |".format(
            *(NUMBERS[s + "_discharged"] for s in ("plugin", "plugin_stock_pair", "stock"))),
        "| mean obstacle load Fy (rho d^3 g) | {} | {} | {} |".format(
            *(NUMBERS[s + "_mean_fy"] for s in ("plugin", "plugin_stock_pair", "stock"))),
    ]),
    "RATIOS": "\n".join([
        "| ratio | value | goal |",
        "|---|---|---|",
        "| `speedup_vs_stock`: whole scene, stock (B) / plugin (C), wall | {} | >= {} ({}) |".format(
            NUMBERS["speedup_vs_stock"], GOALS["speedup_vs_stock"], NUMBERS["goal_speedup"]),
        "| the same in loop instructions (callgrind) | {} | |".format(
            NUMBERS["speedup_vs_stock_instructions"]),
        "| whole scene, stock pair (A) / 2d pair (C), wall | {} | |".format(
            NUMBERS["speedup_vs_stock_pair"]),
        "| `pair_speedup`: Pair time per step, A / C | {} | >= {} ({}) |".format(
            NUMBERS["pair_speedup"], GOALS["pair_speedup"], NUMBERS["goal_pair"]),
        "| the same in instructions of the pair kernel (callgrind) | {} | |".format(
            NUMBERS["pair_speedup_instructions"]),
        "| `mpi_np2_speedup`: scene C, 1 -> 2 MPI ranks | {} | >= {} on an idle machine ({}) |"
        .format(NUMBERS["mpi_np2_speedup"], GOALS["mpi_np2_speedup"], NUMBERS["goal_mpi"]),
        "| two scenes as two partitions, throughput against one scene on one rank | {} | |".format(
            NUMBERS["partitions"]),
    ]),
}

out = []
for line in (top / "docs/performance.md.in").read_text().splitlines():
    name = line.strip().strip("@")
    if line.strip() == "@" + name + "@" and name in TABLES:
        out.append(TABLES[name])
        continue
    out.append(re.sub(r"@([a-z0-9_]+)@", lambda m: NUMBERS[m.group(1)], line))
(top / "docs/performance.md").write_text("\n".join(out) + "\n")
print("report: wrote docs/performance.md")
