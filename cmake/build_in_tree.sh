#!/bin/bash
# The in-tree test's LAMMPS builds, as a LAMMPS user makes them, in WORKDIR:
#   tree/     a clean copy of the pristine LAMMPS source, WOODBEAM installed by install_in_lammps.sh
#   in-tree/  cmake -D PKG_WOODBEAM=on -D PKG_PLUGIN=on (BPM comes with WOODBEAM)
#   plain/    cmake -D PKG_BPM=on -D PKG_PLUGIN=on: a LAMMPS without WOODBEAM, for the plugin
# usage: build_in_tree.sh PRISTINE_LAMMPS_DIR WORKDIR [NPROC]   -> prints WORKDIR/in-tree/lmp WORKDIR/plain/lmp
# Each build is redone only when its inputs changed (a stamp holds their sha256: for
# in-tree/ the WOODBEAM sources and the install files, for plain/ the LAMMPS tree);
# the copy is remade then, the build dirs are kept (make recompiles what changed).
# Release builds, through ccache (CCACHE_BASEDIR: plain/ reuses in-tree/'s objects).
set -eu
HERE=$(cd "$(dirname "$0")" && pwd)
SRC=$(cd "${1:?usage: build_in_tree.sh PRISTINE_LAMMPS_DIR WORKDIR [NPROC]}" && pwd)
WORK=${2:?usage: build_in_tree.sh PRISTINE_LAMMPS_DIR WORKDIR [NPROC]}
NPROC=${3:-$(nproc)}
die() { echo "WOODBEAM: $*" >&2; exit 1; }
[ -f "$SRC/src/version.h" ] || die "$SRC is not a LAMMPS source tree"
mkdir -p "$WORK" && WORK=$(cd "$WORK" && pwd)
exec 9>"$WORK/lock" && flock 9          # one test at a time per cache (several checkouts)

# (contents only: the key must not depend on how this script was called)
plain_key=$( { echo "$SRC"; cat "$SRC/src/version.h" "$SRC/cmake/CMakeLists.txt" "$0"; } | sha256sum | cut -c1-16)
wb_key=$( { echo "$plain_key"; cd "$HERE/.." && find src/WOODBEAM cmake/install_in_lammps.sh \
  cmake/Modules/Packages/WOODBEAM.cmake -type f | LC_ALL=C sort | xargs sha256sum; } | sha256sum | cut -c1-16)

fresh_copy() {
  rm -rf "$WORK/tree"
  mkdir "$WORK/tree"
  # all of the source but the examples, benchmarks and LAMMPS' own unit tests (not built)
  for e in "$SRC"/*; do
    case $(basename "$e") in examples|bench|unittest) ;; *) cp -a "$e" "$WORK/tree/" ;; esac
  done
  bash "$HERE/install_in_lammps.sh" "$WORK/tree" >/dev/null
  # newer than any object of an earlier copy (cp -a kept the checkout's times)
  find "$WORK/tree/src/WOODBEAM" -type f -exec touch {} +
}

build() {   # build NAME KEY CMAKE_ARGS...
  local name=$1 key=$2; shift 2
  if [ "$(cat "$WORK/$name.stamp" 2>/dev/null)" = "$key" ] && [ -x "$WORK/$name/lmp" ]; then return 0; fi
  [ "$(cat "$WORK/tree.stamp" 2>/dev/null)" = "$wb_key" ] || { fresh_copy; echo "$wb_key" > "$WORK/tree.stamp"; }
  rm -f "$WORK/$name.stamp"
  local launcher=()
  command -v ccache >/dev/null && launcher=(-D CMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake -S "$WORK/tree/cmake" -B "$WORK/$name" -D CMAKE_BUILD_TYPE=Release "${launcher[@]}" "$@" \
    > "$WORK/$name.log" 2>&1 || { tail -30 "$WORK/$name.log" >&2; die "configuring $WORK/$name failed (log: $WORK/$name.log)"; }
  CCACHE_BASEDIR=$WORK cmake --build "$WORK/$name" --parallel "$NPROC" >> "$WORK/$name.log" 2>&1 ||
    { tail -30 "$WORK/$name.log" >&2; die "building $WORK/$name failed (log: $WORK/$name.log)"; }
  echo "$key" > "$WORK/$name.stamp"
}

build in-tree "$wb_key" -D PKG_WOODBEAM=on -D PKG_PLUGIN=on
build plain "$plain_key" -D PKG_BPM=on -D PKG_PLUGIN=on
echo "$WORK/in-tree/lmp $WORK/plain/lmp"
