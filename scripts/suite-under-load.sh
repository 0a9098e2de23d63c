#!/usr/bin/env bash
# The whole test suite N times in a row (default 5) with a CPU-heavy build beside it: a clean
# rebuild of the tree without ccache, looping on both cores (issue 12, item 8; docs/engine.md).
#   scripts/suite-under-load.sh BUILD_DIR LOG_DIR [RUNS]
# Set SOFTCPM_TEST_POSTGRES_URL and PGPASSFILE as .ci/run does for the PostgreSQL tests.
set -u
cd "$(dirname "$0")/.."
build=$1; logs=$2; runs=${3:-5}
mkdir -p "$logs"
load_dir=$(mktemp -d)
(
  cmake -S . -B "$load_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null 2>&1
  while true; do
    ninja -C "$load_dir" -t clean >/dev/null 2>&1
    CCACHE_DISABLE=1 ninja -C "$load_dir" -j2 >/dev/null 2>&1
  done
) &
loader=$!
trap 'kill $loader 2>/dev/null; pkill -f "ninja -C $load_dir"; rm -rf "$load_dir"' EXIT
sleep 60  # the load is running
failed=0
for i in $(seq 1 "$runs"); do
  start=$(date +%s)
  uptime >"$logs/run$i.load"
  QT_QPA_PLATFORM=offscreen ctest --test-dir "$build" -j2 --output-on-failure --timeout 900 \
    >"$logs/run$i.log" 2>&1 || failed=$((failed + 1))
  uptime >>"$logs/run$i.load"
  echo "run $i: $(($(date +%s) - start)) s, $(grep -E 'tests passed|tests failed' "$logs/run$i.log")" \
    | tee -a "$logs/summary.txt"
done
echo "$((runs - failed)) of $runs runs passed" | tee -a "$logs/summary.txt"
[ "$failed" -eq 0 ]
