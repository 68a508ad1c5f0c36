#!/usr/bin/env python3
"""Compare the series of one scene run with two pair styles (inputs/in.silo -var pair plugin and
-var pair stock, the same seed and input) row by row, as written (12 significant digits), and
append a row to docs/results/pair2d-identity.csv: scene,rows,identical_rows,header_identical.
  python3 tests/benchmarks/silo/same_series.py SCENE PLUGIN.series.txt STOCK.series.txt"""
import pathlib
import sys

scene, a, b = sys.argv[1:4]
la, lb = (pathlib.Path(p).read_text().splitlines() for p in (a, b))
ra, rb = ([l for l in x if not l.startswith("#")] for x in (la, lb))
same = 0
for x, y in zip(ra, rb):
    if x != y:
        break
    same += 1
out = pathlib.Path(__file__).resolve().parents[3] / "docs/results/pair2d-identity.csv"
new = not out.exists()
with out.open("a") as f:
    if new:
        f.write("scene,rows,identical_rows,header_identical\n")
    f.write(f"{scene},{max(len(ra), len(rb))},{same},{int(la[0] == lb[0])}\n")
print(f"{scene}: {same} of {max(len(ra), len(rb))} rows identical")
