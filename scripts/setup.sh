#!/usr/bin/env bash
# Set up everything DPD-ROT needs on a fresh Debian machine (root, no stdin):
#   1. Debian packages (compiler, MPI, Eigen, Random123, GoogleTest, libyaml, Python stack);
#   2. LAMMPS 4 Feb 2025 from Debian's source archive, checksum-verified, built with
#      PLUGIN, DPD-BASIC, DPD-REACT, OPENMP and MOLECULE (the molecular system of LAMMPS's
#      fix test harness) into a cache outside the clone, plus
#      LAMMPS's force-style test harness sources (unittest/force-styles) from the same
#      verified tarball;
#   3. the plugin itself (build/dpdrotplugin.so), the launcher build/lmp and the tests.
# A second run finds the cached LAMMPS by its stamp file and takes seconds.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
LAMMPS_VERSION=4Feb2025
LAMMPS_DEB_VERSION=20250204+dfsg.1-2
LAMMPS_ORIG=lammps_20250204+dfsg.1.orig.tar.xz
LAMMPS_SHA256=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
LAMMPS_PACKAGES="PLUGIN DPD-BASIC DPD-REACT OPENMP MOLECULE"
cache=${DPDROT_CACHE:-$HOME/.cache/dpdrot}
# The cache key changes whenever the LAMMPS configuration below changes.
key=$(printf '%s %s v2' "$LAMMPS_SHA256" "$LAMMPS_PACKAGES" | sha256sum | cut -c1-12)
prefix=$cache/lammps-$LAMMPS_VERSION-$key
jobs=${DPDROT_JOBS:-$(nproc)}
log() { printf '[setup] %s\n' "$*"; }
SECONDS=0

# ---- 1. Debian packages --------------------------------------------------------------
debs="g++ cmake ninja-build pkg-config dpkg-dev xz-utils ca-certificates
      libopenmpi-dev openmpi-bin libeigen3-dev librandom123-dev libgtest-dev libgmock-dev
      libyaml-dev
      python3 python3-numpy python3-scipy python3-matplotlib python3-pytest python3-pytest-xdist"
missing=""
for p in $debs; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  [ "$(id -u)" = 0 ] || { echo "setup: need root to install:$missing" >&2; exit 1; }
  log "installing Debian packages:$missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends $missing </dev/null
fi

# ---- 2. LAMMPS source from Debian's source archive -----------------------------------
fetch_lammps_source() {
  local dl=$cache/download
  mkdir -p "$dl"
  if [ -f "$dl/$LAMMPS_ORIG" ] && echo "$LAMMPS_SHA256  $dl/$LAMMPS_ORIG" | sha256sum -c --quiet 2>/dev/null; then
    return
  fi
  rm -f "$dl/$LAMMPS_ORIG"
  # A deb-src entry for trixie, derived from the machine's own Debian entry (never a
  # host name of ours): copy the stanza whose suite is the release itself.
  local src=/etc/apt/sources.list.d/dpdrot-trixie-src.sources
  if [ ! -f "$src" ]; then
    [ "$(id -u)" = 0 ] || { echo "setup: need root to add $src" >&2; exit 1; }
    local uri keyring
    if [ -f /etc/apt/sources.list.d/debian.sources ]; then
      uri=$(awk '/^URIs:/{u=$2} /^Suites:/{ if ($0 !~ /security/) {print u; exit} }' /etc/apt/sources.list.d/debian.sources)
      keyring=$(awk '/^Signed-By:/{print $2; exit}' /etc/apt/sources.list.d/debian.sources)
    fi
    if [ -z "${uri:-}" ] && [ -f /etc/apt/sources.list ]; then
      uri=$(awk '$1=="deb" && $0 !~ /security/ {for(i=2;i<=NF;i++) if ($i ~ /^[a-z]+:\/\//) {print $i; exit}}' /etc/apt/sources.list)
    fi
    [ -n "${uri:-}" ] || { echo "setup: found no Debian apt source to derive a deb-src entry from" >&2; exit 1; }
    {
      echo "Types: deb-src"
      echo "URIs: $uri"
      echo "Suites: trixie"
      echo "Components: main"
      echo "Signed-By: ${keyring:-/usr/share/keyrings/debian-archive-keyring.gpg}"
    } >"$src"
    apt-get update -q || true
  fi
  log "downloading $LAMMPS_ORIG (source package lammps=$LAMMPS_DEB_VERSION)"
  # Only the upstream tarball, the one file whose checksum is pinned here: apt locates it
  # in the source index, apt-helper fetches it and refuses a file with another sha256
  # (the package's .dsc and Debian patches are not needed to build upstream LAMMPS).
  local uri
  uri=$(apt-get source --print-uris "lammps=$LAMMPS_DEB_VERSION" </dev/null 2>/dev/null \
        | awk -v f="$LAMMPS_ORIG" '$2 == f {gsub("\047", "", $1); print $1}')
  [ -n "$uri" ] || { echo "setup: the apt source index lists no $LAMMPS_ORIG" >&2; exit 1; }
  # as root, apt would hand the download to its _apt user, who cannot write into the cache
  local sandbox=()
  [ "$(id -u)" != 0 ] || sandbox=(-o APT::Sandbox::User=root)
  /usr/lib/apt/apt-helper ${sandbox[@]+"${sandbox[@]}"} download-file "$uri" "$dl/$LAMMPS_ORIG" \
    "SHA256:$LAMMPS_SHA256" </dev/null \
    || { echo "setup: $LAMMPS_ORIG could not be downloaded with sha256 $LAMMPS_SHA256" >&2; exit 1; }
  echo "$LAMMPS_SHA256  $dl/$LAMMPS_ORIG" | sha256sum -c --quiet \
    || { echo "setup: checksum mismatch for $LAMMPS_ORIG" >&2; rm -f "$dl/$LAMMPS_ORIG"; exit 1; }
}

