"""docs/reproduction: the committed report is what the committed results give, and collect.sh
merges new runs into the committed tables (python3 standard library; needs csd and gnuplot).

  SILO_CSD=path/to/csd python3 tests/docs/test_reproduction.py
"""

import glob
import os
import shutil
import subprocess
import sys
import tempfile

from docs_check import CSD, REPO, check, read


def copy_docs(tmp):
    docs = os.path.join(tmp, "docs")
    shutil.copytree(os.path.join(REPO, "docs"), docs)
    # collect.sh calls inputs/sweep relative to itself
    shutil.copytree(os.path.join(REPO, "inputs"), os.path.join(tmp, "inputs"))
    return docs


def test_report_regenerates(tmp):
    docs = copy_docs(tmp)
    for f in os.listdir(os.path.join(docs, "reproduction", "figs")):
        os.remove(os.path.join(docs, "reproduction", "figs", f))
    r = subprocess.run(["bash", os.path.join(docs, "reproduction", "make.sh"), CSD],
                       capture_output=True, text=True)
    check(r.returncode == 0, f"make.sh runs from the committed results ({r.stderr.strip()[-300:]})")
    for f in ["reproduction.md", "results/csd.csv", "results/csd.md"]:
        check(read(os.path.join(docs, f)) == read(os.path.join(REPO, "docs", f)),
              f"the regenerated docs/{f} is the committed one (rerun docs/reproduction/make.sh)")
    figs = set(os.listdir(os.path.join(docs, "reproduction", "figs")))
    committed = set(os.listdir(os.path.join(REPO, "docs", "reproduction", "figs")))
    check(figs == committed, f"make.sh draws the committed figures ({len(figs)} files; "
                             f"missing {sorted(committed - figs)}, new {sorted(figs - committed)})")
    md = read(os.path.join(docs, "reproduction.md"))
    left = [l for l in md.splitlines() if l.startswith("@") and l.endswith("@")]
    check(not left, f"no placeholder is left in the report ({left})")
    for f in sorted(x for x in committed if x.endswith(".png")):
        check(f"(reproduction/figs/{f})" in md, f"the report shows {f}")


def test_unknown_variant_is_refused(tmp):
    docs = copy_docs(tmp)
    with open(os.path.join(docs, "reproduction", "report.md.in"), "a") as f:
        f.write("\n@VARIANT nosuch@\n")
    r = subprocess.run(["bash", os.path.join(docs, "reproduction", "make.sh"), CSD],
                       capture_output=True, text=True)
    check(r.returncode == 2 and "unknown variant nosuch" in r.stderr,
          f"make.sh refuses a variant it has no labels for ({r.stderr.strip()[-200:]})")


