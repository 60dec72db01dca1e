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
# cmake/ is copied (small) so that its CMakeLists.txt can list the package
# (the stamp holds the overlay version: bump it when the additions below change)
OVERLAY_VERSION=2
if [ "$(cat "$OVL/cmake/.woodbeam-stamp" 2>/dev/null)" != "$OVERLAY_VERSION" ] || [ "$SRC/cmake/CMakeLists.txt" -nt "$OVL/cmake/.woodbeam-stamp" ]; then
  rm -rf "$OVL/cmake.tmp"; cp -r "$SRC/cmake" "$OVL/cmake.tmp"
  sed -i 's/^  BPM$/  BPM\n  WOODBEAM/' "$OVL/cmake.tmp/CMakeLists.txt"
  grep -q '^  WOODBEAM$' "$OVL/cmake.tmp/CMakeLists.txt" || die "could not add WOODBEAM to STANDARD_PACKAGES in $SRC/cmake/CMakeLists.txt (unexpected LAMMPS version?)"
  # the beam loop (src/WOODBEAM/beam_batch.cpp) vectorises only without errno semantics
  cat >> "$OVL/cmake.tmp/CMakeLists.txt" <<'CMAKE'

# WOODBEAM (added by make_overlay.sh): the SIMD beam loop needs sqrt without errno
set_source_files_properties(${LAMMPS_SOURCE_DIR}/WOODBEAM/beam_batch.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<OR:$<CXX_COMPILER_ID:GNU>,$<CXX_COMPILER_ID:Clang>>:-fno-math-errno;-fopenmp-simd>")
CMAKE
  rm -rf "$OVL/cmake"; mv "$OVL/cmake.tmp" "$OVL/cmake"; echo "$OVERLAY_VERSION" > "$OVL/cmake/.woodbeam-stamp"
fi
