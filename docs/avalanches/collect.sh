#!/usr/bin/env bash
# Copies the avalanche files of a clog-and-unclog sweep into the committed results:
#   bash docs/avalanches/collect.sh RUNS
# RUNS/<scene>/scene.avalanches.txt -> docs/results/avalanches/<scene>.avalanches.txt, and the
# scene's status and wall time (scene.done, scene.wall) into docs/results/avalanches/scenes.tsv.
# Every finished run is copied: one with few clogs still gives its clogging rate.
# Scenes still running are left out; a scene collected again replaces its files.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
runs=${1:?usage: collect.sh RUNS}
out=$here/../results/avalanches
mkdir -p "$out"
tsv=$out/scenes.tsv
[[ -s $tsv ]] || printf 'scene\tstatus\tavalanches\twall_s\n' > "$tsv"
for dir in "$runs"/*/; do
  dir=${dir%/}
  scene=$(basename "$dir")
  [[ -e $dir/scene.done && -e $dir/scene.avalanches.txt ]] || continue
  status=$(grep '^status ' "$dir/scene.done" | cut -d' ' -f2)
  n=$(grep -vc '^#' "$dir/scene.avalanches.txt" || true)
  cp "$dir/scene.avalanches.txt" "$out/$scene.avalanches.txt"
  wall=$(cut -d' ' -f1 "$dir/scene.wall" 2>/dev/null || echo "")
  grep -v "^$scene"$'\t' "$tsv" > "$tsv.tmp" || true
  printf '%s\t%s\t%s\t%s\n' "$scene" "$status" "$n" "$wall" >> "$tsv.tmp"
  { head -1 "$tsv.tmp"; tail -n +2 "$tsv.tmp" | sort; } > "$tsv"
  rm -f "$tsv.tmp"
done
echo "collect.sh: $(($(wc -l < "$tsv") - 1)) scenes in docs/results/avalanches/" >&2
