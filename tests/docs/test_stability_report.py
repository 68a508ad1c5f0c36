"""docs/stability: the committed report, budgets and error curves are what the committed study
results and reproduction tables give (python3 standard library; needs csd and gnuplot).

  SILO_CSD=path/to/csd python3 tests/docs/test_stability_report.py
"""

import os
import shutil
import subprocess
import sys

from docs_check import CSD, REPO, check, read, run

OUTPUTS = ["stability.md", "stability/budget.json", "stability/budget_kn2e8.json",
           "stability/error_vs_core.csv", "stability/error_vs_core_kn2e8.csv"]


def test_report_regenerates(tmp):
    docs = os.path.join(tmp, "docs")
    shutil.copytree(os.path.join(REPO, "docs"), docs)
    for f in OUTPUTS + ["stability/error_vs_span.png", "stability/error_vs_core.png"]:
        os.remove(os.path.join(docs, f))
    r = subprocess.run(["bash", os.path.join(docs, "stability", "report.sh")],
                       capture_output=True, text=True, env=dict(os.environ, SILO_CSD=CSD))
    check(r.returncode == 0, f"report.sh runs from the committed files ({r.stderr.strip()[-300:]})")
    for f in OUTPUTS:
        check(read(os.path.join(docs, f)) == read(os.path.join(REPO, "docs", f)),
              f"the regenerated docs/{f} is the committed one (rerun docs/stability/report.sh)")
    md = read(os.path.join(docs, "stability.md"))
    left = [l for l in md.splitlines() if l.startswith("@") and l.endswith("@")]
    check(not left, f"no placeholder is left in the report ({left})")
    for fig in ("error_vs_span.png", "error_vs_core.png"):
        check(os.path.getsize(os.path.join(docs, "stability", fig)) > 0
              and f"(stability/{fig})" in md, f"the report shows {fig}")
    kept = os.listdir(os.path.join(docs, "stability"))
    check("results.csv" in kept and "report.md.in" in kept,
          "the study's own files beside the figures are left in place")


if __name__ == "__main__":
    sys.exit(run(test_report_regenerates))
