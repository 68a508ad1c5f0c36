"""What the docs tests share: the checkout, the csd they run, and their pass/fail lines."""

import os
import shutil
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CSD = os.environ.get("SILO_CSD") or shutil.which("csd")


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        sys.exit(1)


def read(path):
    with open(path) as f:
        return f.read()


def run(test):
    """Runs test(tmp) in a fresh temporary directory; 1 without a csd to run."""
    if not CSD:
        print("no csd: set SILO_CSD")
        return 1
    with tempfile.TemporaryDirectory() as tmp:
        test(tmp)
    return 0
