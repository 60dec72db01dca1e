#!/bin/bash
# README command 2: install what is missing, build, run the whole test suite against
# every LAMMPS version WOODBEAM supports (cmake/Modules/Packages/WOODBEAM.cmake lists
# them; WOODBEAM_LAMMPS_VERSIONS="4Feb2025" runs one). The first version builds in
# build/, the others in build-<version>/, each with its own cached LAMMPS; the later
# builds compare their RT fracture with the first one's (test_lammps_versions).
# Extra cmake options for one version only: WOODBEAM_CMAKE_ARGS_<version>.
set -eu
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${WOODBEAM_BUILD:-$ROOT/build}
ALL=$(sed -n 's/^set(WOODBEAM_LAMMPS_VERSIONS \(.*\))$/\1/p' "$ROOT/cmake/Modules/Packages/WOODBEAM.cmake")
builds=() first=""
for v in ${WOODBEAM_LAMMPS_VERSIONS:-$ALL}; do
  b=$BUILD; [ -z "$first" ] || b=$BUILD-$v
  args=WOODBEAM_CMAKE_ARGS_$v
  WOODBEAM_BUILD=$b WOODBEAM_CMAKE_ARGS="${!args-${WOODBEAM_CMAKE_ARGS:-}}" \
    bash "$ROOT/scripts/build.sh" "-DWOODBEAM_LAMMPS_VERSION=$v" "-DWOODBEAM_REFERENCE_BUILD=$first"
  builds+=("$b"); first=${first:-$b}
done
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
failed=""
for b in "${builds[@]}"; do
  echo "WOODBEAM: test suite on $(sed -n 's/^export WOODBEAM_LAMMPS_VERSION=//p' "$b/woodbeam-env.sh") ($b)"
  (cd "$b" && ctest --output-on-failure --no-tests=error -j "$(nproc)" --timeout 1500 "$@") || failed="$failed $b"
  echo "WOODBEAM: test logs in $b/Testing/Temporary/LastTest.log"
done
[ -z "$failed" ] || { echo "WOODBEAM: tests failed in:$failed" >&2; exit 1; }
