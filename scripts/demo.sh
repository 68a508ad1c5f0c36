#!/usr/bin/env bash
# The main job, small: builds SiloCSD, runs the demonstration grid (inputs/grid-demo.tsv: circle
# and triangle obstacles at three heights and the no-obstacle reference, 800 soft grains) with
# the resumable sweep runner on all cores, and builds the per-run table, the C_SD table and the
# plots with csd. A few minutes on two cores; rerunning resumes or skips what is done.
#   scripts/demo.sh [RUN_DIR]          (default ./runs-demo)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-$top/runs-demo}
bash "$top/scripts/build.sh" "$top/build"
python3 "$top/inputs/sweep" --demo --runs "$runs" --lmp "$top/build/lammps-plugin/lmp_silo" \
  --csd "$top/build/analysis/csd"
echo "demo: per-scene outputs, tables and plots are under $runs"
