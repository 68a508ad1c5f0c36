"""docs/performance.md: the committed report is what `csd report performance` makes of the
committed benchmark results (docs/results/performance.json, pair2d-identity.csv) and its template
(python3 standard library; needs csd).

  SILO_CSD=path/to/csd python3 tests/docs/test_performance_report.py
"""

import os
import shutil
import subprocess
import sys

from docs_check import CSD, REPO, check, read, run


def test_report_regenerates(tmp):
    docs = os.path.join(tmp, "docs")
    shutil.copytree(os.path.join(REPO, "docs"), docs)
    os.remove(os.path.join(docs, "performance.md"))
    r = subprocess.run([CSD, "report", "performance", "--docs", docs], capture_output=True,
                       text=True)
    check(r.returncode == 0, f"csd report performance runs from the committed files "
                             f"({r.stderr.strip()[-300:]})")
    md = read(os.path.join(docs, "performance.md"))
    check(md == read(os.path.join(REPO, "docs", "performance.md")),
          "the regenerated docs/performance.md is the committed one (rerun csd report "
          "performance --docs docs)")
    left = [w for w in md.split() if len(w) > 2 and w.startswith("@") and w.endswith("@")]
    check(not left, f"no placeholder is left in the report ({left})")
    check(os.listdir(os.path.join(docs, "performance")) == ["report.md.in"],
          "the template's directory keeps only the template")


if __name__ == "__main__":
    sys.exit(run(test_report_regenerates))
