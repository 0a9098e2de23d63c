#!/bin/sh
# Writes the PDF report of a short, a long and an aborted session (the data of
# tests/test_report.cpp; the short one also in German) and every page of each as PNG into docs/report/, to look at.
#   scripts/report-samples.sh [build dir, default build/default]
# Needs pdftoppm (poppler-utils, installed by scripts/setup-deps.sh).
set -eu
cd "$(dirname "$0")/.."
BUILD=${1:-build/default}
OUT=docs/report
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
SOFTCPM_REPORT_SAMPLES_DIR="$WORK" QT_QPA_PLATFORM=offscreen "$BUILD/tests/test_report" >/dev/null
mkdir -p "$OUT"
rm -f "$OUT"/*.png
for name in short-session long-session aborted-session german-session; do
  pdftoppm -r 60 -png "$WORK/$name.pdf" "$OUT/$name"
done
ls "$OUT"
