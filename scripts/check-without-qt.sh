#!/bin/sh
# Builds the tree with SOFTCPM_WITH_QT=OFF (core, sim, devices and their tests, no Qt or Qwt)
# in a temporary folder and runs its tests: what a controller-only build or a port gets.
#   scripts/check-without-qt.sh [JOBS]
set -eu
cd "$(dirname "$0")/.."
jobs=${1:-2}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cmake -S . -B "$dir" -G Ninja -DSOFTCPM_WITH_QT=OFF -DSOFTCPM_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$dir" -j "$jobs"
ctest --test-dir "$dir" -j "$jobs" --output-on-failure
