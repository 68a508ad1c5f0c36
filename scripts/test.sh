#!/usr/bin/env bash
# The whole test suite from a fresh Debian bookworm machine: installs what is missing, fetches the
# LAMMPS source package (headers) and builds a LAMMPS with PLUGIN for the plugin-load test (both
# cached in ~/.cache/silocsd), configures, builds, runs ctest; then the same tests again in an
# AddressSanitizer/UndefinedBehaviorSanitizer build.
#   scripts/test.sh [--no-sanitize]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${SILOCSD_BUILD:-$top/build}
jobs=$(nproc)
bash "$top/scripts/deps.sh"
plugin_lmp=$(bash "$top/cmake/lammps-source.sh" plugin)

bash "$top/scripts/build.sh" "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSILO_PLUGIN_LMP="$plugin_lmp"
ctest --test-dir "$build" --output-on-failure -j "$jobs"
bash "$top/scripts/fuzz.sh" "$build-fuzz" # every reader under libFuzzer, FUZZ_SECONDS (60) each

if [[ ${1:-} != --no-sanitize ]]; then
  # MPI and LAMMPS (not instrumented) keep memory to the end on purpose: leaks are not errors here
  export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  bash "$top/scripts/build.sh" "$build-sanitize" -DCMAKE_BUILD_TYPE=Debug -DSILO_SANITIZE=ON \
    -DSILO_BUILD_BENCHMARKS=OFF -DSILO_PLUGIN_LMP=
  ctest --test-dir "$build-sanitize" --output-on-failure -j "$jobs"
fi
