"""docs/beyond: the committed report is what the committed tables give (python3 standard library;
needs csd and gnuplot).

  SILO_CSD=path/to/csd python3 tests/docs/test_beyond_report.py
"""

import os
import shutil
import subprocess
import sys

from docs_check import CSD, REPO, check, read, run


def test_report_regenerates(tmp):
    docs = os.path.join(tmp, "docs")
    shutil.copytree(os.path.join(REPO, "docs"), docs)
    shutil.rmtree(os.path.join(docs, "beyond", "figs"))
    r = subprocess.run([CSD, "report", "beyond", "--docs", docs], capture_output=True, text=True)
    check(r.returncode == 0, f"csd report beyond runs from the committed files "
                             f"({r.stderr.strip()[-300:]})")
    for f in ["beyond.md", "results/beyond.csv"]:
        check(read(os.path.join(docs, f)) == read(os.path.join(REPO, "docs", f)),
              f"the regenerated docs/{f} is the committed one (rerun csd report beyond)")
    md = read(os.path.join(docs, "beyond.md"))
    check("@" not in md.replace("`@", ""), "no placeholder is left in the report")
    check("(beyond/figs/csd_vs_L_beyond.png)" in md, "the report shows the C_SD-against-L figure")
    # a study's table that is missing its reference scene is refused with the reason
    os.remove(os.path.join(docs, "results", "runs-replicas.csv"))
    r = subprocess.run([CSD, "report", "beyond", "--docs", docs], capture_output=True, text=True)
    check(r.returncode != 0 and "runs-replicas.csv" in r.stderr,
          f"without the paper's scene's runs it names the missing table ({r.stderr.strip()[-200:]})")


if __name__ == "__main__":
    sys.exit(run(test_report_regenerates))
