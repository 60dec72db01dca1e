#!/bin/bash
# Fetch one of the LAMMPS versions WOODBEAM supports from Debian's source package,
# verify it by its sha256, unpack it.
# usage: fetch_lammps.sh CACHE_DIR [VERSION]   -> prints the unpacked source root on stdout
#   VERSION: 4Feb2025 (default; Debian trixie, stable) or 4Jul2026 (Debian sid)
# Every failure prints one line "WOODBEAM: ..." saying what to do, and leaves no
# half-unpacked tree behind (unpacking goes to a temporary dir, renamed at the end).
# The Debian sources are source-only 'deb-src' entries: a binary 'deb' line for
# trixie or sid would upgrade the system.
set -u
CACHE=${1:?usage: fetch_lammps.sh CACHE_DIR [VERSION]}
LMPVER=${2:-4Feb2025}
die() { echo "WOODBEAM: $*" >&2; exit 1; }
case $LMPVER in
  4Feb2025) SUITE=trixie VER=20250204+dfsg.1 TARBALL=lammps_20250204+dfsg.1.orig.tar.xz
            SHA=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7 ;;
  4Jul2026) SUITE=sid VER=20260704+dfsg TARBALL=lammps_20260704+dfsg.orig.tar.gz
            SHA=cddbc45a047416bd48a4a0b87f24a5b61b3446982b74d18cafe619c22b17eb62 ;;
  *) die "LAMMPS version '$LMPVER' is not supported: choose 4Feb2025 (default) or 4Jul2026, or pass -DLAMMPS_SOURCE_DIR=<a 4Feb2025 or 4Jul2026 tree>" ;;
esac
SHA256=${WOODBEAM_LAMMPS_SHA256:-$SHA}
DEST=$CACHE/src/lammps-${VER}

if [ -f "$DEST/src/version.h" ]; then echo "$DEST"; exit 0; fi
mkdir -p "$CACHE/download" || die "cannot create cache dir $CACHE"
cd "$CACHE/download"
if [ ! -f "$TARBALL" ]; then
  command -v apt-get >/dev/null || die "apt-get not found: download $TARBALL by hand into $CACHE/download or pass -DLAMMPS_SOURCE_DIR=<lammps tree>"
  SOURCES=${WOODBEAM_APT_SOURCES:-/etc/apt/sources.list /etc/apt/sources.list.d/}
  # shellcheck disable=SC2086
  if ! grep -rqsE "^deb-src.*[[:space:]]$SUITE[[:space:]]" $SOURCES && \
     ! { grep -rqsE '^Types:.*deb-src' $SOURCES && grep -rqsE "^Suites:.*[[:space:]]$SUITE([[:space:]]|$)" $SOURCES; }; then
    if [ "$(id -u)" = 0 ] && [ "${WOODBEAM_NO_APT_SOURCE:-0}" != 1 ]; then
      echo "deb-src http://deb.debian.org/debian $SUITE main" > "/etc/apt/sources.list.d/woodbeam-$SUITE-src.list"
      echo "WOODBEAM: added deb-src $SUITE to /etc/apt/sources.list.d/woodbeam-$SUITE-src.list" >&2
    else
      die "no 'deb-src ... $SUITE main' apt source: add one (source only, never a binary deb line) to /etc/apt/sources.list.d/ and run apt-get update, or pass -DLAMMPS_SOURCE_DIR=<lammps tree>"
    fi
  fi
  apt-get update -qq >/dev/null 2>&1
  # the .dsc download may fail even when the tarball arrives: judge by the checksum below
  SRCVER=$(apt-cache showsrc lammps 2>/dev/null | sed -n "s/^Version: \\(${VER//./\\.}-[0-9]*\\)\$/\\1/p" | head -1)
  if [ -z "$SRCVER" ]; then
    HAS=$(apt-cache showsrc lammps 2>/dev/null | sed -n 's/^Version: //p' | tr '\n' ' ')
    die "apt knows no lammps source package $VER (it has: ${HAS:-none}): add 'deb-src http://deb.debian.org/debian $SUITE main' (source only) and run apt-get update, or pass -DLAMMPS_SOURCE_DIR=<lammps tree>"
  fi
  apt-get source --download-only "lammps=$SRCVER" >/dev/null 2>&1
  [ -f "$TARBALL" ] || die "could not download $TARBALL (no network or no deb-src $SUITE entry): check 'apt-get source --download-only lammps=$SRCVER', or pass -DLAMMPS_SOURCE_DIR=<lammps tree>"
fi
echo "$SHA256  $TARBALL" | sha256sum -c --status || { mv -f "$TARBALL" "$TARBALL.bad"; die "checksum mismatch for $CACHE/download/$TARBALL (moved to .bad): expected sha256 $SHA256; delete it and rerun to download again"; }
TMP=$(mktemp -d "$CACHE/src/.unpack.XXXXXX" 2>/dev/null || { mkdir -p "$CACHE/src" && mktemp -d "$CACHE/src/.unpack.XXXXXX"; }) || die "cannot create temp dir in $CACHE/src"
tar -xaf "$TARBALL" -C "$TMP" || { rm -rf "$TMP"; die "could not unpack $TARBALL (disk full?)"; }
# the 4Feb2025 tarball has one top directory, the 4Jul2026 one none
if [ -f "$TMP/src/version.h" ]; then TOP=$TMP; else TOP=$(ls -d "$TMP"/*/ | head -1); fi
[ -f "$TOP/src/version.h" ] || { rm -rf "$TMP"; die "unpacked tree has no src/version.h"; }
mv "$TOP" "$DEST" && rm -rf "$TMP"
echo "$DEST"