build_lammps() {
  fetch_lammps_source
  local work=$cache/work-$key
  mkdir -p "$work"
  if [ ! -f "$work/source.done" ]; then
    rm -rf "$work/lammps-$LAMMPS_VERSION" "$work/unpack"
    mkdir -p "$work/unpack"
    log "unpacking $LAMMPS_ORIG"
    tar -xJf "$cache/download/$LAMMPS_ORIG" -C "$work/unpack"
    mv "$work/unpack/lammps-$LAMMPS_VERSION" "$work/lammps-$LAMMPS_VERSION"
    rmdir "$work/unpack"
    touch "$work/source.done"
  fi
  local srcdir=$work/lammps-$LAMMPS_VERSION
  local pkgflags=""
  for p in $LAMMPS_PACKAGES; do pkgflags="$pkgflags -DPKG_$p=on"; done
  log "configuring LAMMPS ($LAMMPS_PACKAGES)"
  # ninja resumes an interrupted build safely, so the build directory is kept.
  cmake -S "$srcdir/cmake" -B "$work/build" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix.partial" \
    -DCMAKE_INSTALL_LIBDIR=lib \
    -DBUILD_SHARED_LIBS=on -DBUILD_MPI=on -DBUILD_OMP=on -DLAMMPS_SIZES=smallbig \
    -DWITH_JPEG=off -DWITH_PNG=off -DWITH_FFMPEG=off -DWITH_GZIP=on \
    -DBUILD_TOOLS=off -DENABLE_TESTING=off -DDOWNLOAD_POTENTIALS=off \
    $pkgflags >"$work/configure.log" 2>&1 || { tail -40 "$work/configure.log"; exit 1; }
  log "building LAMMPS with $jobs jobs (about 6 minutes on 2 cores)"
  cmake --build "$work/build" -j "$jobs" >"$work/build.log" 2>&1 || { tail -60 "$work/build.log"; exit 1; }
  rm -rf "$prefix.partial"
  cmake --install "$work/build" >"$work/install.log" 2>&1 || { tail -40 "$work/install.log"; exit 1; }
  # Plugins compile against the source headers, and the Python module is pure Python:
  # keep both beside the install.
  mkdir -p "$prefix.partial/share/lammps-src"
  for keep in src python cmake LICENSE README; do
    mv "$srcdir/$keep" "$prefix.partial/share/lammps-src/"
  done
  rm -f "$work/source.done"
  echo "$LAMMPS_VERSION $LAMMPS_SHA256 $LAMMPS_PACKAGES" >"$prefix.partial/.dpdrot-complete"
  rm -rf "$prefix"
  mv "$prefix.partial" "$prefix"
  rm -rf "$work"
}

if [ -f "$prefix/.dpdrot-complete" ]; then
  log "using cached LAMMPS in $prefix"
else
  build_lammps
  log "LAMMPS installed in $prefix"
fi
ln -sfn "$prefix" "$cache/lammps-current"

# ---- 2b. LAMMPS's force-style test harness (unittest/force-styles) -------------------
# Its sources come from the same checksum-verified tarball; they are unpacked once
# beside the cached install, whose build kept only src, python and cmake.
harness=$prefix/share/lammps-src/unittest/force-styles
if [ ! -f "$harness/test_pair_style.cpp" ]; then
  fetch_lammps_source
  log "unpacking LAMMPS's force-style test harness from $LAMMPS_ORIG"
  mkdir -p "$prefix/share/lammps-src/unittest"
  unpack=$(mktemp -d "$prefix/share/lammps-src/unittest/.unpack.XXXXXX")
  tar -xJf "$cache/download/$LAMMPS_ORIG" -C "$unpack" --strip-components=2 \
    "lammps-$LAMMPS_VERSION/unittest/force-styles"
  rm -rf "$harness"
  mv "$unpack/force-styles" "$harness"
  rmdir "$unpack"
fi

# ---- 3. the plugin ----------------------------------------------------------------------
log "building the DPD-ROT plugin"
mkdir -p "$here/build"
cmake -S "$here" -B "$here/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DLAMMPS_PREFIX="$prefix" >"$here/build/configure.log" 2>&1 \
  || { cat "$here/build/configure.log"; exit 1; }
cmake --build "$here/build" -j "$jobs" >"$here/build/build.log" 2>&1 \
  || { tail -60 "$here/build/build.log"; exit 1; }
log "done in ${SECONDS}s: build/dpdrotplugin.so, launcher build/lmp"
