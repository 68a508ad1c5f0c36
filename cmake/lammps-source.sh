#!/usr/bin/env bash
# Fetch LAMMPS sources into a cache outside the clone and build LAMMPS with the PLUGIN and
# GRANULAR packages from them (Debian's lmp has no PLUGIN). Two versions:
#   the installed one (bookworm's 29 Sep 2021, source lammps-20220106), whose headers and
#   liblammps the default build uses:
#     cmake/lammps-source.sh src           print the source tree's path (fetching it if missing)
#     cmake/lammps-source.sh plugin        print the path of an lmp with PLUGIN (building it)
#   the current one (trixie's 4 Feb 2025), the kind of LAMMPS a cluster provides:
#     cmake/lammps-source.sh current-src   print its source tree's path (fetching it if missing)
#     cmake/lammps-source.sh current       print the path of its lmp (building it if missing);
#                                          liblammps.so is beside it
# The cache is $SILOCSD_CACHE, default ~/.cache/silocsd. Reused when present.
set -euo pipefail
what=${1:?usage: lammps-source.sh src|plugin|current-src|current}
cache=${SILOCSD_CACHE:-$HOME/.cache/silocsd}
mkdir -p "$cache"
log() { echo "lammps-source: $*" >&2; }

srcdir() {
  local d
  d=$(find "$cache" -maxdepth 1 -type d -name 'lammps-2022*' | sort | tail -n 1)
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
  d=$(find "$cache" -maxdepth 1 -type d -name 'lammps-2022*' | sort | tail -n 1)
  [[ -f $d/src/lammps.h ]] || { log "apt-get source lammps gave no source tree"; exit 1; }
  echo "$d"
}

# The current release's tree, in $cache/current: trixie's source package, fetched through apt
# folders of its own (sources, lists) so that the machine's apt stays bookworm.
currentsrc() {
  local top=$cache/current d
  mkdir -p "$top"
  d=$(find "$top" -maxdepth 1 -type d -name 'lammps-*' | sort | tail -n 1)
  if [[ -n $d && -f $d/src/lammps.h ]]; then echo "$d"; return; fi
  local deb=/etc/apt/sources.list.d/debian.sources apt=$top/apt
  [[ -f $deb ]] || { log "no $deb to derive a deb-src entry from"; exit 1; }
  mkdir -p "$apt/sources" "$apt/lists/partial"
  # the first stanza (the main archive) only, with bookworm's suites replaced by trixie; no dpkg
  # status, else apt looks for the source of the installed bookworm version
  awk 'BEGIN { RS = ""; ORS = "\n\n" } NR == 1' "$deb" |
    sed -e 's/^Types: deb$/Types: deb-src/' -e 's/^Suites: .*/Suites: trixie/' \
      >"$apt/sources/trixie-src.sources"
  local opts=(-o Dir::Etc::SourceList=/dev/null -o Dir::Etc::SourceParts="$apt/sources"
    -o Dir::State::Lists="$apt/lists" -o Dir::State::status=/dev/null -o APT::Sandbox::User=root)
  log "fetching trixie's lammps source package into $top"
  apt-get "${opts[@]}" update -qq >&2
  # (exits non-zero when the .dsc is missing from the archive: the tarballs are checked below)
  (cd "$top" && apt-get "${opts[@]}" source --download-only -qq lammps >&2) || true
  local orig debtar
  orig=$(find "$top" -maxdepth 1 -name 'lammps_*.orig.tar.*' | sort | tail -n 1)
  debtar=$(find "$top" -maxdepth 1 -name 'lammps_*.debian.tar.*' | sort | tail -n 1)
  [[ -n $orig ]] || { log "apt-get source gave no orig tarball in $top"; exit 1; }
  # unpacked by hand: the .dsc (and so dpkg-source -x) may be missing; Debian's patches are not
  # applied (they concern packaging, not the library's API)
  d=$top/$(basename "$orig" | sed -E 's/^lammps_(.*)\.orig\.tar\..*$/lammps-\1/')
  mkdir -p "$d"
  tar -xf "$orig" -C "$d" --strip-components=1
  [[ -n $debtar ]] && tar -xf "$debtar" -C "$d"
  [[ -f $d/src/lammps.h ]] || { log "the orig tarball gave no LAMMPS tree in $d"; exit 1; }
  echo "$d"
}

# buildlmp SRC BUILD_DIR [cmake options...]: print BUILD_DIR/lmp, building it first if it is missing
# or lacks PLUGIN. Logs in $cache/<build dir name>-{configure,build}.log.
buildlmp() {
  local src=$1 build=$2 name
  shift 2
  name=$(basename "$build")
  # (the help text is captured first: grep -q closing the pipe early would fail under pipefail)
  if [[ -x $build/lmp ]] && [[ $("$build/lmp" -h 2>/dev/null) == *PLUGIN* ]]; then
    echo "$build/lmp"
    return
  fi
  log "building LAMMPS ($src) with PLUGIN and GRANULAR in $build (5-10 minutes on two idle cores)"
  cmake -S "$src/cmake" -B "$build" -DCMAKE_BUILD_TYPE=Release -DBUILD_MPI=ON \
    -DBUILD_SHARED_LIBS=ON -DLAMMPS_SIZES=smallbig -DPKG_GRANULAR=ON -DPKG_PLUGIN=ON \
    -DBUILD_OMP=OFF -DWITH_JPEG=OFF -DWITH_PNG=OFF -DWITH_FFMPEG=OFF -DWITH_GZIP=ON "$@" \
    >"$cache/$name-configure.log" 2>&1 || { tail -n 30 "$cache/$name-configure.log" >&2; exit 1; }
  cmake --build "$build" -j "$(nproc)" >"$cache/$name-build.log" 2>&1 ||
    { tail -n 30 "$cache/$name-build.log" >&2; exit 1; }
  echo "$build/lmp"
}

case $what in
  src) srcdir ;;
  # Same configuration as Debian's liblammps where it changes the ABI (MPI, smallbig, no
  # exceptions), so one siloplugin.so compiled against these headers loads into both.
  plugin) buildlmp "$(srcdir)" "$cache/lmp-plugin" -DLAMMPS_EXCEPTIONS=OFF ;;
  current-src) currentsrc ;;
  # Exceptions are always on since LAMMPS 2 Aug 2023 (the option is gone): error->all() throws.
  current) buildlmp "$(currentsrc)" "$cache/lmp-current" ;;
  *) log "unknown action '$what' (use src, plugin, current-src or current)"; exit 2 ;;
esac
