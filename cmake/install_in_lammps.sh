#!/bin/bash
# Install WOODBEAM into a LAMMPS source tree as one of its packages, for
#   cmake -S LAMMPS_DIR/cmake -B build -D PKG_WOODBEAM=on ...     (or: cd src && make yes-woodbeam)
# usage: install_in_lammps.sh LAMMPS_DIR      copy src/WOODBEAM, the cmake module, list the package
#        install_in_lammps.sh --cmake CMAKE_DIR   the cmake part only (module + list)
# LAMMPS' cmake/CMakeLists.txt knows its packages by two lists; WOODBEAM is added to
# STANDARD_PACKAGES (sources, styles, `lmp -h`) and to the first PKG_WITH_INCL loop
# (includes Packages/WOODBEAM.cmake). Running it again changes nothing.
set -eu
HERE=$(cd "$(dirname "$0")" && pwd)
die() { echo "WOODBEAM: $*" >&2; exit 1; }

add_to_cmake() {
  local dir=$1 lists=$1/CMakeLists.txt
  [ -f "$lists" ] || die "$lists not found: not a LAMMPS cmake directory"
  mkdir -p "$dir/Modules/Packages"
  cmp -s "$HERE/Modules/Packages/WOODBEAM.cmake" "$dir/Modules/Packages/WOODBEAM.cmake" ||
    cp "$HERE/Modules/Packages/WOODBEAM.cmake" "$dir/Modules/Packages/WOODBEAM.cmake"
  grep -q '^  WOODBEAM$' "$lists" || sed -i 's/^  BPM$/  BPM\n  WOODBEAM/' "$lists"
  grep -q '^foreach(PKG_WITH_INCL WOODBEAM ' "$lists" || sed -i '0,/^foreach(PKG_WITH_INCL /s//&WOODBEAM /' "$lists"
  grep -q '^  WOODBEAM$' "$lists" && grep -q '^foreach(PKG_WITH_INCL WOODBEAM ' "$lists" ||
    die "could not list WOODBEAM in $lists (no '  BPM' line in STANDARD_PACKAGES or no 'foreach(PKG_WITH_INCL' loop: a LAMMPS version WOODBEAM does not know?)"
}

if [ "${1:-}" = --cmake ]; then
  add_to_cmake "${2:?usage: install_in_lammps.sh --cmake CMAKE_DIR}"
  exit 0
fi
LMP=${1:?usage: install_in_lammps.sh LAMMPS_DIR}
[ -f "$LMP/src/version.h" ] && [ -f "$LMP/cmake/CMakeLists.txt" ] ||
  die "$LMP is not a LAMMPS source tree (needs src/version.h and cmake/CMakeLists.txt)"
rm -rf "$LMP/src/WOODBEAM"
cp -r "$HERE/../src/WOODBEAM" "$LMP/src/WOODBEAM"
add_to_cmake "$LMP/cmake"
echo "WOODBEAM: installed in $LMP (src/WOODBEAM, cmake/Modules/Packages/WOODBEAM.cmake, listed in cmake/CMakeLists.txt)"