def test_collect_merges(tmp):
    docs = copy_docs(tmp)
    runs_csv = os.path.join(docs, "results", "runs.csv")
    lines = read(runs_csv).splitlines()
    header, rows = lines[0], lines[1:]
    # one committed scene rerun with another Q, and one new scene
    old = rows[0].split(",")
    redo = list(old)
    qcol = header.split(",").index("Q")
    redo[qcol] = "123.5"
    new = list(redo)
    new[0] = "zzz_new_W6_L3.2_s1"
    runs = os.path.join(tmp, "runs")
    for row in (redo, new):
        d = os.path.join(runs, row[0])
        os.makedirs(d)
        src = '"' + os.path.join(d, "scene.series.txt") + '"'
        with open(os.path.join(d, "scene.run.csv"), "w") as f:
            f.write(header + "\n" + ",".join([src] + row[1:]) + "\n")
        with open(os.path.join(d, "scene.done"), "w") as f:
            f.write("status empty\ntime 99\ncounted 1700\nremaining 200\nsegments 1\n")
        with open(os.path.join(d, "scene.wall"), "w") as f:
            f.write("77.5\n")
    r = subprocess.run(["bash", os.path.join(docs, "reproduction", "collect.sh"), "--csd", CSD,
                        runs], capture_output=True, text=True)
    check(r.returncode == 0, f"collect.sh merges a runs directory ({r.stderr.strip()[-300:]})")
    merged = read(runs_csv).splitlines()
    check(merged[0] == header, "the header stays")
    check(len(merged) == len(lines) + 1, f"one row more ({len(merged) - 1} runs, was {len(rows)})")
    got = {l.split(",")[0]: l.split(",") for l in merged[1:]}
    check(float(got[old[0]][qcol]) == 123.5, "the rerun scene's row is replaced")
    check(new[0] in got, "the new scene's row is added")
    check(got[rows[1].split(",")[0]] == rows[1].split(","), "the other rows stay as they were")
    check(merged[1:] == sorted(merged[1:], key=lambda l: l.split(",")[0]), "rows sorted by scene")
    tsv = read(os.path.join(docs, "results", "scenes.tsv")).splitlines()
    check(sum(l.startswith(new[0] + "\t") for l in tsv) == 1 and
          any(l.startswith(old[0] + "\tempty\t99\t1700\t200\t1\t77.5") for l in tsv),
          "scenes.tsv gets the new scene and the rerun scene's new status")
    before = read(runs_csv)
    r = subprocess.run(["bash", os.path.join(docs, "reproduction", "collect.sh"), "--csd", CSD,
                        "--variant", "thick9", runs], capture_output=True, text=True)
    variant = read(os.path.join(docs, "results", "runs-thick9.csv")).splitlines()
    check(r.returncode == 0 and read(runs_csv) == before and variant[0] == header and
          sorted(l.split(",")[0] for l in variant[1:]) == sorted([old[0], new[0]]) and
          os.path.exists(os.path.join(docs, "results", "scenes-thick9.tsv")),
          "--variant NAME writes runs-NAME.csv and scenes-NAME.tsv, runs.csv untouched")
    r = subprocess.run(["bash", os.path.join(docs, "reproduction", "collect.sh"), "--csd", CSD,
                        "--variant", "a/b", runs], capture_output=True, text=True)
    check(r.returncode == 2 and "--variant needs a name" in r.stderr,
          f"a variant name with a slash is refused ({r.stderr.strip()})")
    r = subprocess.run(["bash", os.path.join(docs, "reproduction", "collect.sh"), "--csd", CSD,
                        "--replace", runs], capture_output=True, text=True)
    check(r.returncode == 0 and len(read(runs_csv).splitlines()) == 3,
          "--replace keeps only the runs given")


def test_new_shape_in_report(tmp):
    """A shape added to a shapes file ($SILO_SHAPES) appears in the report with its runs."""
    docs = copy_docs(tmp)
    shapes = os.path.join(tmp, "shapes.tsv")
    with open(shapes, "w") as f:
        f.write(read(os.path.join(REPO, "inputs", "shapes.tsv")) +
                "disc6\tcircle\t6\t6\tno\tDisc ($6d$)\t-\t-\t-\t-\t-\n")
    # the square's runs again as disc6's, in runs.csv and every variant's table: the same
    # numbers under the new name
    for runs_csv in glob.glob(os.path.join(docs, "results", "runs*.csv")):
        lines = read(runs_csv).splitlines()
        disc = [l.replace("square", "disc6") for l in lines[1:] if l.split(",")[1] == "square"]
        with open(runs_csv, "w") as f:
            f.write("\n".join(lines + disc) + "\n")
    env = dict(os.environ, SILO_SHAPES=shapes)
    r = subprocess.run(["bash", os.path.join(docs, "reproduction", "make.sh"), CSD],
                       capture_output=True, text=True, env=env)
    check(r.returncode == 0, f"make.sh runs with the fixture's shapes ({r.stderr.strip()[-300:]})")
    md = read(os.path.join(docs, "reproduction.md"))
    square = [l for l in md.splitlines() if l.startswith("| Square ($8d$) (not in the paper) |")]
    check(len(square) == 1 and
          square[0].replace("Square ($8d$)", "Disc ($6d$)") in md.splitlines(),
          "the C_SD table has a row for disc6 under its label, with the square's numbers")
    per_shape = [l for l in md.splitlines() if l.startswith("| disc6 |")]
    check(len(per_shape) == md.count("| square |") and per_shape,
          f"every per-shape table that has the square has disc6 ({len(per_shape)} rows)")


def main():
    if not CSD:
        print("no csd: set SILO_CSD")
        return 1
    for t in (test_report_regenerates, test_unknown_variant_is_refused, test_collect_merges,
              test_new_shape_in_report):
        with tempfile.TemporaryDirectory() as tmp:
            t(tmp)
    return 0


if __name__ == "__main__":
    sys.exit(main())
