#!/usr/bin/env bash
# Collect the study's runs into docs/stability/results.csv (csd stability-study: one row per run
# and output interval) and docs/stability/convergence/*.csv (csd convergence: error against
# analysed span and wall time).
#   docs/stability/collect.sh BUILD_DIR RUN_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$1
runs=$2
csd=$build/analysis/csd
mkdir -p "$here/convergence"
"$csd" stability-study "$runs"/*/ -o "$here/results.csv"
for d in "$runs"/*/; do
  [[ -f $d/scene.series.txt ]] || continue
  "$csd" convergence -q "$d/scene.series.txt" --log "$d/scene.log" --csv \
    > "$here/convergence/$(basename "$d").csv"
done
