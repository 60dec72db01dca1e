"""fix beam/break under MPI: a small notched RT specimen pulled to failure with
the example's own deck (examples/common/tension.lmp) on 1, 2 and 4 ranks, and on 2 ranks with newton_bond off.

Thresholds are hashed from atom IDs, so they cannot depend on the ranks; the
trajectories differ only by the order of floating-point sums. Asserted: the
beams broken up to the peak load are the same set on every decomposition
(all of them, up to at most 2% of the set when an avalanche at the peak is
resolved in a different order), and the peak load agrees within 1%.
"""
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from conftest import LMP, MPI_ENV, MPIRUN, REPO, prepare
from woodspec import events as E
from woodspec.lammps_io import read_events

TOOL_ARGS = "--length 0.6 --width 0.3 --notch-depth 0.075 --notch-width 0.03"


def run_case(root, np_, newton="on"):
    case = root / f"np{np_}_newton_{newton}"
    case.mkdir()
    env = dict(os.environ, **MPI_ENV)
    cmd = [LMP, "-in", "../common/tension.lmp", "-var", "preset", "rt", "-var", "spec", "small",
           "-var", "tool_args", TOOL_ARGS, "-var", "nsteps_max", "20000", "-var", "halt_every", "250",
           "-var", "t_ramp", "2.0", "-var", "dump_every", "100000", "-var", "newton_bond", newton,
           "-log", "log.lammps"]
    if np_ > 1:
        cmd = [MPIRUN, "-np", str(np_), "--oversubscribe"] + cmd
    p = prepare.run(cmd, cwd=case, capture_output=True, text=True, env=env, timeout=600,
                       stdin=subprocess.DEVNULL)
    assert p.returncode == 0, (p.stdout + p.stderr)[-3000:]
    ld = np.genfromtxt(case / "out" / "small_load_displacement.csv", delimiter=",", names=True)
    return ld, read_events(case / "out" / "cracks.final.dump")


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("mpi_break")
    (root / "common").symlink_to(REPO / "examples" / "common")
    (root.parent / "tools").exists() or (root.parent / "tools").symlink_to(REPO / "tools")
    # the deck finds the tool at ../../tools from its run directory
    runs = {n: run_case(root, n) for n in (1, 2, 4)}
    # newton_bond off: both ranks of a beam that straddles them evaluate and break it
    runs["2off"] = run_case(root, 2, "off")
    return runs


def broken_before(ev, step):
    return {(int(r[E.ATOM1]), int(r[E.ATOM2])) for r in ev if r[E.STEP] <= step}


def test_peak_load_independent_of_ranks(runs):
    peaks = {n: ld["load_nN"].max() for n, (ld, _) in runs.items()}
    assert peaks[1] > 0
    for n in (2, 4, "2off"):
        assert peaks[n] == pytest.approx(peaks[1], rel=0.01), peaks


def test_broken_set_up_to_peak_independent_of_ranks(runs):
    ld1, ev1 = runs[1]
    assert len(ev1) > 10, "the specimen must break"
    # step of the peak: rows of the CSV are every 100 steps from step 100 on
    ipk = int(np.argmax(ld1["load_nN"]))
    step_peak = 100 * (ipk + 1)
    ref = broken_before(ev1, step_peak)
    for n in (2, 4, "2off"):
        other = broken_before(runs[n][1], step_peak)
        diff = ref ^ other
        assert len(diff) <= max(1, int(0.02 * len(ref))), (n, len(ref), sorted(diff)[:10])


def test_thresholds_recorded_identically(runs):
    """The eps_d column of every beam broken on several decompositions agrees bit for bit."""
    maps = [{(int(r[E.ATOM1]), int(r[E.ATOM2])): r[E.COL["eps_d"]] for r in ev} for _, ev in runs.values()]
    common = set.intersection(*(set(m) for m in maps))
    assert len(common) > 10
    for k in common:
        assert len({m[k] for m in maps}) == 1


def test_each_broken_beam_recorded_once(runs):
    """With newton_bond off a beam is broken on both ranks but recorded by one."""
    for n, (_, ev) in runs.items():
        pairs = [(int(r[E.ATOM1]), int(r[E.ATOM2])) for r in ev]
        assert len(pairs) == len(set(pairs)), n
