#!/bin/bash
# Configure and build WOODBEAM (LAMMPS + package + plugin + unit tests) in build/.
# The LAMMPS build itself lives in ${WOODBEAM_CACHE:-~/.cache/woodbeam} and is reused.
# usage: build.sh [cmake options]   e.g. -DWOODBEAM_LAMMPS_VERSION=4Jul2026 (with WOODBEAM_BUILD=build-4Jul2026)
set -eu
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${WOODBEAM_BUILD:-$ROOT/build}
bash "$ROOT/scripts/install_deps.sh"
cmake -S "$ROOT" -B "$BUILD" ${WOODBEAM_CMAKE_ARGS:-} "$@" > "$BUILD.configure.log" 2>&1 || { cat "$BUILD.configure.log" >&2; exit 1; }
rm -f "$BUILD.configure.log"
cmake --build "$BUILD" --parallel "$(nproc)" > "$BUILD.build.log" 2>&1 || { tail -60 "$BUILD.build.log" >&2; echo "WOODBEAM: build failed, full log: $BUILD.build.log" >&2; exit 1; }
rm -f "$BUILD.build.log"
echo "WOODBEAM: built $BUILD/lmp and $BUILD/woodbeamplugin.so (environment: source $BUILD/woodbeam-env.sh)"
