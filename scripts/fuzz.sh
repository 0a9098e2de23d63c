#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz (clang, AddressSanitizer, UBSan) in build/fuzz
# and runs each for SECONDS (default 60), one after the other, each in one process (one core). New crash inputs
# land in build/fuzz/findings/NAME/; inputs that add coverage in build/fuzz/corpus/NAME/ (the
# tree's seeds in tests/fuzz/corpus/NAME/ are read, never written). See docs/fuzzing.md.
#
#   scripts/fuzz.sh [SECONDS] [HARNESS...]     e.g. scripts/fuzz.sh 300 modbus_server
set -euo pipefail
seconds="${1:-60}"
shift || true
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build/fuzz"
harnesses=("$@")
if [ ${#harnesses[@]} -eq 0 ]; then
  harnesses=(scenario_json plant_json samples_csv device_config modbus_server)
fi
# Longest input worth trying per harness: files of a few KiB; Modbus TCP frames are <= 260
# bytes, a stream of a few of them fits in 1 KiB.
declare -A max_len=([scenario_json]=4096 [plant_json]=2048 [samples_csv]=8192
                    [device_config]=4096 [modbus_server]=1024)

CXX="${CXX:-clang++}" cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSOFTCPM_FUZZ=ON -DSOFTCPM_BUILD_BENCHMARKS=OFF >/dev/null
targets=()
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
cmake --build "$build" -j"${JOBS:-2}" --target "${targets[@]}"

export QT_QPA_PLATFORM=offscreen
# Leaks count; UBSan stops at its first report with a stack.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
status=0
for h in "${harnesses[@]}"; do
  corpus="$build/corpus/$h"
  findings="$build/findings/$h"
  mkdir -p "$corpus" "$findings"
  echo "== fuzz_$h for ${seconds} s (max_len ${max_len[$h]})"
  if ! "$build/tests/fuzz/fuzz_$h" -max_total_time="$seconds" -max_len="${max_len[$h]}" \
      -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$findings/" "$corpus" "$root/tests/fuzz/corpus/$h" \
      "$root/tests/fuzz/regressions/$h"; then
    echo "fuzz_$h: found a problem; the input is in $findings/" >&2
    status=1
  fi
done
exit $status
