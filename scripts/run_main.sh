#!/bin/bash
# README command 1: install what is missing, build, run the main job
# (examples/rt_tension: notched RT specimen pulled to failure, with its plots).
set -eu
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${WOODBEAM_BUILD:-$ROOT/build}
bash "$ROOT/scripts/build.sh"
cd "$ROOT/examples/rt_tension"
# one rank on this machine: Open MPI's ob1 messaging starts in 0.2 s, its default probes
# for UCX networks first (0.4 s; `lmp` on an empty input, timed by hand); the caller's choice wins
export OMPI_MCA_pml=${OMPI_MCA_pml:-ob1}
mkdir -p out
"$BUILD/lmp" -in in.rt_tension -log out/log.lammps "$@" > out.screen 2>&1 || { tail -40 out.screen >&2; echo "WOODBEAM: run failed, see $PWD/out.screen" >&2; exit 1; }
mv out.screen out/screen.txt
grep "^WOODBEAM:" out/screen.txt
# the post-processing the deck's last line names (plots, summary JSON), for the specimen
# this run pulled: the newest run record (examples/common/run_record.lmp)
spec=$(ls -t out/*_run.txt | head -1); spec=$(basename "$spec" _run.txt)
/usr/bin/python3 ../common/summary.py tension "$spec" out --plot
echo "WOODBEAM: outputs in $PWD/out (log.lammps, *_summary.json, *_load_displacement.csv/png, *_cracks.png, nodes/beams/cracks dumps for OVITO)"
