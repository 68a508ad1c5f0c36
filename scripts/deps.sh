#!/usr/bin/env bash
# Install the Debian packages SiloCSD builds, tests and runs with (only those missing).
#   scripts/deps.sh            build + test dependencies
#   scripts/deps.sh bench      also what the comparison benchmarks use (python3-numpy)
set -euo pipefail
pkgs=(build-essential cmake pkg-config git ca-certificates dpkg-dev
  lammps liblammps-dev libopenmpi-dev openmpi-bin
  libeigen3-dev libgsl-dev libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev libfmt-dev
  nlohmann-json3-dev zlib1g-dev gnuplot-nox python3
  clang libclang-rt-14-dev               # the readers' fuzz targets (scripts/fuzz.sh)
  slurmctld slurmd slurm-client munge)   # the one-node cluster of inputs/tests/test_slurm.py
[[ ${1:-} == bench ]] && pkgs+=(python3-numpy linux-perf valgrind)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "deps: installing ${missing[*]}" >&2
  sudo=""
  [[ $(id -u) -ne 0 ]] && sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
