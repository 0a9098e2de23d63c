#!/usr/bin/env bash
# Builds the Debian package from an existing build tree (no rebuild: cpack installs what is
# built) and runs Debian's own checkers on it; exits 1 on any error or warning:
#   lintian                  errors and warnings (info and pedantic tags are printed, not fatal)
#   desktop-file-validate    the menu entry
#   appstreamcli validate    the AppStream metainfo (without network)
#   the man pages of the three programs are there
#   every relative link of the shipped documents (images included) resolves in the package
#   the packaged softcpm-cli runs from the unpacked tree (bundled Qwt through its RUNPATH)
#
#   scripts/check-package.sh [BUILD_DIR] [OUT_DIR]   (default: build/default; OUT_DIR keeps
#                                                    the .deb, default a temporary folder)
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
out=${2:-$work}
mkdir -p "$out"
echo "[package] cpack -G DEB in $build"
(cd "$build" && cpack -G DEB -B "$(realpath "$out")" >"$work/cpack.log" 2>&1) || { cat "$work/cpack.log" >&2; exit 1; }
deb=$(ls "$out"/softcpm_*.deb)
echo "[package] $deb: $(du -h "$deb" | cut -f1)"

failed=()
echo "[package] lintian"
lintian --display-level '>=pedantic' --fail-on error,warning "$deb" || failed+=(lintian)

root="$work/root"
dpkg-deb -x "$deb" "$root"
echo "[package] desktop-file-validate"
desktop-file-validate "$root/usr/share/applications/softcpm.desktop" || failed+=(desktop-file-validate)
echo "[package] appstreamcli validate"
appstreamcli validate --no-net "$root/usr/share/metainfo/org.softcpm.softcpm.metainfo.xml" \
  || failed+=(appstreamcli)

echo "[package] man pages"
for page in softcpm softcpm-cli softcpm-hil; do
  [ -s "$root/usr/share/man/man1/$page.1.gz" ] || { echo "no man page for $page" >&2; failed+=("man page $page"); }
done

echo "[package] links and images of the shipped documents"
doc="$root/usr/share/doc/softcpm"
links=0
broken=0
while IFS= read -r md; do
  # Markdown links and images: ](target) or ](target "title"); anchors and web links skipped.
  while IFS= read -r target; do
    links=$((links + 1))
    [ -e "$(dirname "$md")/$target" ] \
      || { echo "missing from the package: $target (linked by ${md#"$doc"/})" >&2; broken=1; }
  done < <(grep -oE '\]\([^)]+\)' "$md" | sed -E 's/^\]\(//; s/\)$//; s/[ #].*//' \
             | grep -vE '^(https?:|mailto:|$)' | sort -u)
done < <(find "$doc" -name '*.md')
echo "$links links checked"
[ "$broken" -eq 0 ] || failed+=("document links")

echo "[package] the unpacked softcpm-cli --version"
env -u LD_LIBRARY_PATH "$root/usr/bin/softcpm-cli" --version || failed+=("softcpm-cli --version")

if [ ${#failed[@]} -gt 0 ]; then
  echo "[package] FAILED: ${failed[*]}" >&2
  exit 1
fi
echo "[package] no errors"
