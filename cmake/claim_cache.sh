#!/bin/bash
# Point the shared cached LAMMPS build at this checkout's WOODBEAM sources.
# usage: claim_cache.sh OVERLAY_DIR LAMMPS_BUILD_DIR CHECKOUT_DIR
# Run at configure time and again before every build of the `lammps` target (under
# the cache's lock): several checkouts share one cached build, and the last one
# configured must not keep the others' objects, nor point the overlay at a checkout
# that has since been deleted (LAMMPS' source glob would then drop every WOODBEAM
# style and link a LAMMPS without them).
set -eu
OVL=$1; BLD=$2; CHECKOUT=$3
[ -d "$CHECKOUT/src/WOODBEAM" ] || { echo "WOODBEAM: $CHECKOUT has no src/WOODBEAM" >&2; exit 1; }
ln -sfn "$CHECKOUT/src/WOODBEAM" "$OVL/src/WOODBEAM"
owner_file=$BLD/woodbeam-checkout.txt
owner=$(cat "$owner_file" 2>/dev/null || true)
if [ "$owner" != "$CHECKOUT" ]; then
  # make judges by time stamps, and the other checkout's files may be newer than ours
  if [ -d "$BLD/CMakeFiles/lammps.dir" ]; then
    find "$BLD/CMakeFiles/lammps.dir" -path '*/WOODBEAM/*.o' -delete
  fi
  [ -z "$owner" ] || echo "WOODBEAM: the cached LAMMPS build was used by $owner: recompiling the WOODBEAM sources of $CHECKOUT"
  mkdir -p "$BLD"
  printf '%s' "$CHECKOUT" > "$owner_file"
fi
