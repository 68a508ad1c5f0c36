#!/usr/bin/env bash
# The whole test suite from a fresh Debian bookworm machine: installs what is missing, fetches the
# LAMMPS source packages (bookworm's, for the headers of the installed LAMMPS 29 Sep 2021, and
# trixie's 4 Feb 2025) and builds from each a LAMMPS with PLUGIN (all cached in ~/.cache/silocsd;
# the 2025 build takes about 7 minutes on two idle cores, once), configures, builds, runs ctest
# against 29 Sep 2021; then the plugin, lmp_silo and the LAMMPS-level tests (ctest label lammps)
# against 4 Feb 2025 in BUILD-lammps2025, with `plugin load` into its own lmp; then the 29 Sep 2021
# tests again in an AddressSanitizer/UndefinedBehaviorSanitizer build.
#   scripts/test.sh [--no-sanitize]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${SILOCSD_BUILD:-$top/build}
jobs=$(nproc)
bash "$top/scripts/deps.sh"
plugin_lmp=$(bash "$top/cmake/lammps-source.sh" plugin)
current_lmp=$(bash "$top/cmake/lammps-source.sh" current)
current_src=$(bash "$top/cmake/lammps-source.sh" current-src)

bash "$top/scripts/build.sh" "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSILO_PLUGIN_LMP="$plugin_lmp"
ctest --test-dir "$build" --output-on-failure -j "$jobs"
bash "$top/scripts/fuzz.sh" "$build-fuzz" # every reader under libFuzzer, FUZZ_SECONDS (60) each

# LAMMPS 4 Feb 2025: its headers and liblammps (beside its lmp), as for a cluster's LAMMPS
cmake -S "$top" -B "$build-lammps2025" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLAMMPS_SOURCE_DIR="$current_src/src" -DLAMMPS_LIBRARY="$(dirname "$current_lmp")/liblammps.so" \
  -DSILO_PLUGIN_LMP="$current_lmp" -DSILO_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build-lammps2025" -j "$jobs" --target silo_lammps_tests
ctest --test-dir "$build-lammps2025" --output-on-failure -j "$jobs" -L lammps

if [[ ${1:-} != --no-sanitize ]]; then
  # MPI and LAMMPS (not instrumented) keep memory to the end on purpose: leaks are not errors here
  export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  # -O1, as ASan's documentation advises: at -O0 the scenes' 2d pair kernel made the in.silo
  # tests 6-9x slower than the release build's (test_scene_shapes reached its 900 s timeout)
  bash "$top/scripts/build.sh" "$build-sanitize" -DCMAKE_BUILD_TYPE=Debug \
    -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" -DSILO_SANITIZE=ON -DSILO_BUILD_BENCHMARKS=OFF \
    -DSILO_PLUGIN_LMP=
  # the Slurm cluster test checks daemons and scripts, no C++ of ours: once, in the first pass
  ctest --test-dir "$build-sanitize" --output-on-failure -j "$jobs" -LE slurm
fi
