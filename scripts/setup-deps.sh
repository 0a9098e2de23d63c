#!/usr/bin/env bash
# Installs what SoftCPM needs on Debian 12 and, when no Qt 6 build of Qwt is found, builds
# Qwt 6.3.0 from Debian's upstream tarball into a prefix. Idempotent: skips what is present.
#
#   scripts/setup-deps.sh            # install missing packages, build Qwt if needed
#   QWT_PREFIX=/opt/qwt-6.3.0-qt6    # where Qwt is installed (default below)
set -euo pipefail

QWT_VERSION=6.3.0
QWT_SHA256=dcb085896c28aaec5518cbc08c0ee2b4e60ada7ac929d82639f6189851a6129a
QWT_PREFIX=${QWT_PREFIX:-/opt/qwt-${QWT_VERSION}-qt6}

log() { printf '[setup] %s\n' "$*"; }
die() { printf '[setup] error: %s\n' "$*" >&2; exit 1; }

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || die "run as root or install sudo"
  SUDO=sudo
fi

packages=(
  build-essential cmake ninja-build pkg-config git bzip2 ca-certificates
  qt6-base-dev qt6-base-dev-tools qmake6 qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  qt6-svg-dev libgl-dev libqt6sql6-sqlite libqt6sql6-psql postgresql qt6-translations-l10n
  libsqlite3-dev libzstd-dev libhdf5-dev python3-h5py libssl-dev
  libeigen3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libfuzzylite-dev
  libmodbus-dev libcomedi-dev rt-tests
  python3-pymodbus python3-serial-asyncio
  clang libclang-rt-14-dev
  xvfb xauth
  poppler-utils
  help2man lintian desktop-file-utils appstream
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  log "Debian packages present"
fi

# A Qt 6 Qwt from the distribution (Debian >= 13) or from an earlier run of this script.
qwt_found() {
  for inc in "$QWT_PREFIX/include" /usr/include/qwt /usr/include/qt6/qwt /usr/local/include/qwt; do
    if [ -f "$inc/qwt_plot.h" ]; then
      for lib in "$QWT_PREFIX/lib/libqwt.so" /usr/lib/*/libqwt-qt6.so /usr/lib/libqwt-qt6.so; do
        [ -e "$lib" ] && { log "Qwt for Qt 6 found: $inc, $lib"; return 0; }
      done
    fi
  done
  return 1
}
if qwt_found; then exit 0; fi

# Fetch the upstream tarball through apt from the source pool of Debian unstable, reusing the
# mirror already configured on this machine. A private apt state keeps the system untouched.
mirror=""
for f in /etc/apt/sources.list.d/*.sources; do
  [ -f "$f" ] || continue
  uri=$(awk '/^URIs:/{u=$2} /^Suites:/{ if ($0 ~ /(bookworm|trixie|sid|stable|unstable)( |$)/ && u !~ /security/) {print u; exit} }' "$f")
  [ -n "$uri" ] && { mirror=$uri; break; }
done
if [ -z "$mirror" ] && [ -f /etc/apt/sources.list ]; then
  mirror=$(awk '$1=="deb" && $2 !~ /^\[/ && $2 !~ /security/ {print $2; exit} $1=="deb" && $2 ~ /^\[/ && $3 !~ /security/ {print $3; exit}' /etc/apt/sources.list)
fi
[ -n "$mirror" ] || die "no Debian mirror found in the apt sources to fetch the Qwt source from"

work=$(mktemp -d /tmp/softcpm-qwt.XXXXXX)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/lists/partial" "$work/archives/partial" "$work/src"
echo "deb-src $mirror sid main" > "$work/sid-src.list"
aptopts=(-o "Dir::Etc::SourceList=$work/sid-src.list" -o "Dir::Etc::SourceParts=/dev/null"
         -o "Dir::State::Lists=$work/lists" -o "Dir::Cache::Archives=$work/archives"
         -o "APT::Get::List-Cleanup=0")
log "fetching Qwt $QWT_VERSION source from $mirror (sid source pool)"
$SUDO apt-get "${aptopts[@]}" update -qq || die "apt-get update for the sid source list failed"
version=$(apt-cache "${aptopts[@]}" showsrc qwt 2>/dev/null | awk '/^Version: 6\.3\.0/{print $2; exit}')
[ -n "$version" ] || die "Debian unstable does not list qwt 6.3.0 sources"
tarball="qwt_${QWT_VERSION}.orig.tar.bz2"
( cd "$work/src" && apt-get "${aptopts[@]}" source --download-only "qwt=$version" ) \
  || log "apt-get source reported an error (the .dsc may not be served); checking the tarball"
[ -f "$work/src/$tarball" ] || die "$tarball was not downloaded"
echo "$QWT_SHA256  $work/src/$tarball" | sha256sum -c --quiet - \
  || die "checksum mismatch for $tarball: refusing to build"
log "checksum OK"

tar -xjf "$work/src/$tarball" -C "$work/src"
cd "$work/src/qwt-$QWT_VERSION"
conf=qwtconfig.pri
sed -i -E "s|^(\s*QWT_INSTALL_PREFIX\s*=).*|\1 $QWT_PREFIX|" "$conf"
sed -i -E 's|^(\s*QWT_CONFIG\s*\+=\s*QwtDesigner)|#\1|;
           s|^(\s*QWT_CONFIG\s*\+=\s*QwtExamples)|#\1|;
           s|^(\s*QWT_CONFIG\s*\+=\s*QwtPlayground)|#\1|;
           s|^(\s*QWT_CONFIG\s*\+=\s*QwtTests)|#\1|;
           s|^(\s*QWT_CONFIG\s*\+=\s*QwtOpenGL)|#\1|' "$conf"
log "building Qwt (about 2 minutes on 2 cores)"
# Debian's hardening, as for SoftCPM's own code (cmake/Hardening.cmake): the package ships this
# library, and lintian checks it.
qmake6 qwt.pro "QMAKE_LFLAGS += -Wl,-z,relro -Wl,-z,now" \
  "QMAKE_CXXFLAGS += -D_FORTIFY_SOURCE=2 -fstack-protector-strong" >/dev/null
make -s -j"$(nproc)" >/dev/null
$SUDO make -s install >/dev/null
qwt_found || die "Qwt was built but not found in $QWT_PREFIX"
