#!/usr/bin/env bash
# Copy a sweep's results into docs/results/ (small text tables), so that make.sh can rebuild the
# report without the runs:
#   bash docs/reproduction/collect.sh RUNS_DIR [STIFF_RUNS_DIR] [path/to/csd]
# RUNS_DIR is an `inputs/sweep --runs` directory at the scene defaults (its scenes'
# scene.run.csv, refreshed first by `inputs/sweep --analysis-only`), STIFF_RUNS_DIR the same
# at kn = 2e8. Writes docs/results/runs.csv, runs-kn2e8.csv and scenes*.tsv (state,
# status and wall time of every finished scene), with run sources named by scene, not by path.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
res=$(cd "$here/../results" && pwd)
csd=${3:-${SILO_CSD:-csd}}
one() { # runs dir, output csv, output tsv
  local runs=$1
  # each finished scene's scene.run.csv, redone where csd is newer
  python3 "$here/../../inputs/sweep" --runs "$runs" --analysis-only --csd "$csd" > /dev/null 2>&1 ||
    true
  shopt -s nullglob
  local csvs=("$runs"/*/scene.run.csv)
  [[ ${#csvs[@]} -gt 0 ]] || { echo "collect.sh: no scene.run.csv under $runs" >&2; exit 2; }
  "$csd" table "${csvs[@]}" --format csv |
    sed -E "s#^\"?$(cd "$runs" && pwd)/([^/]+)/scene\.series\.txt\"?,#\1,#" > "$2"
  { printf 'scene\tstatus\tdischarge_time\tcounted\tremaining\tsegments\twall_s\n'
    for d in "$runs"/*/scene.done; do
      local dir=${d%/scene.done}
      awk -v s="$(basename "$dir")" -v w="$(awk '{print $1}' "$dir/scene.wall" 2>/dev/null)" \
        '{v[$1] = $2} END {printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\n", s, v["status"], v["time"],
                           v["counted"], v["remaining"], v["segments"], w}' "$d"
    done; } > "$3"
  echo "collect.sh: $2 ($(($(wc -l < "$2") - 1)) runs), $3" >&2
}
one "$1" "$res/runs.csv" "$res/scenes.tsv"
[[ -z ${2:-} ]] || one "$2" "$res/runs-kn2e8.csv" "$res/scenes-kn2e8.tsv"
