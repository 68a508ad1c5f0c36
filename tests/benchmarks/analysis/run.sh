#!/bin/sh
# Parsing benchmark of the csd readers beside numpy.loadtxt on the same generated files.
# Usage: tests/benchmarks/analysis/run.sh [BUILD_DIR]   (default ../build-analysis)
# Env: CSD_BENCH_MB (file size, default 1024), CSD_BENCH_DIR (default /tmp).
# The files (2 x CSD_BENCH_MB) are generated on the first run and kept for reuse; delete
# $CSD_BENCH_DIR/csd_bench_*.txt afterwards.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../../../build-analysis}
export CSD_BENCH_MB=${CSD_BENCH_MB:-1024}
export CSD_BENCH_DIR=${CSD_BENCH_DIR:-/tmp}
bench="$build/tests/benchmarks/analysis/csd_bench_parse"
[ -x "$bench" ] || { echo "build first: cmake --build $build --target csd_bench_parse" >&2; exit 1; }
lscpu | grep -m1 'Model name' || true
# One core, so that the number is per core on shared machines too.
taskset -c 0 "$bench" --benchmark_counters_tabular=true
dir=$CSD_BENCH_DIR
taskset -c 0 /usr/bin/python3 "$here/loadtxt_compare.py" "$dir/csd_bench_avetime.txt" "$dir/csd_bench_dump.txt"
