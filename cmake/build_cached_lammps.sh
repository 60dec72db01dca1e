#!/bin/bash
# Build the cached LAMMPS for this checkout (the `lammps` target; run under the cache lock).
# usage: build_cached_lammps.sh OVERLAY_DIR LAMMPS_BUILD_DIR CHECKOUT_DIR NPROC [CMAKE]
set -eu
bash "$(dirname "$0")/claim_cache.sh" "$1" "$2" "$3"
"${5:-cmake}" --build "$2" --parallel "$4"
