#!/bin/bash
# Install the Debian 12 packages WOODBEAM needs (only those missing).
set -eu
PKGS="cmake g++ make git xz-utils ccache libopenmpi-dev openmpi-bin libgtest-dev
      python3-numpy python3-scipy python3-pytest python3-matplotlib python3-mdanalysis
      petsc-dev pkg-config libopenblas0-serial"
# petsc-dev: fix beam/load's static solves (PETSc with MUMPS); libopenblas0-serial: the
# BLAS under MUMPS and numpy (Debian's alternatives pick it over the reference BLAS;
# serial: one thread per MPI rank)
missing=""
for p in $PKGS; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
if [ "$(id -u)" != 0 ]; then
  echo "WOODBEAM: missing Debian packages:$missing -- run: sudo apt-get install$missing" >&2
  exit 1
fi
echo "WOODBEAM: installing$missing"
apt-get update -qq
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing >/dev/null
