#!/usr/bin/env bash
# docs/reproduction.md and its figures from the committed results, without LAMMPS:
#   bash docs/reproduction/make.sh [path/to/csd]
# `csd report reproduction` reads docs/results/runs.csv (one row per scene of the grid, `csd table
# --format csv`), docs/results/runs-NAME.csv (some scenes with one setting changed, optional; the
# variants the report shows, from collect.sh --variant), runs-replicas.csv, pair2d-identity.csv
# and docs/results/snapshots/*.png; it writes docs/results/csd.csv, csd.md and replicas.csv, the
# figures in docs/reproduction/figs/ and docs/reproduction.md from the prose in report.md.in.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
csd=${1:-${SILO_CSD:-csd}}
command -v "$csd" >/dev/null || { echo "make.sh: no csd ($csd); give its path" >&2; exit 2; }
"$csd" report reproduction --docs "$here/.."
