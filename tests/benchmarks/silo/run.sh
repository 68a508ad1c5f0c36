#!/usr/bin/env bash
# Silo benchmark (issues 7, 13): the paper's scene (circle, W = 6 d, L = 6.3 d, 1900 grains,
# kn = 2e8) run for a fixed number of discharge steps from one settled restart file, as the
# plugin scene with LAMMPS's pair, gravity, integrator and wall styles (A, lmp_silo), the plugin
# scene with the plugin's 2d ones (C, what inputs/in.silo runs) and a stock-LAMMPS scene (B, Debian's
# lmp), alternating A C B A C B; then scene C on 1 and 2 MPI ranks (with the shared-memory
# settings of inputs/openmpi-shm.env, and without) and two scenes as two partitions, a perf profile
# of C for the plugin fixes' share, and callgrind instruction counts of A, C and B. Records the
# load average (uptime) before and after. Writes docs/results/performance.json; then
# docs/performance.md from it (csd report performance).
#   tests/benchmarks/silo/run.sh [BUILD_DIR]        env: STEPS (default 40000), REPS (2), CG_STEPS
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../../.." && pwd)
build=${1:-$top/build}
steps=${STEPS:-40000}
reps=${REPS:-2}
cache=${SILOCSD_CACHE:-$HOME/.cache/silocsd}/bench
mkdir -p "$cache"
work=$(mktemp -d /tmp/silobench.XXXXXX)
lmp_silo=$build/lammps-plugin/lmp_silo
pair2d=gran/hertz/history/2d
nve2d=nve/sphere/2d
wall2d=wall/gran/2d
grav2d=gravity/2d
load_start=$(cut -d' ' -f1-3 /proc/loadavg)
echo "bench: uptime at the start: $(uptime)" >&2
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_plm_rsh_agent=/bin/false
# the shared-memory settings the sweep runs with (a value already set wins)
mca_unset=()    # env arguments that drop them again
while IFS='=' read -r key value; do
  [[ $key =~ ^[A-Za-z_][A-Za-z0-9_]*$ ]] || continue
  mca_unset+=(-u "$key")
  export "$key=${!key:-$value}"
done < "$top/inputs/openmpi-shm.env"

# the settled restart: inputs/in.silo at kn = 2e8, stopped after its first discharge chunk, with
# LAMMPS's pair style (Debian's lmp reads the restart file too, and knows no plugin style)
restart=$(ls "$cache"/scene.restart.* 2>/dev/null | grep -v vars | head -n 1 || true)
if [[ -z $restart ]]; then
  echo "bench: making the settled kn = 2e8 restart in $cache (pour and settle: about 20 minutes)" >&2
  (cd "$cache" && "$lmp_silo" -in "$top/inputs/in.silo" -var shape circle -var W 6 -var L 6.3 \
    -var seed 1 -var kn 2e8 -var pair stock -var tstop 0 -var out scene -screen none -nocite)
  restart=$(ls "$cache"/scene.restart.* | grep -v vars | head -n 1)
fi
dt=$(awk '/^variable rs_dt equal/ {print $4}' "$restart.vars")
nout=$(awk '/^variable rs_nout equal/ {print $4}' "$restart.vars")
echo "bench: $restart, dt = $dt, $steps steps per run, $reps A/C/B triples; machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores" >&2

run() {    # run NAME BINARY INPUT PAIR_STYLE NVE_STYLE WALL_STYLE GRAVITY_STYLE [launcher...]
  local name=$1 bin=$2 in=$3 pair=$4 nve=$5 wall=$6 grav=$7
  shift 7
  (cd "$here" && "$@" "$bin" -in "$in" -var restart "$restart" -var kn 2e8 -var dt "$dt" \
    -var steps "$steps" -var nout "$nout" -var pair "$pair" -var nve "$nve" -var wall "$wall" -var grav "$grav" -var out "$work/$name" \
    -log "$work/$name.log" -screen none -nocite)
}

logs=()
for r in $(seq 1 "$reps"); do
  run "A$r" "$lmp_silo" in.plugin gran/hertz/history nve/sphere wall/gran gravity
  run "C$r" "$lmp_silo" in.plugin $pair2d $nve2d $wall2d $grav2d
  run "B$r" lmp in.stock gran/hertz/history nve/sphere wall/gran gravity
  logs+=("$work/A$r.log" "$work/C$r.log" "$work/B$r.log")
  echo "bench: triple $r done" >&2
done
run np1 "$lmp_silo" in.plugin $pair2d $nve2d $wall2d $grav2d
run np2 "$lmp_silo" in.plugin $pair2d $nve2d $wall2d $grav2d mpirun --oversubscribe -np 2
# the same with Open MPI's defaults, for the settings' effect
run np2default "$lmp_silo" in.plugin $pair2d $nve2d $wall2d $grav2d env "${mca_unset[@]}" mpirun --oversubscribe -np 2
# two partitions: each its own copy of the scene (the same restart), its own log
(cd "$here" && mpirun --oversubscribe -np 2 "$lmp_silo" -partition 2x1 -in in.plugin \
  -var restart "$restart" -var kn 2e8 -var dt "$dt" -var steps "$steps" -var nout "$nout" \
  -var pair $pair2d -var nve $nve2d -var wall $wall2d -var grav $grav2d -var out "$work/part" -log "$work/part.log" -plog "$work/part.plog" \
  -pscreen none -screen none -nocite)

