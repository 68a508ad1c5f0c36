#!/bin/bash
# The snapshots of the paper's Fig. 5: each shape's scene (W = 6 d, L = 6.3 d, 1900 grains,
# scene defaults, seed 5) 20 time units after the exit opened, by LAMMPS's dump image.
#   bash docs/results/snapshots/make.sh [path/to/lmp_silo] [work directory] [shape ...]
# (default: every shape, the paper's and those beyond it). About a minute per shape on one core
# (the fill takes most of it).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
lmp=${1:-${SILO_LMP:-lmp_silo}}
work=${2:-$(mktemp -d)}
in=$(cd "$here/../../../inputs" && pwd)/in.silo
shift $(($# < 2 ? $# : 2))
# the names of inputs/shapes.tsv, from csd ($SILO_CSD, else csd on the PATH)
shapes=${*:-$(SILO_SHAPES="$(dirname "$in")/shapes.tsv" "${SILO_CSD:-csd}" shapes)}
for s in $shapes; do
  mkdir -p "$work/$s"
  (cd "$work/$s" && "$lmp" -in "$in" -var shape $s -var W 6 -var L 6.3 -var seed 5 \
     -var tmax 20 -var images 20 -var out scene -screen none -log scene.boot.log)
  # the last image: t = 20 (dump image every 20 time units from the opening)
  cp "$(ls "$work/$s"/scene.img.*.png | sort | tail -1)" "$here/$s.png"
done
echo "snapshots: wrote $here/*.png (runs in $work)" >&2
