#!/usr/bin/env python3
"""Test: the sweep runner passes the size variables (box_w, grain_d, dispersity) of a grid row
and of --set to in.silo, and names them in the scene's directory, so that a scene of another
size never shares (or is skipped as done in) the directory of the paper's scene.
Runs no LAMMPS (--dry-run); a second of runtime.
"""

import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import SWEEP, Checks, workdir  # noqa: E402


def main():
    c = Checks("test_sweep_sizes")
    root = workdir("silo-sweep-sizes-")
    c.cleanup.append(root)
    grid = os.path.join(root, "grid.tsv")
    with open(grid, "w") as f:
        f.write("index\tshape\tW\tL\tseed\tvars\n"
                "1\tcircle\t6\t6.3\t1\tgrain_d=0.25 box_w=68\n"
                "2\tcircle\t6\t6.3\t1\t\n")
    runs = os.path.join(root, "runs")

    def sweep(*args):
        r = subprocess.run([sys.executable, SWEEP, "--grid", grid, "--runs", runs, "--mode",
                            "serial", "--lmp", "/bin/true", *args], capture_output=True,
                           text=True, timeout=60)
        return r.returncode, r.stdout + r.stderr

    rc, out = sweep("--dry-run", "--set", "dispersity=0.2")
    lines = [l for l in out.splitlines() if l.startswith("(cd ")]
    c.check(rc == 0 and len(lines) == 2, f"dry run: two commands (rc {rc})")
    if len(lines) == 2:
        c.check(f"{runs}/circle_W6_L6.3_s1_box_w68_grain_d0.25_dispersity0.2 &&" in lines[0] and
                "-var grain_d 0.25 -var box_w 68 -var dispersity 0.2" in lines[0],
                f"row sizes and --set: directory and variables ({lines[0]})")
        c.check(f"{runs}/circle_W6_L6.3_s1_dispersity0.2 &&" in lines[1] and
                "-var grain_d" not in lines[1], f"--set only ({lines[1]})")
    rc, out = sweep("--list")
    names = [l.split("\t")[1] for l in out.splitlines() if "\t" in l]
    c.check(names == ["circle_W6_L6.3_s1_box_w68_grain_d0.25", "circle_W6_L6.3_s1"],
            f"the paper's scene keeps its name beside a smaller-grain one: {names}")
    c.done()


if __name__ == "__main__":
    main()
