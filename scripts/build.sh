#!/usr/bin/env bash
# Install what is missing, configure and build SiloCSD (lmp_silo, siloplugin.so, csd, tests).
#   scripts/build.sh [BUILD_DIR] [extra cmake arguments...]     default BUILD_DIR: ./build
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$top/build}
shift || true
bash "$top/scripts/deps.sh"
cmake -S "$top" -B "$build" "$@" >/dev/null
cmake --build "$build" -j "$(nproc)"