# the plugin fixes' share of the loop: perf samples (cpu-clock) in their code
perf record -q -e cpu-clock:u -F 499 -o "$work/perf.data" -- \
  bash -c "cd '$here' && '$lmp_silo' -in in.plugin -var restart '$restart' -var kn 2e8 \
    -var dt '$dt' -var steps '$steps' -var nout '$nout' -var pair $pair2d -var nve $nve2d -var wall $wall2d -var grav $grav2d \
    -var out '$work/perf' \
    -log '$work/perf.log' -screen none -nocite" 2>/dev/null
perf report -q -i "$work/perf.data" --stdio --sort symbol 2>/dev/null > "$work/perf.txt"
# share of the user-space samples (the loop dominates a long run; start-up is a few %)
share=$(awk '$2 == "[.]" {gsub("%", "", $1); all += $1; if ($3 ~ /Fix(Obstacle|Outflow|Stability|FreezeSilo)::/) s += $1}
  END {printf "%.4f", s / all}' "$work/perf.txt")
echo "bench: plugin fixes' share of the samples: $share; top symbols:" >&2
head -n 12 "$work/perf.txt" >&2

# instructions of the time-step loop (Verlet::run) under callgrind: the same for a loaded and an
# idle machine, so the ratios do not depend on what else runs here
cg_steps=${CG_STEPS:-2000}
for scene in A C B; do
  bin=$lmp_silo in=in.plugin pair=gran/hertz/history nve=nve/sphere wall=wall/gran grav=gravity
  [[ $scene == C ]] && pair=$pair2d nve=$nve2d wall=$wall2d grav=$grav2d
  [[ $scene == B ]] && bin=lmp in=in.stock
  (cd "$here" && valgrind -q --tool=callgrind --toggle-collect='LAMMPS_NS::Verlet::run(int)' \
    --callgrind-out-file="$work/cg.$scene" "$bin" -in "$in" -var restart "$restart" \
    -var kn 2e8 -var dt "$dt" -var steps "$cg_steps" -var nout "$nout" -var pair "$pair" \
    -var nve "$nve" -var wall "$wall" -var grav "$grav" -var out "$work/cg$scene" -log none -screen none -nocite)
  callgrind_annotate --auto=no "$work/cg.$scene" 2>/dev/null > "$work/cg.$scene.txt"
done
ir() { awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1; exit}' "$1"; }
ir_of() { awk -v re="$2" '$0 ~ re {gsub(",", "", $1); s += $1} END {print s + 0}' "$1"; }  # FILE REGEX
ir_plugin=$(ir "$work/cg.C.txt")
ir_stock=$(ir "$work/cg.B.txt")
ir_fixes=$(ir_of "$work/cg.C.txt" 'Fix(Obstacle|Outflow|Stability|FreezeSilo)::')
ir_pair_stock=$(ir_of "$work/cg.A.txt" 'PairGranHertzHistory::compute')
ir_pair_2d=$(ir_of "$work/cg.C.txt" 'PairGranHertzHistory2d::')
echo "bench: loop instructions ($cg_steps steps): plugin $ir_plugin, stock $ir_stock, plugin fixes $ir_fixes; pair: stock $ir_pair_stock, 2d $ir_pair_2d" >&2
head -n 30 "$work/cg.C.txt" | tail -n 14 >&2

# the one-way time of an MPI message between the two ranks: small, and a halo's size
pp=$build/tests/benchmarks/silo/pingpong
msg8=$(mpirun --oversubscribe -np 2 "$pp" 8 20000)
msg4k=$(mpirun --oversubscribe -np 2 "$pp" 4096 20000)
echo "bench: MPI message one way: $msg8 us (8 bytes), $msg4k us (4096 bytes)" >&2

load_end=$(cut -d' ' -f1-3 /proc/loadavg)
echo "bench: uptime at the end: $(uptime)" >&2
"$build/tests/benchmarks/silo/bench_summary" "$top/docs/results/performance.json" "$dt" "$share" \
  "${logs[@]}" --np1 "$work/np1.log" --np2 "$work/np2.log" \
  --np2-default "$work/np2default.log" \
  --partitions "$work/part.plog.0" "$work/part.plog.1" \
  --series "$work/C1.series.txt" "$work/B1.series.txt" "$work/A1.series.txt" \
  --instructions "$ir_plugin" "$ir_stock" "$ir_fixes" "$cg_steps" \
  --pair-instructions "$ir_pair_stock" "$ir_pair_2d" \
  --load "$load_start" "$load_end" "$(nproc)" --message "$msg8" "$msg4k" --profile "$work/perf.txt"
"$build/analysis/csd" report performance --docs "$top/docs"
echo "bench: logs and profiles in $work" >&2
