#!/bin/bash
# Regenerates the tables and figures of this directory from its committed profile files:
#   bash docs/results/profiles/make.sh [path/to/csd]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
csd=${1:-${SILO_CSD:-csd}}
cd "$here"
mkdir -p load circle-exit triangle-exit
# blocks ending at steps 90000 .. 630000 (dt = 1/4500): the steady discharge t = 10 .. 140
"$csd" profile circle.profile.txt triangle.profile.txt --label circle triangle \
  --from 90000 --to 630000 --plot load > load.md
for s in circle triangle; do
  "$csd" exit "$s.exit.txt" --W 6 --from 90000 --to 630000 --plot "$s-exit" > "$s-exit.md"
done
