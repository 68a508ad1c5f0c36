#!/usr/bin/env bash
# The stability and error-against-run-time study (issue 5), rerun from scratch:
#   docs/stability/run.sh [BUILD_DIR] [RUN_DIR]       (default ./build, /tmp/silo-stability)
# 1. energy error of an undamped collision against steps per contact (seconds);
# 2. the paper's scene (circle, W = 6 d, L = 6.3 d, seed 1, 1900 grains) at kn = 2e5 ... 2e8
#    (gamma_n = gamma_t = 1e4 (kn/2e8)^(3/5), kt = 1.125 kn, dt = t_c/50) and at kn = 2e5 with
#    dt = t_c/15, t_c/25, t_c/100 (one core each; kn = 2e8 is about an hour here);
# 3. csd run / convergence / stability on each, collected into docs/stability/results.csv,
#    then docs/stability/report.sh writes docs/stability.md and its figures.
# A run that is already done (its scene.done exists) is not run again.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build=${1:-$top/build}
runs=${2:-/tmp/silo-stability}
lmp=$build/lammps-plugin/lmp_silo
csd=$build/analysis/csd
mkdir -p "$runs"

# 1. collision energy error (in.collision appends its row to collision.csv)
rm -f "$here/collision.csv"
for kn in 2e5 2e8; do
  for n in 5 10 15 20 30 50 100 200; do
    "$lmp" -in "$here/in.collision" -var kn $kn -var n $n -var csv "$here/collision.csv" \
      -log none -screen none -nocite
  done
done

# 2. scenes
scene() {    # name kn dt_frac
  local d=$runs/$1
  [[ -f $d/scene.done ]] && return
  mkdir -p "$d"
  (cd "$d" && /usr/bin/time -f "%e" -o wall.txt "$lmp" -in "$top/inputs/in.silo" -var shape circle \
    -var W 6 -var L 6.3 -var seed 1 -var kn "$2" -var dt_frac "$3" -var tout 0.05 -var out scene \
    -screen none -nocite)
}
scene kn2e5 2e5 50
scene kn2e6 2e6 50
scene kn2e5_f15 2e5 15
scene kn2e5_f25 2e5 25
scene kn2e5_f100 2e5 100
scene kn2e7 2e7 50
scene kn2e8 2e8 50

# 3. analysis
bash "$here/collect.sh" "$build" "$runs"
SILO_CSD=$csd bash "$here/report.sh"
