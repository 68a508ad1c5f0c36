#!/usr/bin/env bash
# docs/stability.md from the study's committed results (results.csv, collision.csv,
# convergence/*.csv) and the prose in report.md.in; figures by gnuplot into docs/stability/.
#   docs/stability/report.sh
# `csd report stability` ($SILO_CSD, else csd on the PATH, else build/analysis/csd) also writes
# the budget for a C_SD error of +-0.01 from the reproduction's tables (docs/results/runs*.csv,
# scenes*.tsv): budget*.json and the measured curves error_vs_core*.csv.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
csd=${SILO_CSD:-$(command -v csd || echo "$here/../../build/analysis/csd")}
"$csd" report stability --docs "$here/.."
