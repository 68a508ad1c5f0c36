#!/usr/bin/env bash
# Fetch the Debian source of the installed LAMMPS into a cache outside the clone, and optionally
# build from it a LAMMPS with the PLUGIN and GRANULAR packages (Debian's lmp has no PLUGIN).
#   cmake/lammps-source.sh src      print the source tree's path (fetching it if missing)
#   cmake/lammps-source.sh plugin   print the path of an lmp with PLUGIN (building it if missing)
# The cache is $SILOCSD_CACHE, default ~/.cache/silocsd. Reused when present.
set -euo pipefail
what=${1:?usage: lammps-source.sh src|plugin}
cache=${SILOCSD_CACHE:-$HOME/.cache/silocsd}
mkdir -p "$cache"
log() { echo "lammps-source: $*" >&2; }

srcdir() {
  local d
  d=$(find "$cache" -maxdepth 1 -type d -name 'lammps-*' | sort | tail -n 1)
  if [[ -n $d && -f $d/src/lammps.h ]]; then echo "$d"; return; fi
  # deb-src entry derived from the machine's own apt sources (no host name typed here)
  local deb=/etc/apt/sources.list.d/debian.sources
  local srcfile=/etc/apt/sources.list.d/silocsd-src.sources
  if [[ ! -f $srcfile ]]; then
    [[ -f $deb ]] || { log "no $deb to derive a deb-src entry from"; exit 1; }
    sed 's/^Types: deb$/Types: deb-src/' "$deb" > "$srcfile"
    apt-get update -qq >&2
  fi
  command -v dpkg-source >/dev/null || apt-get install -y -qq dpkg-dev >&2
  log "fetching the lammps source package into $cache"
  (cd "$cache" && apt-get source -qq lammps >&2)
  d=$(find "$cache" -maxdepth 1 -type d -name 'lammps-*' | sort | tail -n 1)
  [[ -f $d/src/lammps.h ]] || { log "apt-get source lammps gave no source tree"; exit 1; }
  echo "$d"
}

pluginlmp() {
  local src build
  src=$(srcdir)
  build=$cache/lmp-plugin
  # (the help text is captured first: grep -q closing the pipe early would fail under pipefail)
  if [[ -x $build/lmp ]] && [[ $("$build/lmp" -h 2>/dev/null) == *PLUGIN* ]]; then
    echo "$build/lmp"
    return
  fi
  log "building LAMMPS with PLUGIN and GRANULAR in $build (about five minutes on two cores)"
  # Same configuration as Debian's liblammps where it changes the ABI: MPI, smallbig, no exceptions,
  # so one siloplugin.so compiled against these headers loads into both.
  cmake -S "$src/cmake" -B "$build" -DCMAKE_BUILD_TYPE=Release -DBUILD_MPI=ON \
    -DBUILD_SHARED_LIBS=ON -DLAMMPS_EXCEPTIONS=OFF -DLAMMPS_SIZES=smallbig -DPKG_GRANULAR=ON \
    -DPKG_PLUGIN=ON -DBUILD_OMP=OFF -DWITH_JPEG=OFF -DWITH_PNG=OFF -DWITH_FFMPEG=OFF \
    -DWITH_GZIP=ON >"$cache/lmp-plugin-configure.log" 2>&1 ||
    { tail -n 30 "$cache/lmp-plugin-configure.log" >&2; exit 1; }
  cmake --build "$build" -j "$(nproc)" >"$cache/lmp-plugin-build.log" 2>&1 ||
    { tail -n 30 "$cache/lmp-plugin-build.log" >&2; exit 1; }
  echo "$build/lmp"
}

case $what in
  src) srcdir ;;
  plugin) pluginlmp ;;
  *) log "unknown action '$what' (use src or plugin)"; exit 2 ;;
esac
