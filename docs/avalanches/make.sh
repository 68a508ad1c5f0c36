#!/usr/bin/env bash
# docs/avalanches.md and its figures from the committed avalanche files, without LAMMPS:
#   bash docs/avalanches/make.sh [path/to/csd]
# `csd report avalanches` reads docs/results/avalanches/*.avalanches.txt and scenes.tsv (from
# collect.sh) and writes docs/results/avalanches.csv and avalanche-rates.csv, the figures in
# docs/avalanches/figs/ and docs/avalanches.md from the prose in report.md.in.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
csd=${1:-${SILO_CSD:-csd}}
command -v "$csd" >/dev/null || { echo "make.sh: no csd ($csd); give its path" >&2; exit 2; }
"$csd" report avalanches --docs "$here/.."
