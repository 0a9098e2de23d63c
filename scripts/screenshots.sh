#!/usr/bin/env bash
# Writes screenshots of the main screens into docs/screenshots/ (or DIR): a demo database, a
# simulated session in virtual time, every page as the engineer sees it, a safe stop, the login.
#   scripts/screenshots.sh [DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-docs/screenshots}
[ -x build/default/app/softcpm ] || { cmake --preset default >/dev/null && cmake --build --preset default --target softcpm; }
mkdir -p "$dir"
QT_QPA_PLATFORM=${QT_QPA_PLATFORM:-offscreen} build/default/app/softcpm --screenshots "$dir"
