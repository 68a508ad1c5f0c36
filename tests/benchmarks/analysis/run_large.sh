#!/bin/sh
# End-to-end benchmark of `csd run` on long fix ave/time series (docs/analysis.md, "Large
# files"): throughput (MB = 10^6 bytes per second of wall and of CPU time) and max RSS, from
# /usr/bin/time -v (KiB, printed in MiB), pinned to one core with taskset -c 0. Prints a Markdown table.
# Usage: tests/benchmarks/analysis/run_large.sh [BUILD_DIR] [REAL_SERIES]
#   BUILD_DIR   default ../build-analysis; needs csd and csd_gen_series built
#   REAL_SERIES the series the long ones are modelled on (csd_gen_series: same title, columns
#               and time span, interpolated + noise); default
#               /work/runs-rep/circle_W6_L7.9_s15/scene.series.txt (only read)
# Env: CSD_BENCH_DIR (default /tmp; the files, 20 MB, 200 MB and 2 GB, are kept for reuse:
#      delete $CSD_BENCH_DIR/csd_large_*.txt afterwards), CSD_BENCH_ROWS (default
#      "200000 2000000 20000000"), CSD_BIN (the csd to time; default BUILD_DIR/analysis/csd).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../../../build-analysis}
real=${2:-/work/runs-rep/circle_W6_L7.9_s15/scene.series.txt}
dir=${CSD_BENCH_DIR:-/tmp}
rows_list=${CSD_BENCH_ROWS:-"200000 2000000 20000000"}
csd=${CSD_BIN:-$build/analysis/csd}
gen="$build/tests/benchmarks/analysis/csd_gen_series"
for x in "$csd" "$gen"; do
  [ -x "$x" ] || { echo "build first: cmake --build $build --target csd_cli csd_gen_series" >&2; exit 1; }
done
lscpu | grep -m1 'Model name' || true
echo "load before: $(uptime)"
echo "command: taskset -c 0 /usr/bin/time -v $csd run FILE --json -q -o FILE.json"
echo
echo "| rows | file (MB) | wall (s) | CPU (s) | MB/s (wall) | MB/s (CPU) | max RSS (MiB) | Q | dF/dt |"
echo "|------|-----------|----------|---------|-------------|------------|--------------|---|-------|"
for rows in $rows_list; do
  f="$dir/csd_large_$rows.txt"
  [ -s "$f" ] || taskset -c 0 "$gen" "$real" "$f" "$rows"
  bytes=$(stat -L -c %s "$f")
  log="$dir/csd_large_$rows.time"
  json="$dir/csd_large_$rows.txt.json"
  taskset -c 0 /usr/bin/time -v "$csd" run "$f" --json -q -o "$json" 2>"$log"
  awk -v rows="$rows" -v bytes="$bytes" -v json="$json" '
    /Elapsed \(wall clock\)/ { n = split($NF, p, ":"); wall = 0; for (i = 1; i <= n; ++i) wall = wall * 60 + p[i] }
    /User time \(seconds\)/ { user = $NF }
    /System time \(seconds\)/ { sys = $NF }
    /Maximum resident set size/ { rss = $NF }
    END {
      while ((getline line < json) > 0) {
        if (line ~ /"Q":/) { sub(/.*: /, "", line); sub(/,$/, "", line); q = line }
        if (line ~ /"dFdt":/) { sub(/.*: /, "", line); sub(/,$/, "", line); f = line }
      }
      cpu = user + sys; mb = bytes / 1e6
      printf "| %d | %.0f | %.2f | %.2f | %.0f | %.0f | %.0f | %.5f | %.5f |\n", rows, mb, wall, cpu, mb / wall, mb / cpu, rss / 1024, q, f
    }' "$log"
done
echo
echo "load after: $(uptime)"
