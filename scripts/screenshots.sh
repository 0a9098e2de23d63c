#!/usr/bin/env bash
# Writes screenshots of the main screens into docs/screenshots/ (or DIR): a demo database, a
# simulated session in virtual time, every page as the engineer sees it, a safe stop, the login;
# at 1680x1050 into DIR and again at 1366x768 into DIR/1366x768, so both sizes can be checked
# for clipped plots and labels.
#   scripts/screenshots.sh [DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-docs/screenshots}
[ -x build/default/app/softcpm ] || { cmake --preset default >/dev/null && cmake --build --preset default --target softcpm; }
mkdir -p "$dir"
QT_QPA_PLATFORM=${QT_QPA_PLATFORM:-offscreen} build/default/app/softcpm --screenshots "$dir"
mkdir -p "$dir/1366x768"
SOFTCPM_SCREENSHOT_SIZE=1366x768 QT_QPA_PLATFORM=${QT_QPA_PLATFORM:-offscreen} \
  build/default/app/softcpm --screenshots "$dir/1366x768"
