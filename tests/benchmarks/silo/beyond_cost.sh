#!/usr/bin/env bash
# The cost of the larger scenes (docs/beyond.md, "What the scenes cost here"): inputs/in.silo's
# circle at W = 6 d, L = 6.3 d, seed 1, in silos 34 d and 68 d wide, each filled and discharged
# for 2 time units on one rank (balance 0), then resumed from that restart to t = T once on one
# rank and once on two (balance 1); their logs summed by beyond_cost.py into
# docs/results/beyond-cost.csv, and the studies' core-hours predicted from it into
# docs/results/beyond-predict.csv, and the step time of the large scenes on 1-64 ranks predicted
# from the benchmark (docs/results/performance.json) into docs/results/beyond-ranks.csv. Records
# the load average before and after each run.
#   tests/benchmarks/silo/beyond_cost.sh [BUILD_DIR]     (about 3 minutes on two idle cores)
# Timings are only worth committing from an optimised build on an otherwise idle machine: the
# script refuses a build directory configured as Debug or with sanitizers.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../../.." && pwd)
build=${1:-$top/build}
lmp=$build/lammps-plugin/lmp_silo
cache=$build/CMakeCache.txt
[[ -x $lmp && -f $cache ]] || { echo "beyond_cost: no lmp_silo in $build (build it first)" >&2; exit 2; }
type=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$cache")
if [[ $type != Release && $type != RelWithDebInfo ]] || grep -q 'fsanitize' "$cache"; then
  echo "beyond_cost: $build is a '$type' build$(grep -q fsanitize "$cache" && echo ' with sanitizers'):" \
    "its timings are not the scene's cost; give an optimised build (Release or RelWithDebInfo)" >&2
  exit 2
fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_plm_rsh_agent=/bin/false
while IFS='=' read -r key value; do # the sweep's shared-memory settings (a value set wins)
  [[ $key =~ ^[A-Za-z_][A-Za-z0-9_]*$ ]] && export "$key=${!key:-$value}"
done < "$top/inputs/openmpi-shm.env"
work=$(mktemp -d /tmp/silocost.XXXXXX)
trap 'rm -rf "$work"' EXIT
echo "beyond_cost: $lmp ($type), work in $work; machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; $(uptime)" >&2

# run DIR [launcher...] -- [in.silo variables...]: one in.silo invocation in DIR (-var out s: it
# logs to DIR/s.log, appending when resumed); DIR/s.log.load gets the 1-minute load average at
# the start of DIR's first invocation and at the end of its last
run() {
  local dir=$1
  shift
  local launch=()
  while [[ $1 != -- ]]; do launch+=("$1"); shift; done
  shift
  [[ -f $dir/s.log.load ]] || cut -d' ' -f1 /proc/loadavg > "$dir/s.log.load"
  (cd "$dir" && "${launch[@]}" "$lmp" -in "$top/inputs/in.silo" -var shape circle -var W 6 \
    -var L 6.3 -var seed 1 -var out s -screen none -log none "$@")
  { head -n 1 "$dir/s.log.load"; cut -d' ' -f1 /proc/loadavg; } > "$dir/load" && mv "$dir/load" "$dir/s.log.load"
}

# the fill and 2 time units of discharge; from there to t = T on one rank and, in a copy of the
# run, on two (a few chunks: the cost per step hardly changes while the pile is high)
args=()
for spec in 34:6 68:4; do
  IFS=: read -r w t <<< "$spec"
  mkdir -p "$work/w$w"
  run "$work/w$w" -- -var box_w "$w" -var balance 0 -var tstop 2
  step=$(ls "$work/w$w" | sed -n 's/^s\.restart\.\([0-9]*\)$/\1/p' | sort -n | tail -n 1) # t = 2
  cp "$work/w$w/s.log" "$work/w$w-fill.log" # a resumed log's fill is not its own
  cp "$work/w$w/s.log.load" "$work/w$w-fill.log.load"
  cp -r "$work/w$w" "$work/w$w-np2"
  rm "$work/w$w-np2/s.log.load"
  run "$work/w$w" -- -var box_w "$w" -var balance 0 -var resume "$work/w$w/s.restart.$step" \
    -var tstop "$t"
  run "$work/w$w-np2" mpirun -np 2 -- -var box_w "$w" -var balance 1 \
    -var resume "$work/w$w-np2/s.restart.$step" -var tstop "$t"
  args+=("w$w-fill=$work/w$w-fill.log:fill" "w$w-np1=$work/w$w/s.log:discharge"
         "w$w-np2=$work/w$w-np2/s.log:discharge")
done
python3 "$here/beyond_cost.py" "${args[@]}" > "$top/docs/results/beyond-cost.csv"
python3 "$here/beyond_cost.py" predict "$top/docs/results/beyond-cost.csv" "$lmp" "$work/predict" \
  > "$top/docs/results/beyond-predict.csv"
python3 "$here/beyond_cost.py" ranks "$top/docs/results/performance.json" \
  "$top/docs/results/beyond-cost.csv" "$lmp" "$work/ranks" > "$top/docs/results/beyond-ranks.csv"
echo "beyond_cost: wrote docs/results/beyond-cost.csv, beyond-predict.csv and beyond-ranks.csv;" \
  "$(uptime)" >&2
