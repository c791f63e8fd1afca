#!/usr/bin/env bash
# CI step (called from .ci/run): the sweep example with OpenMP and MPI.
# Installs Open MPI (libopenmpi-dev openmpi-bin) and clang's OpenMP runtime
# (libomp-dev) with apt-get (as root; apt-get update first), reports how long
# the install took, then runs `make check-sweep` with gcc and with clang under
# WHEELSET_REQUIRE_TOOLS=1: 1 vs 2 threads, block sizes, mpirun -np 2 and -np 3,
# all byte-identical (tests/sweep/check.sh).  Measured on the 2-core machine:
# fresh install (nothing of Open MPI there) 40 s: apt-get update 4.5 s +
# install 35.6 s (38 packages); 5-8 s when the packages are already there;
# each check-sweep 14-19 s with the library build (mpirun start-up is most of it).
set -euo pipefail
cd "$(dirname "$0")/.."

pkgs=(libopenmpi-dev openmpi-bin)
command -v clang >/dev/null 2>&1 && pkgs+=(libomp-dev)
if [ "$(id -u)" -eq 0 ]; then
    start=$(date +%s.%N)
    log=$(mktemp)
    if ! { apt-get update -qq && DEBIAN_FRONTEND=noninteractive \
            apt-get install -y -qq --no-install-recommends "${pkgs[@]}"; } >"$log" 2>&1; then
        tail -20 "$log" >&2; rm -f "$log"
        echo "sweep.sh: apt-get install ${pkgs[*]} failed" >&2
        exit 1
    fi
    rm -f "$log"
    end=$(date +%s.%N)
    awk -v a="$start" -v b="$end" -v p="${pkgs[*]}" \
        'BEGIN { printf "== sweep: apt-get update + install %s: %.1f s\n", p, b - a }'
elif ! command -v mpicc >/dev/null 2>&1 || ! command -v mpirun >/dev/null 2>&1; then
    echo "sweep.sh: not root and Open MPI missing: sudo apt-get install -y ${pkgs[*]}" >&2
    exit 1
fi

for cc in gcc clang; do
    command -v "$cc" >/dev/null 2>&1 || { echo "== sweep: $cc not installed, skipped"; continue; }
    echo "== $cc: make check-sweep"
    s=$(date +%s)
    WHEELSET_REQUIRE_TOOLS=1 make --no-print-directory CC="$cc" BUILD="build/ci-sweep-$cc" check-sweep
    echo "== $cc: check-sweep took $(( $(date +%s) - s )) s"
done
