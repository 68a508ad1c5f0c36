#!/usr/bin/env bash
# An analysis variant: the finished scenes of a sweep's runs directory analysed again with other
# `csd run` options, into docs/results/runs-NAME.csv (sources named by scene):
#   bash docs/reproduction/reanalyse.sh [--csd PATH] [--replace] NAME RUNS [csd run options]...
# An existing runs-NAME.csv (perhaps collected from runs that are gone) is kept unless --replace.
# e.g. window6 (the window ends when the free surface is 6 d above the obstacle's top, not 2 d):
#   bash docs/reproduction/reanalyse.sh window6 /path/to/replica-runs --surface-stop 6
# Each scene is read from its directory name, SHAPE_WW_LL_sSEED, as inputs/sweep names it.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
csd=${SILO_CSD:-csd}
replace=0
while [[ ${1:-} == --* ]]; do
  case $1 in
    --csd) csd=$2; shift 2 ;;
    --replace) replace=1; shift ;;
    *) echo "reanalyse.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[[ $# -ge 2 && $1 =~ ^[A-Za-z0-9_-]+$ ]] ||
  { echo "reanalyse.sh: give a variant name (letters, digits, - or _) and a runs directory" >&2
    exit 2; }
name=$1 runs=$2
shift 2
out=$here/../results/runs-$name.csv
[[ $replace == 1 || ! -e $out ]] ||
  { echo "reanalyse.sh: docs/results/runs-$name.csv exists; give --replace to overwrite it" >&2
    exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for done in "$runs"/*/scene.done; do
  dir=${done%/scene.done} scene=$(basename "${done%/scene.done}")
  [[ $scene =~ ^([a-z0-9]+)_W([0-9.]+)_L([0-9.]+)_s([0-9]+)$ ]] || continue
  [[ ${BASH_REMATCH[1]} != none ]] || continue # no obstacle, no C_SD
  mkdir -p "$tmp/$scene"
  "$csd" run "$dir/scene.series.txt" --shape "${BASH_REMATCH[1]}" --W "${BASH_REMATCH[2]}" \
    --L "${BASH_REMATCH[3]}" --seed "${BASH_REMATCH[4]}" --csv -q -o "$tmp/$scene/run.csv" "$@"
done
shopt -s nullglob
csvs=("$tmp"/*/run.csv)
[[ ${#csvs[@]} -gt 0 ]] || { echo "reanalyse.sh: no finished scene under $runs" >&2; exit 2; }
# the sources by scene, not by path, and clogged from in.silo's verdict, as collect.sh has them
"$csd" table "${csvs[@]}" --format csv | sed -E 's#^"?/[^,]*/([^/,]+)/scene\.series\.txt"?,#\1,#' \
  > "$tmp/named.csv"
"$csd" scenes "$runs" -o "$tmp/scenes.tsv"
"$csd" table "$tmp/named.csv" --format csv --clogged-from "$tmp/scenes.tsv" -o "$out"
echo "reanalyse.sh: docs/results/runs-$name.csv (${#csvs[@]} runs from $runs, csd run $*)" >&2
