#!/usr/bin/env bash
# Fuzzes every reader of the analysis library (fix ave/time series, dump, log, csd run CSV/JSON, avalanches)
# with clang's libFuzzer under ASan/UBSan for a bounded time, starting from the committed corpus
# (tests/fuzz/corpus/<target>/, which also holds every crash found so far, as a regression).
#   scripts/fuzz.sh [BUILD_DIR]      default BUILD_DIR: ./build-fuzz
#   FUZZ_SECONDS=60 (per target)  FUZZ_TARGETS="avetime dump log runs avalanches"
# A crash leaves its input in BUILD_DIR/crashes/<target>/ and fails the script: fix the bug, then
# commit the input into the corpus. New inputs the fuzzer finds stay in BUILD_DIR (not committed).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$top/build-fuzz}
seconds=${FUZZ_SECONDS:-60}
targets=${FUZZ_TARGETS:-avetime dump log runs avalanches}
bash "$top/scripts/deps.sh"
cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DSILO_FUZZ=ON -DBUILD_TESTING=OFF -DSILO_BUILD_PLUGIN=OFF \
  -DSILO_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target $(printf 'fuzz_%s ' $targets)
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
for t in $targets; do
  work=$build/corpus/$t crashes=$build/crashes/$t
  mkdir -p "$work" "$crashes"
  # -max_len: the seeds are a few kB; longer inputs only slow the search down
  if "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -max_len=16384 -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$crashes/" \
    "$work" "$top/tests/fuzz/corpus/$t" >"$build/fuzz_$t.log" 2>&1; then
    echo "fuzz: $t: $(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$build/fuzz_$t.log" |
      grep -o '[0-9]*$') runs in ${seconds} s, no crash"
  else
    echo "fuzz: $t: CRASH, input in $crashes/; the report:" >&2
    grep -m1 -A25 -E '==ERROR|csd fuzz|runtime error|Timeout|out-of-memory' "$build/fuzz_$t.log" >&2 || true
    status=1
  fi
done
exit $status
