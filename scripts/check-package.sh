#!/usr/bin/env bash
# Builds the Debian package from an existing build tree (no rebuild: cpack installs what is
# built) and runs Debian's own checkers on it; exits non-zero on any error or warning:
#   lintian                  errors and warnings (info tags are printed, not fatal)
#   desktop-file-validate    the menu entry
#   appstreamcli validate    the AppStream metainfo (without network)
#   every image the shipped documents show is shipped too
#
#   scripts/check-package.sh [BUILD_DIR]     (default: build/default, built with its tests)
# .ci/run calls it after the tests.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/default}
[ -f "$build/CPackConfig.cmake" ] || { echo "check-package: $build is not a configured build" >&2; exit 2; }
for tool in cpack lintian desktop-file-validate appstreamcli dpkg-deb; do
  command -v "$tool" >/dev/null || { echo "check-package: $tool is missing (scripts/setup-deps.sh)" >&2; exit 2; }
done

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "[package] cpack -G DEB in $build"
(cd "$build" && cpack -G DEB -B "$work" >"$work/cpack.log" 2>&1) || { cat "$work/cpack.log" >&2; exit 1; }
deb=$(ls "$work"/softcpm_*.deb)
echo "[package] $(basename "$deb"): $(du -h "$deb" | cut -f1)"

status=0
echo "[package] lintian"
lintian --info --display-level '>=pedantic' --fail-on error,warning "$deb" || status=1

dpkg-deb -x "$deb" "$work/root"
echo "[package] desktop-file-validate"
desktop-file-validate "$work/root/usr/share/applications/softcpm.desktop" || status=1
echo "[package] appstreamcli validate"
appstreamcli validate --no-net "$work/root/usr/share/metainfo/org.softcpm.softcpm.metainfo.xml" || status=1

echo "[package] images of the shipped documents"
doc="$work/root/usr/share/doc/softcpm"
missing=0
while IFS= read -r md; do
  while IFS= read -r ref; do
    file=${ref#*](}
    file=${file%)}
    [ -f "$(dirname "$md")/$file" ] || { echo "missing from the package: $file (shown by ${md#"$doc"/})" >&2; missing=1; }
  done < <(grep -ohE '!\[[^]]*\]\([^)]+\.png\)' "$md" | sort -u)
done < <(find "$doc" -name '*.md')
[ "$missing" -eq 0 ] || status=1

for page in softcpm softcpm-cli softcpm-hil; do
  [ -f "$work/root/usr/share/man/man1/$page.1.gz" ] || { echo "no man page for $page" >&2; status=1; }
done
if [ "$status" -eq 0 ]; then echo "[package] no errors"; fi
exit "$status"
