"""fix beam/break's 5th value, the criticality: the largest rupture measure or pull over
the peel threshold of the group's intact beams at the last checked step.

Reference computed here independently: every beam's state (strain, end rotations, axial
force) from dump beam and the node positions, the thresholds from the atom IDs with the
Python copy of the hash (test_beam_break.threshold), the two measures of
doc/fix_beam_break.rst and their maximum over the beams of the group. A small notched RT
specimen pulled by its loading point under fix nve/bpm/sphere (positions at the output
are those of the force evaluation), on 1 and 2 ranks: the value is the maximum to
round-off on both, >= 1 exactly on the steps that break beams, the same on both.
"""
import os
import subprocess

import numpy as np
import pytest

from conftest import LMP, MPI_ENV, MPIRUN, REPO
from test_beam_break import threshold
from woodspec.lammps_io import read_dump

TOOL_ARGS = ["--length", "0.6", "--width", "0.3", "--notch-depth", "0.075", "--notch-width", "0.03"]
SEED, EPS0, M_WB, P2, P1 = 4711, 0.0055, 6.0, 2.0, 5.0e3
EVERY, STEPS = 200, 3000

# the specimen and its breakable group (shared with test_beam_break_probe.py)
SETUP = """units micro
dimension 2
boundary s s p
atom_style bpm/sphere
atom_modify map array sort 0 0.0
special_bonds lj/coul 0.0 1.0 1.0
bond_style timoshenko
read_data spec.data
include spec.vars
comm_modify vel yes cutoff ${{ghost_cut}}
group lattice type 1
region gauge block $(0.15*v_length_um) $(0.85*v_length_um) INF INF INF INF
group gauge region gauge
group breakable intersect lattice gauge
"""
DECK = SETUP + """group left id ${{lp_left}}
group right id ${{lp_right}}
fix nve all nve/bpm/sphere disc
fix hold left setforce 0.0 0.0 0.0
fix pull right setforce 0.0 0.0 0.0
fix 2d all enforce2d
timestep 0.0008
velocity right set 1.0 0.0 0.0
fix brk breakable beam/break weibull {m} {eps0} {seed} p2 {p2} peel {p1} ${{peel_area}} ${{ring_angle}} criticality {mode}
variable crit equal f_brk[5]
variable nb equal f_brk[3]
fix out all print 1 "$(step) ${{crit}} ${{nb}}" file crit.txt screen no
dump b breakable beam {every} beams.dump atom1 atom2 strain phi_i phi_j N
dump_modify b format float %.17g
dump x all custom {every} nodes.dump id x y
dump_modify x format float %.17g sort id
run {steps}
"""


def reference(beams, xy, ring_angle, area):
    """The largest criticality of the beams of a dump beam snapshot (columns atom1 atom2
    strain phi_i phi_j N), from their thresholds and chords."""
    a, b = beams[:, 0].astype(int), beams[:, 1].astype(int)
    eps, phi_i, phi_j, N = beams[:, 2], beams[:, 3], beams[:, 4], beams[:, 5]
    eps_d = np.array([threshold(int(i), int(j), seed=SEED, m=M_WB, eps0=EPS0) for i, j in zip(a, b)])
    rupture = (np.maximum(eps, 0.0) / eps_d) ** 2 + np.where(
        eps >= 0.0, np.maximum(abs(phi_i), abs(phi_j)) / (P2 * eps_d), 0.0)
    chord = xy[b] - xy[a]
    e = chord / np.linalg.norm(chord, axis=1)[:, None]
    t = np.array([np.cos(np.radians(ring_angle)), np.sin(np.radians(ring_angle))])
    peel = N * abs(e @ t) / (P1 * area * eps_d / EPS0)
    return float(max(rupture.max(), peel.max()))


def spec_vars(d):
    return {ln.split()[1]: float(ln.split()[3]) for ln in (d / "spec.vars").read_text().splitlines()
            if ln.startswith("variable")}


