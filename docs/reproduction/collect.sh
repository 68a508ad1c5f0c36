#!/usr/bin/env bash
# Copy sweeps' results into docs/results/ (small text tables), so that make.sh can rebuild the
# report without the runs:
#   bash docs/reproduction/collect.sh [--csd PATH] [--replace] [--variant NAME VRUNS]... [RUNS]...
# Each RUNS is an `inputs/sweep --runs` directory at the scene defaults (the paper's grid,
# grid-extra.tsv's shapes, ...); its scenes' scene.run.csv are refreshed first by
# `inputs/sweep --analysis-only`. A VRUNS holds scenes run with other settings (`sweep --set`),
# kept apart as variant NAME: kn2e8 (the paper's stiffness, --set kn=2e8), thick2 and thick4
# (bars 2 and 4 d thick, --set bar_thick=2 or 4), ellcentres (ellipses measured between the
# grain centres, --set ell_centres=1), seeds (other packings of grid scenes, --replicas, without
# the grid's own seeds); make.sh compares each with the same scenes at the defaults. Writes
# docs/results/runs.csv, runs-NAME.csv and scenes*.tsv (status and wall time of every finished
# scene), with run sources named by scene, not by path. The committed tables are merged into,
# not overwritten: a scene found under RUNS replaces its row, the other rows stay, so a grid run
# over several sessions (whose runs directories do not survive) accumulates. --replace starts
# the tables afresh from RUNS alone.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
res=$(cd "$here/../results" && pwd)
csd=${SILO_CSD:-csd}
variants=()
replace=0
while [[ $# -gt 0 && $1 == --* ]]; do
  case $1 in
    --csd) csd=$2; shift 2 ;;
    --variant)
      [[ $# -ge 3 && $2 =~ ^[A-Za-z0-9_-]+$ ]] ||
        { echo "collect.sh: --variant needs a name (letters, digits, - or _) and a runs" \
            "directory" >&2; exit 2; }
      variants+=("$2" "$3"); shift 3 ;;
    --replace) replace=1; shift ;;
    *) echo "collect.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[[ $# -gt 0 || ${#variants[@]} -gt 0 ]] ||
  { echo "collect.sh: give at least one runs directory" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# merge NEW into the committed table OLD (same header; rows keyed by their first field, NEW's
# win), sorted by that key after the header
merge() { # old new [--tsv]
  if [[ $replace == 1 || ! -s $1 ]]; then cp "$2" "$1"; return; fi
  "$csd" merge "$@"
}

one() { # output csv, output tsv, runs dirs...
  local csv=$1 tsv=$2 csvs=() runs
  shift 2
  shopt -s nullglob
  for runs in "$@"; do
    # each finished scene's scene.run.csv, redone where csd is newer
    python3 "$here/../../inputs/sweep" --runs "$runs" --analysis-only --csd "$csd" \
      > /dev/null 2>&1 || true
    csvs+=("$runs"/*/scene.run.csv)
  done
  "$csd" scenes "$@" -o "$tmp/tsv"
  [[ ${#csvs[@]} -gt 0 ]] || { echo "collect.sh: no scene.run.csv under $*" >&2; exit 2; }
  "$csd" table "${csvs[@]}" --format csv |
    sed -E 's#^"?/[^,]*/([^/,]+)/scene\.series\.txt"?,#\1,#' > "$tmp/named.csv"
  # clogged from in.silo's verdict, which also sees an arch over the exit that holds the last
  # grains (csd sees only the count)
  "$csd" table "$tmp/named.csv" --format csv --clogged-from "$tmp/tsv" -o "$tmp/csv"
  merge "$csv" "$tmp/csv"
  merge "$tsv" "$tmp/tsv" --tsv
  echo "collect.sh: $csv ($(($(wc -l < "$csv") - 1)) runs, ${#csvs[@]} from $*), $tsv" >&2
}
[[ $# -eq 0 ]] || one "$res/runs.csv" "$res/scenes.tsv" "$@"
for ((i = 0; i < ${#variants[@]}; i += 2)); do
  one "$res/runs-${variants[i]}.csv" "$res/scenes-${variants[i]}.tsv" "${variants[i + 1]}"
done
