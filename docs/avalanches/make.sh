#!/usr/bin/env bash
# docs/avalanches.md and its figures from the committed avalanche files, without LAMMPS:
#   bash docs/avalanches/make.sh [path/to/csd]
# Reads docs/results/avalanches/*.avalanches.txt and scenes.tsv (from collect.sh); writes
# docs/results/avalanches.csv (`csd avalanches --csv`), the figures in docs/avalanches/figs/ and
# docs/avalanches.md from the prose in report.md.in.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
res=$(cd "$here/../results" && pwd)
csd=${1:-${SILO_CSD:-csd}}
command -v "$csd" >/dev/null || { echo "make.sh: no csd ($csd); give its path" >&2; exit 2; }
[[ $csd != */* ]] || csd=$(realpath "$csd") # it runs from docs/
# the no-obstacle runs first: the tables list scenes in the order of the files
shopt -s nullglob
files=("$res"/avalanches/none_*.avalanches.txt)
for f in "$res"/avalanches/*.avalanches.txt; do [[ $(basename "$f") == none_* ]] || files+=("$f"); done
((${#files[@]})) || { echo "make.sh: no docs/results/avalanches/*.avalanches.txt" >&2; exit 2; }
figs=$here/figs
mkdir -p "$figs"
rm -f "$figs"/*
# the files by their names relative to docs/, so that the outputs do not depend on the checkout
cd "$here/.."
rel=("${files[@]#"$PWD/"}")
"$csd" avalanches "${rel[@]}" --csv -o results/avalanches.csv
"$csd" avalanches "${rel[@]}" --plot "$figs" > /dev/null 2>&1

while IFS= read -r line; do
  case $line in
    @TABLE@) "$csd" avalanches "${rel[@]}" --markdown ;;
    @PROTOCOL@) grep -h -m1 '^# SiloCSD avalanches' "${rel[0]}" | sed 's|^# |    |' ;;
    @SCENES@)
      echo "| scene | status | avalanches recorded | wall time (s, one core) |"
      echo "|---|---|---|---|"
      tail -n +2 results/avalanches/scenes.tsv | while IFS=$'\t' read -r s st n w; do
        echo "| $s | $st | $n | $w |"
      done ;;
    @FIGS@)
      for f in "$figs"/*.png; do
        [[ -e $f ]] && echo "![$(basename "$f" .png)](avalanches/figs/$(basename "$f"))"
      done ;;
    *) printf '%s\n' "$line" ;;
  esac
done < "$here/report.md.in" > avalanches.md
echo "make.sh: wrote docs/avalanches.md, docs/results/avalanches.csv, docs/avalanches/figs/" >&2