def run(d, np_):
    env = dict(os.environ, **MPI_ENV)
    cmd = [LMP, "-in", "in.crit", "-log", "log.lammps"]
    if np_ > 1:
        cmd = [MPIRUN, "-np", str(np_), "--oversubscribe"] + cmd
    p = subprocess.run(cmd, cwd=d, capture_output=True, text=True, env=env, timeout=600, stdin=subprocess.DEVNULL)
    assert p.returncode == 0, (p.stdout + p.stderr)[-3000:]
    crit = np.loadtxt(d / "crit.txt", comments="#")
    nodes = {s.step: s for s in read_dump(d / "nodes.dump")}
    beams = {s.step: s.data for s in read_dump(d / "beams.dump")}
    return crit, nodes, beams


def make_spec(root):
    """The small notched RT specimen in root: spec.data, spec.json, spec.vars."""
    subprocess.run(["/usr/bin/python3", str(REPO / "tools" / "woodspec_cli.py"), "rt", *TOOL_ARGS, "-o",
                    str(root / "spec.data"), "--json", str(root / "spec.json")], check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["/usr/bin/python3", str(REPO / "tools" / "woodspec" / "deck_vars.py"), str(root / "spec.json"),
                    str(root / "spec.vars")], check=True)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("crit")
    make_spec(root)
    out = {}
    for key, np_, mode in ((1, 1, "every"), (2, 2, "every"), ("end", 1, "end")):
        d = root / f"np{key}"
        d.mkdir()
        for f in ("spec.data", "spec.vars"):
            (d / f).symlink_to(root / f)
        (d / "in.crit").write_text(DECK.format(m=M_WB, eps0=EPS0, seed=SEED, p2=P2, p1=P1, every=EVERY, steps=STEPS,
                                               mode=mode))
        out[key] = run(d, np_)
    return root, out


@pytest.mark.parametrize("np_", [1, 2])
def test_criticality_is_the_largest_measure(runs, np_):
    root, out = runs
    v = spec_vars(root / f"np{np_}")
    crit, nodes, beams = out[np_]
    checked = 0
    broke = np.diff(crit[:, 2], prepend=0.0) > 0    # steps on which beams broke
    assert broke.any()
    assert (crit[broke, 1] >= 1.0).all() and (crit[~broke, 1] < 1.0).all()
    for (step, c, nb), b in zip(crit, broke):
        step = int(step)
        if not b and step in beams and len(beams[step]):    # (broken beams leave the dump)
            snap = nodes[step]
            xy = np.zeros((int(snap.data[:, 0].max()) + 1, 2))
            xy[snap.data[:, 0].astype(int)] = snap.data[:, 1:3]
            ref = reference(beams[step], xy, v["ring_angle"], v["peel_area"])
            assert c == pytest.approx(ref, rel=1e-9, abs=1e-12), (step, c, ref)
            checked += 1
    assert checked >= 5
    assert crit[:, 1].max() > 0.1    # the pull loads the beams: not a test of zeros


def test_criticality_independent_of_ranks(runs):
    _, out = runs
    c1, c2 = out[1][0], out[2][0]
    steps = min(len(c1), len(c2))
    # before the first break the trajectories agree to round-off
    first = int(np.argmax(c1[:, 2] > 0)) if c1[:, 2].max() > 0 else steps
    np.testing.assert_allclose(c2[:first, 1], c1[:first, 1], rtol=1e-9, atol=1e-12)


def test_criticality_end_is_evaluated_at_setup_and_at_the_end_of_the_run(runs):
    """criticality end (the default): the value of setup until the run's last step, then
    the every-step run's value of that step (the same trajectory)."""
    _, out = runs
    every, end = out[1][0], out["end"][0]
    assert np.all(end[:-1, 1] == end[0, 1]) and end[0, 1] == every[0, 1]
    assert end[-1, 1] == pytest.approx(every[-1, 1], rel=1e-12) and end[-1, 1] != end[0, 1]

