#!/bin/bash
# Build a LAMMPS "overlay" tree: symlinks to a pristine LAMMPS source tree plus
# src/WOODBEAM -> this checkout, and a copy of cmake/ with WOODBEAM added to the
# standard package list. The pristine tree (user's or Debian's) is never modified.
# usage: make_overlay.sh LAMMPS_ROOT OVERLAY_DIR WOODBEAM_SRC_DIR
set -eu
SRC=$(cd "$1" && pwd); OVL=$2; WB=$(cd "$3" && pwd)
die() { echo "WOODBEAM: $*" >&2; exit 1; }
[ -f "$SRC/cmake/CMakeLists.txt" ] && [ -f "$SRC/src/version.h" ] || die "$SRC is not a LAMMPS source tree (needs cmake/CMakeLists.txt and src/version.h)"
mkdir -p "$OVL/src"
for e in "$SRC"/*; do
  n=$(basename "$e"); [ "$n" = src ] || [ "$n" = cmake ] || ln -sfn "$e" "$OVL/$n"
done
for e in "$SRC"/src/*; do ln -sfn "$e" "$OVL/src/$(basename "$e")"; done
ln -sfn "$WB" "$OVL/src/WOODBEAM"
# cmake/ is copied (small) so that its CMakeLists.txt can list the package, as in a
# user's tree (install_in_lammps.sh); the stamp holds the overlay version: bump it when
# the additions change
OVERLAY_VERSION=3
if [ "$(cat "$OVL/cmake/.woodbeam-stamp" 2>/dev/null)" != "$OVERLAY_VERSION" ] || [ "$SRC/cmake/CMakeLists.txt" -nt "$OVL/cmake/.woodbeam-stamp" ]; then
  rm -rf "$OVL/cmake.tmp"; cp -r "$SRC/cmake" "$OVL/cmake.tmp"
  bash "$(dirname "$0")/install_in_lammps.sh" --cmake "$OVL/cmake.tmp"
  rm -rf "$OVL/cmake"; mv "$OVL/cmake.tmp" "$OVL/cmake"; echo "$OVERLAY_VERSION" > "$OVL/cmake/.woodbeam-stamp"
fi
# the package's cmake module may have changed since (copied when it differs)
bash "$(dirname "$0")/install_in_lammps.sh" --cmake "$OVL/cmake"
